job: small
workers: []
tasks:
  - {name: t1, duration: {r1: 1}}
groups:
  - [t1]
