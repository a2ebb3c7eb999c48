"$WORKCELL_BIN" sweep job --seeds 1-4 --policies none,wait --out s >/dev/null
