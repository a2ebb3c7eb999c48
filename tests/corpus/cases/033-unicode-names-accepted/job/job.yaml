job: café-ü✓
workers:
  - {name: rößer, kind: robot}
  - {name: 人, kind: human}
tasks:
  - {name: tâche✓, duration: {rößer: 10, 人: 12}}
  - {name: t2, duration: {rößer: 5, 人: 4}}
groups:
  - [tâche✓, t2]
