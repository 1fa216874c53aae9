# compiled by r2op: ordered constraint stacks, solved level by level
operation: upper-body-reach
file: tests/corpus/valid/upper_body_reach.yaml
robot: r2c6
subtasks:
- name: reach-target
  index: 0
  kind: motion
  root:
    frame: r2/waist_center
    reason: upper-body
  moving_joints: [r2/left_arm/joint0, r2/left_arm/joint1, r2/left_arm/joint2, r2/left_arm/joint3, r2/left_arm/joint4,
    r2/left_arm/wrist/pitch, r2/left_arm/wrist/yaw]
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
    source: tests/corpus/valid/upper_body_reach.yaml:18:13
  - level: 1
    kind: relative
    origin: path
    name: level
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.017453292519943295, 0.017453292519943295, .inf]
    source: tests/corpus/valid/upper_body_reach.yaml:19:12
  goal_stack:
  - level: 0
    kind: global
    origin: goal
    name: null
    frame: r2/left_palm
    relative_to: target
    sort_key: 11
    target:
      xyz: [0.0, 0.0, 0.0]
      rpy: [0.0, 0.0, 1.5707963267948966]
    position:
      sphere: 0.02
    orientation: [0.08726646259971647, 0.08726646259971647, 0.08726646259971647]
    source: tests/corpus/valid/upper_body_reach.yaml:21:9
  - level: 1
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
    source: tests/corpus/valid/upper_body_reach.yaml:18:13
  - level: 2
    kind: relative
    origin: path
    name: level
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 1
    target: captured at subtask start
    orientation: [0.017453292519943295, 0.017453292519943295, .inf]
    source: tests/corpus/valid/upper_body_reach.yaml:19:12
  planner: {}
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  source: tests/corpus/valid/upper_body_reach.yaml:17:5
- name: back-to-ready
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
    source: tests/corpus/valid/upper_body_reach.yaml:27:13
  - level: 1
    kind: relative
    origin: path
    name: level
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.017453292519943295, 0.017453292519943295, .inf]
    source: tests/corpus/valid/upper_body_reach.yaml:28:12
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
    source: tests/corpus/valid/upper_body_reach.yaml:27:13
  - level: 1
    kind: relative
    origin: path
    name: level
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.017453292519943295, 0.017453292519943295, .inf]
    source: tests/corpus/valid/upper_body_reach.yaml:28:12
  joint_goal:
    r2/left_arm/joint0: -0.37
    r2/left_arm/joint1: -0.601
    r2/left_arm/joint2: -0.968
    r2/left_arm/joint3: -1.828
    r2/left_arm/joint4: 0.0
    r2/left_arm/wrist/pitch: 0.014
    r2/left_arm/wrist/yaw: 0.0
    r2/left_leg/joint0: 0.0
    r2/left_leg/joint1: 0.0
    r2/left_leg/joint2: 0.0
    r2/left_leg/joint3: 1.2
    r2/left_leg/joint4: 0.0
    r2/left_leg/joint5: 1.2
    r2/left_leg/joint6: 0.0
    r2/right_arm/joint0: 0.37
    r2/right_arm/joint1: -0.601
    r2/right_arm/joint2: 0.968
    r2/right_arm/joint3: -1.828
    r2/right_arm/joint4: -0.0
    r2/right_arm/wrist/pitch: 0.014
    r2/right_arm/wrist/yaw: 0.0
    r2/right_leg/joint0: 0.0
    r2/right_leg/joint1: 0.0
    r2/right_leg/joint2: 0.0
    r2/right_leg/joint3: 1.2
    r2/right_leg/joint4: 0.0
    r2/right_leg/joint5: 1.2
    r2/right_leg/joint6: 0.0
    r2/waist/joint0: 0.0
  pose_goal: ready
  planner: {}
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  source: tests/corpus/valid/upper_body_reach.yaml:26:5
- name: open-right-gripper
  index: 2
  kind: action
  action:
    gripper: r2/right_leg/gripper
    command: open
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  source: tests/corpus/valid/upper_body_reach.yaml:30:5
