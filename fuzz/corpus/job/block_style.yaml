# block style, anchors and an empty group
job: blocks
description: "quoted: text"
workers:
  - name: a
    kind: robot
  - name: b
    kind: robot
tasks:
  - name: x
    duration: &d {a: 1, b: 2}
  - name: y
    duration: *d
groups:
  - [x]
  - [y]
  - []
