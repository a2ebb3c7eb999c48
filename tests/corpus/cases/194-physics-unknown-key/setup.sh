printf 'physics: {gravity: 0}\n' >> job/job.yaml
