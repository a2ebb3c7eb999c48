job: small
workers:
  - {name: r1, kind: robot}
  - {name: h1, kind: human}
tasks:
  - {name: t1, duration: {r1: 10, h1: 12}}
  - {name: t2, duration: {r1: 5, h1: 4}}
groups:
  - [t1, t2]
