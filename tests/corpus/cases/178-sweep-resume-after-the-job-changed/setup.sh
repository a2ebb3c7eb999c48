"$WORKCELL_BIN" sweep job --seeds 1-3 --policies none --out s >/dev/null
sed -i 's/spread: 0.3/spread: 0.4/' job/job.yaml
