sed -i 's/^physics: .*/physics: {integrator: euler, timestep: 0.05}/' job/job.yaml
