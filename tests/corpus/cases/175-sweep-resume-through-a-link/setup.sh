"$WORKCELL_BIN" sweep job --seeds 1-3 --policies none --out s >/dev/null
rm s/results.jsonl
echo "a file of the user's" > precious.txt
ln -s ../precious.txt s/results.jsonl
