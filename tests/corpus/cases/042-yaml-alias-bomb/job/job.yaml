job: small
description: [&l0 [x, x, x, x, x, x, x, x, x, x], &l1 [*l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0], &l2 [*l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1], &l3 [*l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2], &l4 [*l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3], &l5 [*l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4], &l6 [*l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5], &l7 [*l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6], &l8 [*l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7]]
workers:
  - {name: r1, kind: robot}
  - {name: h1, kind: human}
tasks:
  - {name: t1, duration: {r1: 10, h1: 12}}
  - {name: t2, duration: {r1: 5, h1: 4}}
groups:
  - [t1, t2]
