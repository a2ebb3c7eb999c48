printf 'physics: {integrator: euler, timestep: 0.05}\n' >> job/job.yaml
