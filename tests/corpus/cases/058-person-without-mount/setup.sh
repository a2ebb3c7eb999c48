sed -i 's/, mount: \[0.0, 1.4, 0.0, -90\]//' job/job.yaml
grep -q "name: ana, kind: human, variability" job/job.yaml
