job: small
workers:
  - {name: "r\x01", kind: robot}
  - {name: h1, kind: human}
tasks:
  - {name: t1, duration: {"r\x01": 10, h1: 12}}
  - {name: t2, duration: {"r\x01": 5, h1: 4}}
groups:
  - [t1, t2]
