# compiled by r2op: ordered constraint stacks, solved level by level
operation: handrail-walk
file: operations/handrail_walk.yaml
robot: r2c6
subtasks:
- name: swing-right-1
  index: 0
  kind: motion
  root:
    frame: r2/left_leg/gripper/tip
    reason: held
  moving_joints: [r2/left_leg/joint6, r2/left_leg/joint5, r2/left_leg/joint4, r2/left_leg/joint3, r2/left_leg/joint2,
    r2/left_leg/joint1, r2/left_leg/joint0, r2/waist/joint0, r2/right_leg/joint0, r2/right_leg/joint1,
    r2/right_leg/joint2, r2/right_leg/joint3, r2/right_leg/joint4, r2/right_leg/joint5, r2/right_leg/joint6]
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:48:13
  - level: 1
    kind: relative
    origin: path
    name: argos_left
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:49:12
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:48:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/waist_center
    relative_to: handrail_2
    sort_key: 14
    target:
      xyz: [-0.225, 0.25, 1.04]
      rpy: [3.141592653589793, 0.0, 0.0]
    position:
      box: [0.1, 0.1, 0.06]
    orientation: [0.05, 0.05, 0.3]
    source: operations/handrail_walk.yaml:51:9
  - level: 2
    kind: global
    origin: goal
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: handrail_2/above
    sort_key: 24
    target:
      xyz: [0.0, 0.0, 0.0]
    position:
      sphere: 0.01
    orientation: [0.05, 0.05, 0.05]
    source: operations/handrail_walk.yaml:56:9
  - level: 3
    kind: relative
    origin: path
    name: argos_left
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:49:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:47:5
- name: dock-right-1
  index: 1
  kind: action
  action:
    dock: r2/right_leg/gripper
    onto: handrail_2
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right-1]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right-1]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:61:5
- name: release-left-1
  index: 2
  kind: action
  action:
    gripper: r2/left_leg/gripper
    command: open
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right-1]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right-1]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:65:5
- name: lift-left-1
  index: 3
  kind: motion
  root:
    frame: r2/right_leg/gripper/tip
    reason: held
  moving_joints: [r2/right_leg/joint6, r2/right_leg/joint5, r2/right_leg/joint4, r2/right_leg/joint3,
    r2/right_leg/joint2, r2/right_leg/joint1, r2/right_leg/joint0, r2/left_leg/joint0, r2/left_leg/joint1,
    r2/left_leg/joint2, r2/left_leg/joint3, r2/left_leg/joint4, r2/left_leg/joint5, r2/left_leg/joint6,
    r2/waist/joint0]
  floating_base: true
  path_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 0
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:68:13
  - level: 1
    kind: relative
    origin: path
    name: argos_right
    frame: r2/waist_center
    relative_to: r2/right_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:69:12
  goal_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 0
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:68:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/left_leg/gripper/tip
    relative_to: handrail_1/above
    sort_key: 24
    target:
      xyz: [0.0, 0.0, 0.0]
    position:
      sphere: 0.01
    orientation: [0.05, 0.05, 0.05]
    source: operations/handrail_walk.yaml:71:9
  - level: 2
    kind: relative
    origin: path
    name: argos_right
    frame: r2/waist_center
    relative_to: r2/right_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:69:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right-1]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right-1]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:67:5
- name: swing-left-2
  index: 4
  kind: motion
  root:
    frame: r2/right_leg/gripper/tip
    reason: held
  moving_joints: [r2/right_leg/joint6, r2/right_leg/joint5, r2/right_leg/joint4, r2/right_leg/joint3,
    r2/right_leg/joint2, r2/right_leg/joint1, r2/right_leg/joint0, r2/waist/joint0, r2/left_leg/joint0,
    r2/left_leg/joint1, r2/left_leg/joint2, r2/left_leg/joint3, r2/left_leg/joint4, r2/left_leg/joint5,
    r2/left_leg/joint6]
  floating_base: true
  path_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 0
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:77:13
  - level: 1
    kind: relative
    origin: path
    name: argos_right
    frame: r2/waist_center
    relative_to: r2/right_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:78:12
  goal_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 0
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:77:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/waist_center
    relative_to: handrail_3
    sort_key: 14
    target:
      xyz: [-0.225, -0.25, 1.04]
      rpy: [3.141592653589793, 0.0, 0.0]
    position:
      box: [0.1, 0.1, 0.06]
    orientation: [0.05, 0.05, 0.3]
    source: operations/handrail_walk.yaml:82:9
  - level: 2
    kind: global
    origin: goal
    name: null
    frame: r2/left_leg/gripper/tip
    relative_to: handrail_3/above
    sort_key: 24
    target:
      xyz: [0.0, 0.0, 0.0]
    position:
      sphere: 0.01
    orientation: [0.05, 0.05, 0.05]
    source: operations/handrail_walk.yaml:87:9
  - level: 3
    kind: relative
    origin: path
    name: argos_right
    frame: r2/waist_center
    relative_to: r2/right_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:78:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right-1]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right-1]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask swing-left-2]
  - [forbid, r2/left_leg_foot, handrail_1, subtask swing-left-2]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:76:5
