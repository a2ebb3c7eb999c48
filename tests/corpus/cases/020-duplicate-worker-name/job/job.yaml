job: small
workers:
  - {name: r1, kind: robot}
  - {name: r1, kind: human}
tasks:
  - {name: t1, duration: {r1: 10}}
  - {name: t2, duration: {r1: 5}}
groups:
  - [t1, t2]
