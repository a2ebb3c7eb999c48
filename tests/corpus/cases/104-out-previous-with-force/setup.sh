"$WORKCELL_BIN" run job --executor nominal --out prev > /dev/null
test -f prev/summary.json