- name: dock-left-2
  index: 5
  kind: action
  action:
    dock: r2/left_leg/gripper
    onto: handrail_3
  attached: {}
  acm:
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right-1]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right-1]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask swing-left-2]
  - [forbid, r2/left_leg_foot, handrail_1, subtask swing-left-2]
  - [allow, r2/left_leg_foot, handrail_3, dock in subtask dock-left-2]
  - [allow, r2/left_leg/gripper/*, handrail_3, dock in subtask dock-left-2]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:92:5
- name: release-right-2
  index: 6
  kind: action
  action:
    gripper: r2/right_leg/gripper
    command: open
  attached: {}
  acm:
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right-1]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right-1]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask swing-left-2]
  - [forbid, r2/left_leg_foot, handrail_1, subtask swing-left-2]
  - [allow, r2/left_leg_foot, handrail_3, dock in subtask dock-left-2]
  - [allow, r2/left_leg/gripper/*, handrail_3, dock in subtask dock-left-2]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:96:5
- name: lift-right-2
  index: 7
  kind: motion
  root:
    frame: r2/left_leg/gripper/tip
    reason: held
  moving_joints: [r2/left_leg/joint6, r2/left_leg/joint5, r2/left_leg/joint4, r2/left_leg/joint3, r2/left_leg/joint2,
    r2/left_leg/joint1, r2/left_leg/joint0, r2/right_leg/joint0, r2/right_leg/joint1, r2/right_leg/joint2,
    r2/right_leg/joint3, r2/right_leg/joint4, r2/right_leg/joint5, r2/right_leg/joint6, r2/waist/joint0]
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:99:13
  - level: 1
    kind: relative
    origin: path
    name: argos_left
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:100:12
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:99:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: handrail_2/above
    sort_key: 24
    target:
      xyz: [0.0, 0.0, 0.0]
    position:
      sphere: 0.01
    orientation: [0.05, 0.05, 0.05]
    source: operations/handrail_walk.yaml:102:9
  - level: 2
    kind: relative
    origin: path
    name: argos_left
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:100:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right-1]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right-1]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask swing-left-2]
  - [forbid, r2/left_leg_foot, handrail_1, subtask swing-left-2]
  - [allow, r2/left_leg_foot, handrail_3, dock in subtask dock-left-2]
  - [allow, r2/left_leg/gripper/*, handrail_3, dock in subtask dock-left-2]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:98:5
- name: swing-right-3
  index: 8
  kind: motion
  root:
    frame: r2/left_leg/gripper/tip
    reason: held
  moving_joints: [r2/left_leg/joint6, r2/left_leg/joint5, r2/left_leg/joint4, r2/left_leg/joint3, r2/left_leg/joint2,
    r2/left_leg/joint1, r2/left_leg/joint0, r2/waist/joint0, r2/right_leg/joint0, r2/right_leg/joint1,
    r2/right_leg/joint2, r2/right_leg/joint3, r2/right_leg/joint4, r2/right_leg/joint5, r2/right_leg/joint6]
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:108:13
  - level: 1
    kind: relative
    origin: path
    name: argos_left
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:109:12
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/handrail_walk.yaml:108:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/waist_center
    relative_to: handrail_4
    sort_key: 14
    target:
      xyz: [-0.225, 0.25, 1.04]
      rpy: [3.141592653589793, 0.0, 0.0]
    position:
      box: [0.1, 0.1, 0.06]
    orientation: [0.05, 0.05, 0.3]
    source: operations/handrail_walk.yaml:113:9
  - level: 2
    kind: global
    origin: goal
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: handrail_4/above
    sort_key: 24
    target:
      xyz: [0.0, 0.0, 0.0]
    position:
      sphere: 0.01
    orientation: [0.05, 0.05, 0.05]
    source: operations/handrail_walk.yaml:118:9
  - level: 3
    kind: relative
    origin: path
    name: argos_left
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/handrail_walk.yaml:109:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask swing-left-2]
  - [forbid, r2/left_leg_foot, handrail_1, subtask swing-left-2]
  - [allow, r2/left_leg_foot, handrail_3, dock in subtask dock-left-2]
  - [allow, r2/left_leg/gripper/*, handrail_3, dock in subtask dock-left-2]
  - [forbid, r2/right_leg/gripper/*, handrail_2, subtask swing-right-3]
  - [forbid, r2/right_leg_foot, handrail_2, subtask swing-right-3]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:107:5
- name: dock-right-3
  index: 9
  kind: action
  action:
    dock: r2/right_leg/gripper
    onto: handrail_4
  attached: {}
  acm:
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask swing-left-2]
  - [forbid, r2/left_leg_foot, handrail_1, subtask swing-left-2]
  - [allow, r2/left_leg_foot, handrail_3, dock in subtask dock-left-2]
  - [allow, r2/left_leg/gripper/*, handrail_3, dock in subtask dock-left-2]
  - [forbid, r2/right_leg/gripper/*, handrail_2, subtask swing-right-3]
  - [forbid, r2/right_leg_foot, handrail_2, subtask swing-right-3]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-3]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-3]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/handrail_walk.yaml:123:5
