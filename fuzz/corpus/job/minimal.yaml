job: tiny
workers:
  - {name: r1, kind: robot}
  - {name: h1, kind: human, variability: {spread: 0.2}}
tasks:
  - {name: t1, duration: {r1: 5, h1: 7}}
  - {name: t2, duration: {r1: 3.5, h1: 2}}
groups:
  - [t1, t2]
