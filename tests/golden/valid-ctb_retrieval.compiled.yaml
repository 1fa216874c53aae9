# compiled by r2op: ordered constraint stacks, solved level by level
operation: ctb-retrieval
file: tests/corpus/valid/ctb_retrieval.yaml
robot: r2c6
subtasks:
- name: approach-rack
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
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:64:13
  - level: 1
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: tests/corpus/valid/ctb_retrieval.yaml:65:12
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
    source: tests/corpus/valid/ctb_retrieval.yaml:64:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/waist_center
    relative_to: ctb
    sort_key: 14
    target:
      xyz: [-0.55, 0.0, 0.1]
    position:
      box: [0.1, 0.1, 0.1]
    orientation: [0.05, 0.05, 0.2]
    source: tests/corpus/valid/ctb_retrieval.yaml:67:9
  - level: 2
    kind: global
    origin: goal
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: handrail_2
    sort_key: 24
    target:
      xyz: [0.0, 0.0, 0.05]
    position:
      cylinder:
        radius: 0.02
        length: 0.04
    source: tests/corpus/valid/ctb_retrieval.yaml:72:9
  - level: 3
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: tests/corpus/valid/ctb_retrieval.yaml:65:12
  planner:
    seed: 1
    time_limit: 5.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg/gripper/*, handrail_2, subtask approach-rack]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:63:5
- name: dock-right
  index: 1
  kind: action
  action:
    dock: r2/right_leg/gripper
    onto: handrail_2
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:79:5
- name: grab-strap
  index: 2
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
    source: tests/corpus/valid/ctb_retrieval.yaml:83:13
  - level: 1
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 14
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:83:38
  - level: 2
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: tests/corpus/valid/ctb_retrieval.yaml:84:12
  waypoints:
  - index: 0
    contact: false
    goal_stack:
    - level: 0
      kind: global
      origin: goal
      name: ctb/right_grasp[0]
      frame: r2/right_palm
      relative_to: ctb/strap_front
      sort_key: 11
      target:
        xyz: [-0.1, 0.0, 0.0]
      position:
        sphere: 0.01
      source: tests/corpus/valid/ctb_retrieval.yaml:85:23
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
      source: tests/corpus/valid/ctb_retrieval.yaml:83:13
    - level: 2
      kind: global
      origin: fixed
      name: null
      frame: r2/right_leg/gripper/tip
      relative_to: world
      sort_key: 14
      target: captured at subtask start
      position:
        sphere: 0.001
      orientation: [0.005, 0.005, 0.005]
      source: tests/corpus/valid/ctb_retrieval.yaml:83:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: tests/corpus/valid/ctb_retrieval.yaml:84:12
  - index: 1
    contact: true
    goal_stack:
    - level: 0
      kind: global
      origin: goal
      name: ctb/right_grasp[1]
      frame: r2/right_palm
      relative_to: ctb/strap_front
      sort_key: 11
      target:
        xyz: [0.0, 0.0, 0.0]
      position:
        sphere: 0.005
      orientation: [0.05235987755982989, 0.05235987755982989, 0.05235987755982989]
      source: tests/corpus/valid/ctb_retrieval.yaml:85:23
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
      source: tests/corpus/valid/ctb_retrieval.yaml:83:13
    - level: 2
      kind: global
      origin: fixed
      name: null
      frame: r2/right_leg/gripper/tip
      relative_to: world
      sort_key: 14
      target: captured at subtask start
      position:
        sphere: 0.001
      orientation: [0.005, 0.005, 0.005]
      source: tests/corpus/valid/ctb_retrieval.yaml:83:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: tests/corpus/valid/ctb_retrieval.yaml:84:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:82:5
- name: close-hand
  index: 3
  kind: action
  action:
    gripper: r2/right_hand
    command: close
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_index_*, ctb, contact waypoints of subtask grab-strap]
  - [allow, r2/right_middle_*, ctb, contact waypoints of subtask grab-strap]
  - [allow, r2/right_thumb_*, ctb, contact waypoints of subtask grab-strap]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:86:5
- name: take-ctb
  index: 4
  kind: action
  action:
    grasp: r2/right_palm
    object: ctb
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_palm, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-ctb]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:88:5
- name: pull-ctb
  index: 5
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
    source: tests/corpus/valid/ctb_retrieval.yaml:91:13
  - level: 1
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 14
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:91:38
  - level: 2
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: tests/corpus/valid/ctb_retrieval.yaml:93:9
  - level: 3
    kind: relative
    origin: path
    name: null
    frame: ctb
    relative_to: r2/right_palm
    sort_key: 12
    target: captured at subtask start
    position:
      sphere: 0.002
    source: tests/corpus/valid/ctb_retrieval.yaml:94:9
  goal_stack:
  - level: 0
    kind: global
    origin: goal
    name: null
    frame: r2/right_palm
    relative_to: world
    sort_key: 11
    target:
      xyz: [0.7, 0.0, 0.6]
      rpy: [0.0, 0.0, 3.141592653589793]
    position:
      box: [0.05, 0.05, 0.05]
    orientation: [0.03490658503988659, 0.03490658503988659, 0.08726646259971647]
    source: tests/corpus/valid/ctb_retrieval.yaml:96:9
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
    source: tests/corpus/valid/ctb_retrieval.yaml:91:13
  - level: 2
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 14
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:91:38
  - level: 3
    kind: relative
    origin: path
    name: null
    frame: ctb
    relative_to: r2/right_palm
    sort_key: 0
    target: captured at subtask start
    position:
      sphere: 0.002
    source: tests/corpus/valid/ctb_retrieval.yaml:94:9
  - level: 4
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 1
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: tests/corpus/valid/ctb_retrieval.yaml:93:9
  planner:
    seed: 1
    time_limit: 10.0
  attached:
    ctb: r2/right_palm
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_palm, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-ctb]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask pull-ctb]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:90:5
- name: release-ctb
  index: 6
  kind: action
  action:
    release: ctb
  attached:
    ctb: r2/right_palm
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_palm, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-ctb]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask pull-ctb]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:103:5
- name: stow-arms
  index: 7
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
    source: tests/corpus/valid/ctb_retrieval.yaml:106:13
  - level: 1
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 24
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:106:38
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
    source: tests/corpus/valid/ctb_retrieval.yaml:106:13
  - level: 1
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 24
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:106:38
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
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_palm, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-ctb]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask pull-ctb]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:105:5
- name: turn-waist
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
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:109:13
  - level: 1
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 24
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:109:38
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
    source: tests/corpus/valid/ctb_retrieval.yaml:109:13
  - level: 1
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 24
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.005, 0.005, 0.005]
    source: tests/corpus/valid/ctb_retrieval.yaml:109:38
  joint_goal:
    r2/waist/joint0: 0.3
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_1, start attach]
  - [allow, r2/right_leg_foot, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_leg/gripper/*, handrail_2, dock in subtask dock-right]
  - [allow, r2/right_palm, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-ctb]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-ctb]
  - [forbid, r2/left_leg/gripper/*, handrail_1, subtask pull-ctb]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: tests/corpus/valid/ctb_retrieval.yaml:108:5
