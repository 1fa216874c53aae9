# A goal out of reach, start joints outside their limits, a start that breaks the first path.
version: 1
name: reach-and-limits
robot: r2c6
objects:
  handrail_1: {pose: {xyz: [0, 0, 0]}, frames: {grasp: {xyz: [0, 0, 0.02]}}}
start:
  pose: stow
  joints: {r2/left_arm/joint2: 0.2}
  attach: {link: r2/left_leg/gripper/tip, to: handrail_1/grasp}
subtasks:
  - name: reach-far
    fixed: [r2/left_leg/gripper/tip]
    path:
      - {frame: r2/waist_center, relative_to: handrail_1, target: {xyz: [0, 0, 3.0]},
         position: {box: [0.5, 0.5, 0.5]}}
    goal:
      - {frame: r2/right_palm, target: {xyz: [4.0, 0, 0.8]}, position: {sphere: 0.05}}
  - name: turn-too-far
    goal: {joints: {r2/waist/joint0: 3.5}}
