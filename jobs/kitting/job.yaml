# Two arms kit four parts: each part goes from its bin to a staging spot on the table, then into its
# slot of the kit tray. Then a person walks round, sets the cap by the tray and inspects the kit. The
# person could do most tasks (slower than the arms: 14 s); the heavy weight is for the arms only, the cap
# and the inspection for the person only. Robot costs are the planned durations of each task's primitives (costs: estimate),
# so the allocator sees which arm reaches a spot sooner; the durations below serve --executor nominal.
job: kitting
description: two arms move four parts from the bins through a staging row into the kit tray
costs: estimate
workers:
  - {name: left, kind: robot, mount: [-0.45, -0.3, 0.75, 90]}
  - {name: right, kind: robot, mount: [0.45, -0.3, 0.75, 90]}
  - {name: ana, kind: human, mount: [0.0, 1.4, 0.0, -90], variability: {spread: 0.15}}
parts:
  - {name: box, kind: small_box, at: [-0.6, 0.10, 0.79], slot: slot_1}
  - {name: cube, kind: cube, at: [0.6, 0.10, 0.785], slot: slot_4}
  - {name: pin, kind: slim_cylinder, at: [-0.6, 0.20, 0.80], slot: slot_2}
  - {name: weight, kind: heavy_cylinder, at: [0.6, 0.20, 0.79], slot: slot_3}
  - {name: cap, kind: cube, at: [0.0, 0.30, 0.775]}
tasks:
  - name: stage_box
    duration: {left: 9, right: 12, ana: 14}
    primitives:
      - {type: pick, part: box}
      - {type: place, position: "-0.25 0.15 0.75", height: 0.03}
    skills:
      - {type: pick, part: box}
      - {type: place, part: box, position: "-0.25 0.15 0.75"}
  - name: stage_cube
    duration: {left: 12, right: 9, ana: 14}
    primitives:
      - {type: pick, part: cube}
      - {type: place, position: "0.25 0.15 0.75", height: 0.025}
    skills:
      - {type: pick, part: cube}
      - {type: place, part: cube, position: "0.25 0.15 0.75"}
  - name: stage_pin
    duration: {left: 9, right: 12, ana: 14}
    primitives:
      - {type: pick, part: pin}
      - {type: place, position: "-0.15 0.2 0.75", height: 0.04}
    skills:
      - {type: pick, part: pin}
      - {type: place, part: pin, position: "-0.15 0.2 0.75"}
  - name: stage_weight
    duration: {left: 12, right: 9}
    primitives:
      - {type: pick, part: weight}
      - {type: place, position: "0.15 0.2 0.75", height: 0.03}
  - name: kit_box
    duration: {left: 8, right: 10, ana: 14}
    primitives:
      - {type: pick, part: box}
      - {type: place, slot: slot_1, height: 0.03}
    skills:
      - {type: pick, part: box}
      - {type: place, part: box, slot: slot_1}
  - name: kit_cube
    duration: {left: 10, right: 8, ana: 14}
    primitives:
      - {type: pick, part: cube}
      - {type: place, slot: slot_4, height: 0.025}
    skills:
      - {type: pick, part: cube}
      - {type: place, part: cube, slot: slot_4}
  - name: kit_pin
    duration: {left: 8, right: 10, ana: 14}
    primitives:
      - {type: pick, part: pin}
      - {type: place, slot: slot_2, height: 0.04}
    skills:
      - {type: pick, part: pin}
      - {type: place, part: pin, slot: slot_2}
  - name: kit_weight
    duration: {left: 10, right: 8}
    primitives:
      - {type: pick, part: weight}
      - {type: place, slot: slot_3, height: 0.03}
  - name: place_cap
    description: set the cap down in front of the tray
    duration: {ana: 8}
    skills:
      - {type: pick, part: cap}
      - {type: place, part: cap, position: "0.0 0.12 0.75"}
  - name: inspect
    description: inspect the kit
    duration: {ana: 6}
    skills:
      - {type: goto, position: "-0.3 0.75"}
      - {type: work, duration: 5}
groups:
  - [stage_box, stage_cube]
  - [stage_pin, stage_weight]
  - [kit_box, kit_cube]
  - [kit_pin, kit_weight]
  - [place_cap]
  - [inspect]
# MuJoCo's semi-implicit Euler: the same outcomes as the implicit integrator here, at about 1.7x the speed
physics: {integrator: euler, timestep: 0.002}
