"$WORKCELL_BIN" sweep job --seeds 1-2 --policies none --out s >/dev/null
