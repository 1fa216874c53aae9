# yaml-language-server: $schema=../schemas/operation.schema.json
# The tutorial's first operation (docs/tutorial.md): standing on one handrail with the torso
# held level, reach towards the bag with the right hand, then lower the arm again.
version: 1
name: first-reach
robot: r2c6
scene: scenes/argos_mockup.yaml

start:
  pose: stow
  attach: {link: r2/left_leg/gripper/tip, to: handrail_3/grasp}

defaults:
  planner: {time_limit: 5.0, seed: 1}

constraints:
  argos:
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    orientation: {tolerance: [0.005, 0.005, .inf]}

subtasks:
  - name: reach
    fixed: [r2/left_leg/gripper/tip]
    path: [argos]
    goal:
      - frame: r2/right_palm
        relative_to: r2/waist_center
        target: {xyz: [0.40, 0.38, -0.25]}
        position: {sphere: 0.03}

  - name: back-to-stow
    fixed: [r2/left_leg/gripper/tip]
    path: [argos]
    goal: {pose: stow}
