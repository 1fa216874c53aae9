# compiled by r2op: ordered constraint stacks, solved level by level
operation: first-reach
file: operations/first_reach.yaml
robot: r2c6
subtasks:
- name: reach
  index: 0
  kind: motion
  root:
    frame: r2/waist_center
    reason: upper-body
  moving_joints: [r2/right_arm/joint0, r2/right_arm/joint1, r2/right_arm/joint2, r2/right_arm/joint3,
    r2/right_arm/joint4, r2/right_arm/wrist/pitch, r2/right_arm/wrist/yaw]
  floating_base: false
  path_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/left_leg/gripper/tip
    relative_to: world
    sort_key: 14
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: operations/first_reach.yaml:24:13
  - level: 1
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/first_reach.yaml:25:12
  goal_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/left_leg/gripper/tip
    relative_to: world
    sort_key: 14
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: operations/first_reach.yaml:24:13
  - level: 1
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/first_reach.yaml:25:12
  - level: 2
    kind: relative
    origin: goal
    name: null
    frame: r2/right_palm
    relative_to: r2/waist_center
    sort_key: 1
    target:
      xyz: [0.4, 0.38, -0.25]
    position:
      sphere: 0.03
    source: operations/first_reach.yaml:27:9
  planner:
    seed: 1
    time_limit: 5.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  source: operations/first_reach.yaml:23:5
- name: back-to-stow
  index: 1
  kind: motion
  root:
    frame: r2/left_leg/gripper/tip
    reason: held
  moving_joints: [r2/left_leg/joint6, r2/left_leg/joint5, r2/left_leg/joint4, r2/left_leg/joint3, r2/left_leg/joint2,
    r2/left_leg/joint1, r2/left_leg/joint0, r2/waist/joint0, r2/left_arm/joint0, r2/left_arm/joint1, r2/left_arm/joint2,
    r2/left_arm/joint3, r2/left_arm/joint4, r2/left_arm/wrist/pitch, r2/left_arm/wrist/yaw, r2/right_arm/joint0,
    r2/right_arm/joint1, r2/right_arm/joint2, r2/right_arm/joint3, r2/right_arm/joint4, r2/right_arm/wrist/pitch,
    r2/right_arm/wrist/yaw, r2/right_leg/joint0, r2/right_leg/joint1, r2/right_leg/joint2, r2/right_leg/joint3,
    r2/right_leg/joint4, r2/right_leg/joint5, r2/right_leg/joint6]
  floating_base: true
  path_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/left_leg/gripper/tip
    relative_to: world
    sort_key: 0
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: operations/first_reach.yaml:33:13
  - level: 1
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/first_reach.yaml:34:12
  goal_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/left_leg/gripper/tip
    relative_to: world
    sort_key: 0
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: operations/first_reach.yaml:33:13
  - level: 1
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/first_reach.yaml:34:12
  joint_goal:
    r2/left_arm/joint0: 0.367
    r2/left_arm/joint1: -0.673
    r2/left_arm/joint2: -1.178
    r2/left_arm/joint3: -1.884
    r2/left_arm/joint4: 0.0
    r2/left_arm/wrist/pitch: 0.002
    r2/left_arm/wrist/yaw: 0.0
    r2/left_leg/joint0: 0.0
    r2/left_leg/joint1: 0.0
    r2/left_leg/joint2: 0.0
    r2/left_leg/joint3: 1.2
    r2/left_leg/joint4: 0.0
    r2/left_leg/joint5: 1.2
    r2/left_leg/joint6: 0.0
    r2/right_arm/joint0: -0.367
    r2/right_arm/joint1: -0.673
    r2/right_arm/joint2: 1.178
    r2/right_arm/joint3: -1.884
    r2/right_arm/joint4: -0.0
    r2/right_arm/wrist/pitch: 0.002
    r2/right_arm/wrist/yaw: 0.0
    r2/right_leg/joint0: 0.0
    r2/right_leg/joint1: 0.0
    r2/right_leg/joint2: 0.0
    r2/right_leg/joint3: 1.2
    r2/right_leg/joint4: 0.0
    r2/right_leg/joint5: 1.2
    r2/right_leg/joint6: 0.0
    r2/waist/joint0: 0.0
  pose_goal: stow
  planner:
    seed: 1
    time_limit: 5.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  source: operations/first_reach.yaml:32:5
