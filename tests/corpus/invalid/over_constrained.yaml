# A fixed foot that is also a goal, a docked gripper moved, and too many dimensions on a leg.
version: 1
name: over-constrained
robot: r2c6
objects:
  handrail_1: {pose: {xyz: [0, 0, 0]}}
  handrail_2: {pose: {xyz: [0.45, 0, 0]}}
subtasks:
  - name: step
    fixed: [r2/left_leg/gripper/tip]
    goal:
      - frame: r2/left_leg/gripper/tip
        target: {xyz: [0.1, 0, 0]}
        position: {sphere: 0.01}
  - name: dock-right
    action: {dock: r2/right_leg/gripper, onto: handrail_2}
  - name: move-docked
    fixed: [r2/left_leg/gripper/tip]
    goal:
      - frame: r2/right_leg/gripper/tip
        target: {xyz: [0.9, 0, 0]}
        position: {sphere: 0.01}
  - name: bend-knee
    fixed: [r2/left_leg/gripper/tip]
    goal:
      - frame: r2/left_knee
        target: {xyz: [0.2, 0, 0.3]}
        position: {sphere: 0.01}
        orientation: {tolerance: 0.05}
