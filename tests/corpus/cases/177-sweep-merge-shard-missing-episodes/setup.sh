"$WORKCELL_BIN" sweep job --seeds 1-4 --policies none,wait --shard 1/2 --out s1 >/dev/null
"$WORKCELL_BIN" sweep job --seeds 1-4 --policies none,wait --shard 2/2 --out s2 >/dev/null
head -n 3 s2/results.jsonl > s2/part && mv s2/part s2/results.jsonl
