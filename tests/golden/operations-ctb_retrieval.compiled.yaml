# compiled by r2op: ordered constraint stacks, solved level by level
operation: ctb-retrieval
file: operations/ctb_retrieval.yaml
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:39:13
  - level: 1
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:40:12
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
    source: operations/ctb_retrieval.yaml:39:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/waist_center
    relative_to: ctb
    sort_key: 14
    target:
      xyz: [-0.94, 0.0, -0.45]
      rpy: [3.141592653589793, 0.0, 0.0]
    position:
      box: [0.04, 0.04, 0.04]
    orientation: [0.05, 0.05, 0.1]
    source: operations/ctb_retrieval.yaml:45:9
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
    source: operations/ctb_retrieval.yaml:50:9
  - level: 3
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:40:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:37:5
- name: dock-right-foot
  index: 1
  kind: action
  action:
    dock: r2/right_leg/gripper
    onto: handrail_4
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-foot]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:58:5
- name: press-buckle
  index: 2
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:65:13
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:65:38
  - level: 2
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:66:12
  waypoints:
  - index: 0
    contact: false
    goal_stack:
    - level: 0
      kind: global
      origin: goal
      name: ctb/press_buckle[0]
      frame: r2/left_palm
      relative_to: ctb/buckle
      sort_key: 11
      target:
        xyz: [-0.27, 0.0, 0.0]
      position:
        sphere: 0.02
      orientation: [0.3, 0.3, 0.3]
      source: operations/ctb_retrieval.yaml:67:23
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:65:13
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:65:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: operations/ctb_retrieval.yaml:66:12
  - index: 1
    contact: true
    goal_stack:
    - level: 0
      kind: global
      origin: goal
      name: ctb/press_buckle[1]
      frame: r2/left_palm
      relative_to: ctb/buckle
      sort_key: 11
      target:
        xyz: [-0.2, 0.0, 0.0]
      position:
        sphere: 0.01
      orientation: [0.2, 0.2, 0.2]
      source: operations/ctb_retrieval.yaml:67:23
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:65:13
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:65:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: operations/ctb_retrieval.yaml:66:12
  - index: 2
    contact: false
    goal_stack:
    - level: 0
      kind: global
      origin: goal
      name: ctb/press_buckle[2]
      frame: r2/left_palm
      relative_to: ctb/buckle
      sort_key: 11
      target:
        xyz: [-0.285, 0.085, -0.05]
      position:
        sphere: 0.02
      orientation: [0.3, 0.3, 0.3]
      source: operations/ctb_retrieval.yaml:67:23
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:65:13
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:65:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: operations/ctb_retrieval.yaml:66:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-foot]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:63:5
- name: grab-front-strap
  index: 3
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:71:13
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:71:38
  - level: 2
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:72:12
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
        xyz: [-0.26, 0.0, -0.05]
      position:
        sphere: 0.02
      orientation: [0.3, 0.3, 0.3]
      source: operations/ctb_retrieval.yaml:73:23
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:71:13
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:71:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: operations/ctb_retrieval.yaml:72:12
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
        xyz: [-0.17, 0.0, 0.0]
      position:
        sphere: 0.01
      orientation: [0.15, 0.15, 0.15]
      source: operations/ctb_retrieval.yaml:73:23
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:71:13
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:71:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: operations/ctb_retrieval.yaml:72:12
  planner:
    seed: 1
    time_limit: 10.0
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/left_index_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_middle_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_ring_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_little_*, ctb, contact waypoints of subtask press-buckle]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:69:5
- name: take-bag
  index: 4
  kind: action
  action:
    grasp: r2/right_palm
    object: ctb
  attached: {}
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/left_index_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_middle_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_ring_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_little_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/right_palm, ctb, grasp in subtask take-bag]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-bag]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:75:5
- name: pull-bag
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:81:13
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:81:38
  - level: 2
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:82:12
  goal_stack:
  - level: 0
    kind: global
    origin: goal
    name: null
    frame: ctb
    relative_to: rack/front
    sort_key: 12
    target:
      xyz: [0.12, 0.0, 0.13]
    position:
      box: [0.02, 0.02, 0.01]
    orientation: [0.1, 0.1, 0.1]
    source: operations/ctb_retrieval.yaml:86:9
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:81:13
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:81:38
  - level: 3
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 1
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:82:12
  planner:
    seed: 1
    time_limit: 10.0
  attached:
    ctb: r2/right_palm
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/left_index_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_middle_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_ring_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_little_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/right_palm, ctb, grasp in subtask take-bag]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-bag]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:79:5
- name: grab-side-strap
  index: 6
  kind: motion
  root:
    frame: r2/waist_center
    reason: upper-body
  moving_joints: [r2/left_arm/joint0, r2/left_arm/joint1, r2/left_arm/joint2, r2/left_arm/joint3, r2/left_arm/joint4,
    r2/left_arm/wrist/pitch, r2/left_arm/wrist/yaw, r2/right_arm/joint0, r2/right_arm/joint1, r2/right_arm/joint2,
    r2/right_arm/joint3, r2/right_arm/joint4, r2/right_arm/wrist/pitch, r2/right_arm/wrist/yaw]
  floating_base: false
  path_stack:
  - level: 0
    kind: global
    origin: fixed
    name: null
    frame: r2/right_palm
    relative_to: world
    sort_key: 11
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:96:64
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:96:13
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:96:38
  - level: 3
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 1
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:97:12
  waypoints:
  - index: 0
    contact: false
    goal_stack:
    - level: 0
      kind: global
      origin: fixed
      name: null
      frame: r2/right_palm
      relative_to: world
      sort_key: 11
      target: captured at subtask start
      position:
        sphere: 0.001
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:96:64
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:96:13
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:96:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: operations/ctb_retrieval.yaml:97:12
    - level: 4
      kind: relative
      origin: goal
      name: ctb/left_grasp[0]
      frame: r2/left_palm
      relative_to: ctb/strap_left
      sort_key: 2
      target:
        xyz: [-0.21, 0.03, -0.08]
      position:
        sphere: 0.02
      orientation: [0.3, 0.3, 0.3]
      source: operations/ctb_retrieval.yaml:98:23
  - index: 1
    contact: true
    goal_stack:
    - level: 0
      kind: global
      origin: fixed
      name: null
      frame: r2/right_palm
      relative_to: world
      sort_key: 11
      target: captured at subtask start
      position:
        sphere: 0.001
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:96:64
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:96:13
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
      orientation: [0.01, 0.01, 0.01]
      source: operations/ctb_retrieval.yaml:96:38
    - level: 3
      kind: relative
      origin: path
      name: argos
      frame: r2/waist_center
      relative_to: r2/left_leg/gripper/tip
      sort_key: 1
      target: captured at subtask start
      orientation: [0.005, 0.005, .inf]
      source: operations/ctb_retrieval.yaml:97:12
    - level: 4
      kind: relative
      origin: goal
      name: ctb/left_grasp[1]
      frame: r2/left_palm
      relative_to: ctb/strap_left
      sort_key: 2
      target:
        xyz: [-0.13, 0.0, -0.035]
      position:
        sphere: 0.01
      orientation: [0.15, 0.15, 0.15]
      source: operations/ctb_retrieval.yaml:98:23
  planner:
    seed: 1
    time_limit: 10.0
  attached:
    ctb: r2/right_palm
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/left_index_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_middle_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_ring_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/left_little_*, ctb, contact waypoints of subtask press-buckle]
  - [allow, r2/right_palm, ctb, grasp in subtask take-bag]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-bag]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:92:5
