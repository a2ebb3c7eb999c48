"$WORKCELL_BIN" sweep job --seeds 1-4 --policies none,wait --shard 1/2 --out s1 >/dev/null
