job: small
workers:
  - {name: r1, kind: robot}
tasks: []
groups: []
