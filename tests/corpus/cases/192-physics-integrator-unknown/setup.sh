printf 'physics: {integrator: verlet, timestep: 0.002}\n' >> job/job.yaml
