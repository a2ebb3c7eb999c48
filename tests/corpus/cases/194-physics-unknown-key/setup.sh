sed -i 's/^physics: .*/physics: {gravity: 0}/' job/job.yaml
