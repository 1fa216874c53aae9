# yaml-language-server: $schema=../schemas/operation.schema.json
# Walking along the handrails of the ARGOS mock-up to the logistics rack: three steps, the
# legs alternating (right, left, right), from handrail_1 to the stance ctb_retrieval.yaml
# starts from (left foot on handrail_3, right foot on handrail_4).
#
# Every step has the same shape:
#   1. open the gripper that lets go (`gripper: ..., command: open`): from here on that foot
#      is no longer a fixed link, and the other foot alone holds R2;
#   2. lift it straight off its handrail, to the handrail's `above` frame (still allowed to
#      touch the bar: it starts on it);
#   3. swing it above the next handrail, now forbidding it to touch the one it left
#      (`acm: forbid`), the torso level under ARGOS relative to the STANCE foot;
#   4. dock it (`dock:` descends onto the bar, closes the gripper, allows that contact, and
#      makes the foot a fixed link of every later motion).
# The very first step has no release and no lift: at the start only the left foot holds a
# handrail (start.attach), and the right foot is free above the floor.
version: 1
name: handrail-walk
description: Walk along the ARGOS mock-up's handrails to the rack, feet alternating.
robot: r2c6
scene: scenes/argos_mockup.yaml

start:
  pose: stow
  attach: {link: r2/left_leg/gripper/tip, to: handrail_1/grasp}

defaults:
  planner: {time_limit: 10.0, seed: 1}
  workspace: {center: r2/waist_center, size: [3.0, 3.0, 3.0]}
  fixed_tolerance: {position: 0.001, orientation: 0.01}   # a gripper on a round bar yields a little

constraints:
  # The ARGOS gimbal holds the torso's roll and pitch, yaw free. It is relative to the foot
  # that holds R2 (a relative constraint follows that foot's pose, and the gimbal's slight
  # drift, without calibration), so each step names the one for its stance foot.
  argos_left:
    frame: r2/waist_center
    relative_to: r2/left_leg/gripper/tip
    orientation: {tolerance: [0.005, 0.005, .inf]}
  argos_right:
    frame: r2/waist_center
    relative_to: r2/right_leg/gripper/tip
    orientation: {tolerance: [0.005, 0.005, .inf]}

subtasks:
  # --- step 1: the right foot to handrail_2, standing on the left ----------------------------
  - name: swing-right-1
    fixed: [r2/left_leg/gripper/tip]
    path: [argos_left]
    goal:
      - frame: r2/waist_center            # the waist midway between the feet, 1.04 m up
        relative_to: handrail_2
        target: {xyz: [-0.225, 0.25, 1.04], rpy_deg: [180, 0, 0]}
        position: {box: [0.10, 0.10, 0.06]}
        orientation: {tolerance: [0.05, 0.05, 0.3]}
      - frame: r2/right_leg/gripper/tip
        relative_to: handrail_2/above
        target: {xyz: [0, 0, 0]}           # on the frame itself (`current` would mean: stay)
        position: {sphere: 0.01}
        orientation: {tolerance: 0.05}
  - name: dock-right-1
    action: {dock: r2/right_leg/gripper, onto: handrail_2}

  # --- step 2: the left foot from handrail_1 to handrail_3, standing on the right ------------
  - name: release-left-1
    action: {gripper: r2/left_leg/gripper, command: open}
  - name: lift-left-1
    fixed: [r2/right_leg/gripper/tip]
    path: [argos_right]
    goal:
      - frame: r2/left_leg/gripper/tip
        relative_to: handrail_1/above
        target: {xyz: [0, 0, 0]}           # on the frame itself (`current` would mean: stay)
        position: {sphere: 0.01}
        orientation: {tolerance: 0.05}
  - name: swing-left-2
    fixed: [r2/right_leg/gripper/tip]
    path: [argos_right]
    acm:   # the start let the whole left foot touch handrail_1: now it must clear it
      forbid: [[r2/left_leg/gripper/*, handrail_1], [r2/left_leg_foot, handrail_1]]
    goal:
      - frame: r2/waist_center            # the waist midway between the feet, 1.04 m up
        relative_to: handrail_3
        target: {xyz: [-0.225, -0.25, 1.04], rpy_deg: [180, 0, 0]}
        position: {box: [0.10, 0.10, 0.06]}
        orientation: {tolerance: [0.05, 0.05, 0.3]}
      - frame: r2/left_leg/gripper/tip
        relative_to: handrail_3/above
        target: {xyz: [0, 0, 0]}           # on the frame itself (`current` would mean: stay)
        position: {sphere: 0.01}
        orientation: {tolerance: 0.05}
  - name: dock-left-2
    action: {dock: r2/left_leg/gripper, onto: handrail_3}

  # --- step 3: the right foot from handrail_2 to handrail_4, standing on the left ------------
  - name: release-right-2
    action: {gripper: r2/right_leg/gripper, command: open}
  - name: lift-right-2
    fixed: [r2/left_leg/gripper/tip]
    path: [argos_left]
    goal:
      - frame: r2/right_leg/gripper/tip
        relative_to: handrail_2/above
        target: {xyz: [0, 0, 0]}           # on the frame itself (`current` would mean: stay)
        position: {sphere: 0.01}
        orientation: {tolerance: 0.05}
  - name: swing-right-3
    fixed: [r2/left_leg/gripper/tip]
    path: [argos_left]
    acm:
      forbid: [[r2/right_leg/gripper/*, handrail_2], [r2/right_leg_foot, handrail_2]]
    goal:
      - frame: r2/waist_center            # the waist midway between the feet, 1.04 m up
        relative_to: handrail_4
        target: {xyz: [-0.225, 0.25, 1.04], rpy_deg: [180, 0, 0]}
        position: {box: [0.10, 0.10, 0.06]}
        orientation: {tolerance: [0.05, 0.05, 0.3]}
      - frame: r2/right_leg/gripper/tip
        relative_to: handrail_4/above
        target: {xyz: [0, 0, 0]}           # on the frame itself (`current` would mean: stay)
        position: {sphere: 0.01}
        orientation: {tolerance: 0.05}
  - name: dock-right-3
    action: {dock: r2/right_leg/gripper, onto: handrail_4}
