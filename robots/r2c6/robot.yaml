# Robonaut 2, configuration C6: what the URDF cannot say.
# yaml-language-server: $schema=../../schemas/robot.schema.json
# Units: metres, radians, seconds.
name: r2c6
urdf: r2c6.urdf
base: r2/robot_base          # the free-flyer joint sits above this link (R2 has no fixed base)

groups:
  torso: {joints: [r2/waist/joint0]}
  left_arm: {chain: [r2/waist_center, r2/left_palm]}
  right_arm: {chain: [r2/waist_center, r2/right_palm]}
  left_leg: {chain: [r2/pelvis, r2/left_leg/gripper/tip]}
  right_leg: {chain: [r2/pelvis, r2/right_leg/gripper/tip]}
  arms: {groups: [left_arm, right_arm]}
  legs: {groups: [left_leg, right_leg]}
  upper_body: {groups: [torso, left_arm, right_arm]}
  lower_body: {groups: [legs, torso], floating_base: true}
  whole_body: {groups: [torso, left_arm, right_arm, left_leg, right_leg], floating_base: true}

end_effectors:
  left_hand:
    tip: r2/left_palm
    group: left_arm
    links: [r2/left_palm, r2/left_thumb_*, r2/left_index_*, r2/left_middle_*, r2/left_ring_*, r2/left_little_*]
  right_hand:
    tip: r2/right_palm
    group: right_arm
    links: [r2/right_palm, r2/right_thumb_*, r2/right_index_*, r2/right_middle_*, r2/right_ring_*, r2/right_little_*]
  left_foot:
    tip: r2/left_leg/gripper/tip
    group: left_leg
    links: [r2/left_leg_foot, r2/left_leg/gripper/*]
    gripper: true
  right_foot:
    tip: r2/right_leg/gripper/tip
    group: right_leg
    links: [r2/right_leg_foot, r2/right_leg/gripper/*]
    gripper: true

# Trajectory-generation limits (r2op's choice, well inside the hardware's): the first
# matching pattern wins.
limits:
  velocity: {"r2/waist/*": 0.3, "r2/*_arm/*": 0.6, "r2/*_leg/*": 0.3}
  acceleration: {"r2/waist/*": 0.6, "r2/*_arm/*": 1.2, "r2/*_leg/*": 0.6}

poses:
  stow:
    r2/waist/joint0: 0.0
    r2/left_arm/joint0: 0.0
    r2/left_arm/joint1: -0.2
    r2/left_arm/joint2: -1.6
    r2/left_arm/joint3: -1.9
    r2/left_arm/joint4: 0.0
    r2/left_arm/wrist/pitch: 0.0
    r2/left_arm/wrist/yaw: 0.0
    r2/right_arm/joint0: 0.0
    r2/right_arm/joint1: -0.2
    r2/right_arm/joint2: 1.6
    r2/right_arm/joint3: -1.9
    r2/right_arm/joint4: 0.0
    r2/right_arm/wrist/pitch: 0.0
    r2/right_arm/wrist/yaw: 0.0
    r2/left_leg/joint0: 0.0
    r2/left_leg/joint1: 0.0
    r2/left_leg/joint2: 0.0
    r2/left_leg/joint3: 1.2
    r2/left_leg/joint4: 0.0
    r2/left_leg/joint5: 1.2
    r2/left_leg/joint6: 0.0
    r2/right_leg/joint0: 0.0
    r2/right_leg/joint1: 0.0
    r2/right_leg/joint2: 0.0
    r2/right_leg/joint3: 1.2
    r2/right_leg/joint4: 0.0
    r2/right_leg/joint5: 1.2
    r2/right_leg/joint6: 0.0
  ready:
    r2/waist/joint0: 0.0
    r2/left_arm/joint0: 0.3
    r2/left_arm/joint1: -0.6
    r2/left_arm/joint2: -1.9
    r2/left_arm/joint3: -1.3
    r2/left_arm/joint4: 0.0
    r2/left_arm/wrist/pitch: 0.0
    r2/left_arm/wrist/yaw: 0.0
    r2/right_arm/joint0: -0.3
    r2/right_arm/joint1: -0.6
    r2/right_arm/joint2: 1.9
    r2/right_arm/joint3: -1.3
    r2/right_arm/joint4: 0.0
    r2/right_arm/wrist/pitch: 0.0
    r2/right_arm/wrist/yaw: 0.0
    r2/left_leg/joint0: 0.0
    r2/left_leg/joint1: 0.3
    r2/left_leg/joint2: 0.0
    r2/left_leg/joint3: 0.8
    r2/left_leg/joint4: 0.0
    r2/left_leg/joint5: 0.8
    r2/left_leg/joint6: 0.0
    r2/right_leg/joint0: 0.0
    r2/right_leg/joint1: 0.3
    r2/right_leg/joint2: 0.0
    r2/right_leg/joint3: 0.8
    r2/right_leg/joint4: 0.0
    r2/right_leg/joint5: 0.8
    r2/right_leg/joint6: 0.0
