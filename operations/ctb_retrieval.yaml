# yaml-language-server: $schema=../schemas/operation.schema.json
# Retrieving a Cargo Transfer Bag (CTB) from a logistics rack, the guiding example of
# "Robonaut 2 and You" (Section V): approach with the left foot on a handrail and the torso
# held level by the ARGOS gimbal, dock the right foot on a second handrail, unbuckle, grasp
# the front strap and pull the bag out, grasp a side strap, and carry the bag with both hands.
#
# Plan it with `r2op plan operations/ctb_retrieval.yaml`; the scene, its frames and the
# numbers the goals below are chosen from are in scenes/argos_mockup.yaml.
version: 1
name: ctb-retrieval
description: Retrieve a CTB from the rack in the ARGOS handrail mock-up.
robot: r2c6
scene: scenes/argos_mockup.yaml

start:
  pose: stow
  attach: {link: r2/left_leg/gripper/tip, to: handrail_3/grasp}   # places R2 in the world

defaults:
  planner: {time_limit: 10.0, seed: 1}
  workspace: {center: r2/waist_center, size: [3.0, 3.0, 3.0]}
  fixed_tolerance: {position: 0.001, orientation: 0.01}   # a gripper on a round bar yields a little

constraints:
  argos:                                  # the gravity-offload gimbal: torso roll and pitch
    frame: r2/waist_center                # held relative to the stance foot, yaw free
    relative_to: r2/left_leg/gripper/tip
    orientation: {tolerance: [0.005, 0.005, .inf]}
  hold_ctb:                               # both hands on the bag keep their relative pose
    frame: r2/left_palm
    relative_to: r2/right_palm
    position: {sphere: 0.005}
    orientation: {tolerance: 0.01}

subtasks:
  # --- the approach: only the left foot holds; the whole body and the floating base move --
  - name: approach-rack
    description: Lean towards the rack on the left foot; put the right foot above handrail 4.
    fixed: [r2/left_leg/gripper/tip]
    path: [argos]
    goal:
      # Where the waist must end decides every later reach: with both feet down the legs stay
      # put, and only the arms move. 0.94 m behind and 0.45 m below the bag's centre puts its
      # straps and buckle 0.55-0.65 m in front of the waist at about shoulder height.
      - frame: r2/waist_center            # its z points down: level is rpy [180, 0, 0]
        relative_to: ctb
        target: {xyz: [-0.94, 0.0, -0.45], rpy_deg: [180, 0, 0]}
        position: {box: [0.04, 0.04, 0.04]}
        orientation: {tolerance: [0.05, 0.05, 0.1]}
      - frame: r2/right_leg/gripper/tip   # onto the frame 6 cm above the bar, lined up
        relative_to: handrail_4/above     # with it; the dock action then descends
        target: {xyz: [0, 0, 0]}          # (omitted, `current`, would mean: stay where it is)
        position: {sphere: 0.01}
        orientation: {tolerance: 0.05}
    acm:
      allow: [[ctb, rack]]                # the bag rests on its shelf (kept until changed)

  - name: dock-right-foot
    description: The handrail rendezvous; the right gripper closes and is fixed from now on.
    action: {dock: r2/right_leg/gripper, onto: handrail_4}

  # --- manipulation: both feet fixed, the torso still held by ARGOS; the arms move ---------
  - name: press-buckle
    description: Unclasp the restraint with the left hand's finger tips.
    fixed: [r2/left_leg/gripper/tip, r2/right_leg/gripper/tip]
    path: [argos]
    goal: {waypoints: ctb/press_buckle}

  - name: grab-front-strap
    description: Hook the right hand into the front strap (its fingers may touch the bag).
    fixed: [r2/left_leg/gripper/tip, r2/right_leg/gripper/tip]
    path: [argos]
    goal: {waypoints: ctb/right_grasp}

  - name: take-bag
    description: The bag now moves with the right palm.
    action: {grasp: r2/right_palm, object: ctb}

  - name: pull-bag
    description: Slide the bag 10 cm out of the rack along its shelf.
    fixed: [r2/left_leg/gripper/tip, r2/right_leg/gripper/tip]
    path: [argos]
    goal:
      # A goal on the held bag itself: the planner moves the right palm that holds it.
      # The bag's centre starts at [0.22, 0, 0.125] from the shelf's front edge.
      - frame: ctb
        relative_to: rack/front
        target: {xyz: [0.12, 0.0, 0.13]}
        position: {box: [0.02, 0.02, 0.01]}
        orientation: {tolerance: 0.1}

  - name: grab-side-strap
    description: Take the left side strap with the left hand.
    # The goal is relative to the bag, which the right palm holds: without the right palm
    # fixed, the planner would move the bag to meet the left hand. It holds the bag still.
    fixed: [r2/left_leg/gripper/tip, r2/right_leg/gripper/tip, r2/right_palm]
    path: [argos]
    goal: {waypoints: ctb/left_grasp}

  - name: carry-bag
    description: Draw the bag clear of the rack with both hands, leaning back on both feet.
    # The waist goal makes the held foot the root: the whole body moves (both feet held,
    # a closed chain) with the torso level and the palms in their relative pose.
    fixed: [r2/left_leg/gripper/tip, r2/right_leg/gripper/tip]
    path: [argos, hold_ctb]
    goal:
      - frame: ctb
        relative_to: rack/front
        target: {xyz: [-0.25, 0.0, 0.16]}
        position: {box: [0.05, 0.05, 0.04]}
        orientation: {tolerance: 0.15}
      - frame: r2/waist_center
        relative_to: rack/front
        target: {xyz: [-0.86, 0.0, -0.31], rpy_deg: [180, 0, 0]}
        position: {box: [0.05, 0.05, 0.05]}
        orientation: {tolerance: [0.05, 0.05, 0.1]}
