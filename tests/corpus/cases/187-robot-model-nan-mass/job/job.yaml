job: t
costs: estimate
workers:
  - name: left
    kind: robot
    mount: [-0.45, -0.3, 0.75, 90]
    model: {urdf: arm.urdf, tool: tcp, gripper: own, fingers: [finger_left_joint, finger_right_joint]}
parts:
  - {name: box, kind: small_box, at: [-0.6, 0.10, 0.79], slot: slot_1}
tasks:
  - name: kit_box
    duration: {left: 8}
    primitives:
      - {type: pick, part: box}
      - {type: place, slot: slot_1, height: 0.03}
groups:
  - [kit_box]