- name: carry-bag
  index: 7
  kind: motion
  root:
    frame: r2/left_leg/gripper/tip
    reason: held
  moving_joints: [r2/left_leg/joint6, r2/left_leg/joint5, r2/left_leg/joint4, r2/left_leg/joint3, r2/left_leg/joint2,
    r2/left_leg/joint1, r2/left_leg/joint0, r2/waist/joint0, r2/right_arm/joint0, r2/right_arm/joint1,
    r2/right_arm/joint2, r2/right_arm/joint3, r2/right_arm/joint4, r2/right_arm/wrist/pitch, r2/right_arm/wrist/yaw,
    r2/right_leg/joint0, r2/right_leg/joint1, r2/right_leg/joint2, r2/right_leg/joint3, r2/right_leg/joint4,
    r2/right_leg/joint5, r2/right_leg/joint6, r2/left_arm/joint0, r2/left_arm/joint1, r2/left_arm/joint2,
    r2/left_arm/joint3, r2/left_arm/joint4, r2/left_arm/wrist/pitch, r2/left_arm/wrist/yaw]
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
    source: operations/ctb_retrieval.yaml:104:13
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
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:104:38
  - level: 2
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:105:12
  - level: 3
    kind: relative
    origin: path
    name: hold_ctb
    frame: r2/left_palm
    relative_to: r2/right_palm
    sort_key: 12
    target: captured at subtask start
    position:
      sphere: 0.005
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:105:19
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
    source: operations/ctb_retrieval.yaml:104:13
  - level: 1
    kind: global
    origin: goal
    name: null
    frame: r2/waist_center
    relative_to: rack/front
    sort_key: 14
    target:
      xyz: [-0.86, 0.0, -0.31]
      rpy: [3.141592653589793, 0.0, 0.0]
    position:
      box: [0.05, 0.05, 0.05]
    orientation: [0.05, 0.05, 0.1]
    source: operations/ctb_retrieval.yaml:112:9
  - level: 2
    kind: global
    origin: fixed
    name: null
    frame: r2/right_leg/gripper/tip
    relative_to: world
    sort_key: 24
    target: captured at subtask start
    position:
      sphere: 0.001
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:104:38
  - level: 3
    kind: global
    origin: goal
    name: null
    frame: ctb
    relative_to: rack/front
    sort_key: 26
    target:
      xyz: [-0.25, 0.0, 0.16]
    position:
      box: [0.05, 0.05, 0.04]
    orientation: [0.15, 0.15, 0.15]
    source: operations/ctb_retrieval.yaml:107:9
  - level: 4
    kind: relative
    origin: path
    name: argos
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    sort_key: 0
    target: captured at subtask start
    orientation: [0.005, 0.005, .inf]
    source: operations/ctb_retrieval.yaml:105:12
  - level: 5
    kind: relative
    origin: path
    name: hold_ctb
    frame: r2/left_palm
    relative_to: r2/right_palm
    sort_key: 4
    target: captured at subtask start
    position:
      sphere: 0.005
    orientation: [0.01, 0.01, 0.01]
    source: operations/ctb_retrieval.yaml:105:19
  planner:
    seed: 1
    time_limit: 10.0
  attached:
    ctb: r2/right_palm
  acm:
  - [allow, r2/left_leg_foot, handrail_3, start attach]
  - [allow, r2/left_leg/gripper/*, handrail_3, start attach]
  - [allow, ctb, rack, subtask approach-rack]
  - [allow, r2/right_leg_foot, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_leg/gripper/*, handrail_4, dock in subtask dock-right-foot]
  - [allow, r2/right_palm, ctb, grasp in subtask take-bag]
  - [allow, r2/right_thumb_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_index_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_middle_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_ring_*, ctb, grasp in subtask take-bag]
  - [allow, r2/right_little_*, ctb, grasp in subtask take-bag]
  - [allow, r2/left_palm, ctb, contact waypoints of subtask grab-side-strap]
  - [allow, r2/left_index_*, ctb, contact waypoints of subtask grab-side-strap]
  - [allow, r2/left_middle_*, ctb, contact waypoints of subtask grab-side-strap]
  - [allow, r2/left_ring_*, ctb, contact waypoints of subtask grab-side-strap]
  - [allow, r2/left_little_*, ctb, contact waypoints of subtask grab-side-strap]
  - [allow, r2/left_thumb_*, ctb, contact waypoints of subtask grab-side-strap]
  workspace:
    center: r2/waist_center
    size: [3.0, 3.0, 3.0]
  source: operations/ctb_retrieval.yaml:100:5
