# Bimanual constraints written both ways round: a cycle the sort cannot order.
version: 1
name: cyclic
robot: r2c6
constraints:
  left-on-right: {frame: r2/left_palm, relative_to: r2/right_palm, position: {sphere: 0.005}}
  right-on-left: {frame: r2/right_palm, relative_to: r2/left_palm, orientation: {tolerance: 0.01}}
subtasks:
  - name: carry
    fixed: [r2/left_leg/gripper/tip]
    path: [left-on-right, right-on-left]
    goal:
      - {frame: r2/right_palm, target: {xyz: [0.5, -0.2, 1.0]}, position: {sphere: 0.02}}
