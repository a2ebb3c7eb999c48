# The reference job of docs/method.md section 6.2 with a person whose times vary: w4 takes the nominal
# time times a lognormal factor of median 1 and spread 0.3, drawn per (seed, task, worker, repetition).
# The allocator is told the nominal times, as in the reference; the person takes what they take.
# c_ij is the time in seconds worker w_i needs for task a_j: cost = duration here.
job: paper-table2-stochastic
description: the 14-task reference job with the human (w4) at spread 0.3; the policies differ here
workers:
  - {name: w1, kind: robot}
  - {name: w2, kind: robot}
  - {name: w3, kind: robot}
  - {name: w4, kind: human, variability: {spread: 0.3}}
tasks:
  - {name: a1, duration: {w1: 20, w2: 13, w3: 15, w4: 15}}
  - {name: a2, duration: {w1: 17, w2: 20, w3: 22, w4: 16}}
  - {name: a3, duration: {w1: 10, w2: 12, w3: 17, w4: 11}}
  - {name: a4, duration: {w1: 13, w2: 15, w3: 9, w4: 21}}
  - {name: a5, duration: {w1: 22, w2: 18, w3: 24, w4: 18}}
  - {name: a6, duration: {w1: 11, w2: 9, w3: 15, w4: 15}}
  - {name: a7, duration: {w1: 17, w2: 23, w3: 18, w4: 16}}
  - {name: a8, duration: {w1: 30, w2: 54, w3: 48, w4: 57}}
  - {name: a9, duration: {w1: 66, w2: 27, w3: 60, w4: 39}}
  - {name: a10, duration: {w1: 60, w2: 66, w3: 39, w4: 75}}
  - {name: a11, duration: {w1: 63, w2: 48, w3: 57, w4: 42}}
  - {name: a12, duration: {w1: 45, w2: 51, w3: 42, w4: 54}}
  - {name: a13, duration: {w1: 14, w2: 17, w3: 9, w4: 16}}
  - {name: a14, duration: {w1: 21, w2: 10, w3: 15, w4: 18}}
groups:
  - [a1, a2, a3]
  - [a4, a5, a6, a7]
  - [a8, a9, a10, a11, a12]
  - [a13, a14]
