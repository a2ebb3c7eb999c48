# Two arms and two people share the kit tray. The arms kit four parts from the bins into the tray's
# slots; the people set a cap and a lid down by the tray, one each, kit the pin when they are the
# quicker, and inspect. The tray is a shared zone (models/workcell.xml: zone_tray): an arm or a person
# takes it before reaching in, and whoever comes next waits (wait_zone). A person who has finished
# steps back to their station. Robot costs are the planned durations (costs: estimate); the durations
# below serve --executor nominal.
job: kitting-2p
description: two arms and two people share the kit tray
costs: estimate
workers:
  - {name: left, kind: robot, mount: [-0.45, -0.3, 0.75, 90]}
  - {name: right, kind: robot, mount: [0.45, -0.3, 0.75, 90]}
  # each person works their own end of the table: working side by side, their reaching arms would touch
  - {name: ana, kind: human, mount: [-0.9, 1.2, 0.0, -90], variability: {spread: 0.15}}
  - {name: ben, kind: human, mount: [0.9, 1.2, 0.0, -90], variability: {spread: 0.15}}
parts:
  - {name: box, kind: small_box, at: [-0.6, 0.10, 0.79], slot: slot_1}
  - {name: cube, kind: cube, at: [0.6, 0.10, 0.785], slot: slot_4}
  - {name: pin, kind: slim_cylinder, at: [-0.6, 0.20, 0.80], slot: slot_2}
  - {name: weight, kind: heavy_cylinder, at: [0.6, 0.20, 0.79], slot: slot_3}
  - {name: cap, kind: cube, at: [-0.5, 0.32, 0.775]}
  - {name: lid, kind: cube, at: [0.5, 0.32, 0.775]}
tasks:
  - name: kit_box
    duration: {left: 9, right: 12}
    primitives:
      - {type: pick, part: box}
      - {type: place, slot: slot_1, height: 0.03}
  - name: kit_cube
    duration: {left: 12, right: 9}
    primitives:
      - {type: pick, part: cube}
      - {type: place, slot: slot_4, height: 0.025}
  - name: kit_pin
    duration: {left: 9, right: 12, ana: 14, ben: 16}
    primitives:
      - {type: pick, part: pin}
      - {type: place, slot: slot_2, height: 0.04}
    skills:
      - {type: pick, part: pin}
      - {type: place, part: pin, slot: slot_2}
  - name: kit_weight
    duration: {left: 12, right: 9}
    primitives:
      - {type: pick, part: weight}
      - {type: place, slot: slot_3, height: 0.03}
  - name: place_cap
    description: set the cap down by the tray, on the left
    duration: {ana: 8, ben: 10}
    skills:
      - {type: pick, part: cap}
      - {type: place, part: cap, position: "-0.38 0.16 0.75"}
  - name: place_lid
    description: set the lid down by the tray, on the right
    duration: {ana: 10, ben: 8}
    skills:
      - {type: pick, part: lid}
      - {type: place, part: lid, position: "0.38 0.16 0.75"}
  - name: inspect
    description: inspect the kit
    duration: {ana: 6, ben: 6}
    skills:
      - {type: goto, position: "0.0 0.75"}
      - {type: work, duration: 5}
groups:
  - [kit_box, kit_cube]
  - [place_cap, place_lid]
  - [kit_pin, kit_weight]
  - [inspect]
# MuJoCo's semi-implicit Euler: the same outcomes as the implicit integrator here, at about 1.7x the speed
physics: {integrator: euler, timestep: 0.002}
