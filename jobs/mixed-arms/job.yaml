# Two different arms kit four parts across one table, while a person carries a spare to the supply
# table and then inspects the kit. Our own cell (cell.xml): the assembly table with the kit tray in
# the middle, the shipped 6-DoF arm on its -y edge and our 7-DoF arm (models/arm7.urdf, with the
# workcell gripper) on its +y edge, facing each other; a supply table 0.95 m away across an aisle.
# Each bin is in reach of one arm only; the feed pads and every slot are in reach of both, so for the
# cube and the weight the allocator chooses the arm. The person could also kit the pin (slower than an
# arm: 14 s) but never the heavy weight. Robot costs are the planned durations of each task's
# primitives (costs: estimate); the durations below serve --executor nominal.
# Every pick and place point lies 0.36-0.53 m (horizontally) from the base of each arm that may do it.
job: mixed-arms
description: a 6-DoF and a 7-DoF arm kit four parts while a person carries a spare between the tables
costs: estimate
scene: [cell.xml]
workers:
  # the shipped arm (no model key) on the -y edge, facing +y
  - {name: front, kind: robot, mount: [-0.3, -0.32, 0.75, 90]}
  # our 7-DoF arm on the +y edge, facing -y; the workcell gripper on its flange
  - name: back
    kind: robot
    mount: [0.3, 0.32, 0.75, -90]
    model: {urdf: ../../models/arm7.urdf, tool: flange, gripper: workcell}
  # the person starts in the aisle between the tables
  - {name: ben, kind: human, mount: [1.1, 0.9, 0.0, -90], variability: {spread: 0.15}}
# heights: part centre = surface top + half height + 0.002 (bin floors are at 0.76, the table at 0.75)
parts:
  - {name: box, kind: small_box, at: [-0.45, 0.10, 0.792], slot: slot_1}     # bin_west: front only
  - {name: pin, kind: slim_cylinder, at: [0.45, -0.10, 0.802], slot: slot_4} # bin_east: back only
  - {name: cube, kind: cube, at: [-0.2, 0.2, 0.777], slot: slot_2}          # feed_a: both arms
  - {name: weight, kind: heavy_cylinder, at: [0.2, -0.2, 0.782], slot: slot_3} # feed_b: both arms
  - {name: spare, kind: cube, at: [0.5, -0.31, 0.777]}                      # by the aisle, for the person
tasks:
  - name: kit_box
    description: the box from the west bin into slot 1 (0.45 m, then 0.36 m from the front arm)
    duration: {front: 9}
    primitives:
      - {type: pick, part: box}
      - {type: place, slot: slot_1, height: 0.03}
  - name: kit_pin
    description: the pin from the east bin into slot 4 (0.45 m, then 0.36 m from the back arm)
    duration: {back: 9, ben: 14}
    primitives:
      - {type: pick, part: pin}
      - {type: place, slot: slot_4, height: 0.04}
    skills:
      - {type: pick, part: pin}
      - {type: place, part: pin, slot: slot_4}
  - name: carry_spare
    description: take the spare cube to the drop spot on the supply table, across the aisle
    duration: {ben: 12}
    skills:
      - {type: pick, part: spare}
      - {type: place, part: spare, slot: supply_drop}
  - name: kit_cube
    description: the cube from feed pad A into slot 2 (front 0.53/0.41 m, back 0.51/0.47 m)
    duration: {front: 10, back: 9}
    primitives:
      - {type: pick, part: cube}
      - {type: place, slot: slot_2, height: 0.025}
  - name: kit_weight
    description: the weight from feed pad B into slot 3 (front 0.51/0.47 m, back 0.53/0.41 m)
    duration: {front: 9, back: 10}
    primitives:
      - {type: pick, part: weight}
      - {type: place, slot: slot_3, height: 0.03}
  - name: inspect
    description: inspect the kit from the front edge of the assembly table
    duration: {ben: 6}
    skills:
      - {type: goto, position: "0.1 -0.75"}
      - {type: work, duration: 5}
groups:
  - [kit_box, kit_pin, carry_spare]
  - [kit_cube, kit_weight]
  - [inspect]
# MuJoCo's semi-implicit Euler: the same outcomes as the implicit integrator here, at about 1.7x the speed
physics: {integrator: euler, timestep: 0.002}
