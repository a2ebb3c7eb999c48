sed -i 's/^physics: .*/physics: {integrator: verlet, timestep: 0.002}/' job/job.yaml
