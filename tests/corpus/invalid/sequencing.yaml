# Releasing what is not held, grasping twice, docking a hand, constraining a free object.
version: 1
name: sequencing
robot: r2c6
objects:
  ctb: {pose: {xyz: [0.6, -0.3, 0.3]}}
  handrail_2: {pose: {xyz: [0.45, 0, 0]}}
subtasks:
  - name: drop-too-early
    action: {release: ctb}
  - name: pull-free-bag
    goal:
      - {frame: ctb, target: {xyz: [0.6, -0.3, 0.5]}, position: {sphere: 0.02}}
  - name: take
    action: {grasp: r2/right_palm, object: ctb}
  - name: take-again
    action: {grasp: r2/left_palm, object: ctb}
  - name: dock-hand
    action: {dock: right_hand, onto: handrail_2}
  - name: stay
    goal:
      - {frame: r2/left_palm, position: {sphere: 0.01}}
