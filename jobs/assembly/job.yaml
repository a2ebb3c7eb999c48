# Two people and one robot assemble a product in three stages. Inspection and cable routing are for
# people only, the heavy housing for the robot only; most tasks either may do. The people's times vary
# (lognormal, spread 0.25, tiring a little over the shift), so compare policies over several seeds:
#   workcell compare jobs/assembly --seed 1, --seed 2, ...
job: assembly
description: two people and a robot assemble a product in three stages
workers:
  - {name: ana, kind: human, variability: {spread: 0.25, fatigue: 0.05}}
  - {name: ben, kind: human, variability: {spread: 0.25, fatigue: 0.05, learning: 0.1}}
  - {name: robot, kind: robot}
tasks:
  - {name: fetch_housing, description: bring the housing to the table, duration: {robot: 14}}
  - {name: fetch_board, description: bring the circuit board from the shelf, duration: {ana: 12, ben: 14, robot: 10}}
  - {name: fetch_screws, description: bring the screws, duration: {ana: 6, ben: 6, robot: 8}}
  - {name: fetch_cover, description: bring the cover, duration: {ana: 7, ben: 8, robot: 6}}
  - {name: mount_board, description: mount the board in the housing, duration: {ana: 25, ben: 22, robot: 30}}
  - {name: route_cables, description: route the cables along the housing, duration: {ana: 30, ben: 35}}
  - {name: screw_cover, description: screw the cover on, duration: {ana: 20, ben: 18, robot: 16}}
  - {name: label, description: put the label on the cover, duration: {ana: 8, ben: 9, robot: 12}}
  - {name: inspect, description: inspect the assembly and sign the sheet, duration: {ana: 15, ben: 18}}
  - {name: pack, description: put the product in its box, duration: {ana: 12, ben: 12, robot: 9}}
  - {name: label_box, description: print and stick the box label, duration: {ana: 10, ben: 9, robot: 11}}
groups:
  - [fetch_housing, fetch_board, fetch_screws, fetch_cover]
  - [mount_board, route_cables, label_box]
  - [screw_cover, label]
  - [inspect, pack]
