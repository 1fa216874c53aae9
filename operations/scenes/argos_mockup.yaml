# yaml-language-server: $schema=../../schemas/scene.schema.json
# The simulated space-station handrail mock-up that R2 works in under the ARGOS
# gravity-offload gimbal: a floor-mounted row of handrails, a logistics rack, and a Cargo
# Transfer Bag (CTB) in the rack (Section V of "Robonaut 2 and You").
#
# World frame: z up, floor at z = 0, x forward (towards the rack), y to R2's left.
#
# Handrails are round bars 2.5 cm thick and 0.5 m long running along x, their centre line
# 0.10 m above the floor on two standoffs, 0.45 m apart along x and alternately 0.25 m left
# and right of the centre line, so a walk along them (handrail_walk.yaml) steps right, left,
# right...
# Each has a `grasp` frame on the centre line, oriented as a leg gripper's tip frame is when
# it holds the bar (tip z down onto the bar, x across it), and an `above` frame 6 cm over it,
# where a swing foot goes before the dock action's straight descent.
#
# Numbers worth knowing when you write goals against this scene (measured on r2c6):
# - the palm frames r2/left_palm and r2/right_palm sit at the wrist; the fingers reach about
#   0.21 m along the palm's +x. A palm target stands 0.15-0.21 m back from what the
#   fingers touch.
# - R2's torso is wide and its upper arms are thick: the hands work well 0.55-0.65 m in front
#   of the waist, 0.25-0.35 m to its side and 0.4-0.5 m above it (about shoulder height),
#   with the fingers pointing forward or turned inwards. Straight in front of the chest
#   (|y| < 0.2 m) the arms collide with the torso. The CTB frames below are placed, and the
#   palm orientations chosen, so that every grasp falls in that region once R2 has
#   approached the rack (ctb_retrieval.yaml: waist 0.94 m behind and 0.45 m below the CTB).
version: 1
description: ARGOS handrail mock-up with a logistics rack and a CTB

objects:
  floor:
    pose: {xyz: [0.6, 0.0, -0.01]}
    shapes:
      - box: [4.0, 3.0, 0.02]

  # The row, in walking order (handrail_walk.yaml walks it from handrail_1 to handrail_4);
  # R2 retrieves the CTB (ctb_retrieval.yaml) standing on the last two.
  handrail_1:
    pose: {xyz: [-0.90, 0.25, 0.10]}
    shapes: &handrail_shapes
      - cylinder: {radius: 0.0125, length: 0.5}   # the bar, its axis turned onto x
        pose: {rpy_deg: [0, 90, 0]}
      - box: [0.03, 0.03, 0.09]           # front standoff
        pose: {xyz: [0.22, 0.0, -0.055]}
      - box: [0.03, 0.03, 0.09]           # rear standoff
        pose: {xyz: [-0.22, 0.0, -0.055]}
    frames: &handrail_frames
      grasp: {rpy_deg: [180, 0, 90]}
      above: {xyz: [0.0, 0.0, 0.06], rpy_deg: [180, 0, 90]}
  handrail_2:
    pose: {xyz: [-0.45, -0.25, 0.10]}
    shapes: *handrail_shapes
    frames: *handrail_frames
  handrail_3:                             # the left foot's, in front of the rack
    pose: {xyz: [0.0, 0.25, 0.10]}
    shapes: *handrail_shapes
    frames: *handrail_frames
  handrail_4:                             # the right foot's, in front of the rack
    pose: {xyz: [0.45, -0.25, 0.10]}
    shapes: *handrail_shapes
    frames: *handrail_frames

  rack:                                   # an open-fronted logistics rack, front at x = 0.85
    pose: {xyz: [1.10, 0.0, 0.0]}
    shapes:
      - box: [0.04, 1.0, 2.0]             # back panel
        pose: {xyz: [0.23, 0.0, 1.0]}
      - box: [0.5, 0.04, 2.0]             # left side panel
        pose: {xyz: [0.0, 0.48, 1.0]}
      - box: [0.5, 0.04, 2.0]             # right side panel
        pose: {xyz: [0.0, -0.48, 1.0]}
      - box: [0.5, 0.92, 0.03]            # the CTB's shelf, its top at z = 1.465
        pose: {xyz: [0.0, 0.0, 1.45]}
      - box: [0.5, 0.92, 0.03]            # the shelf above it
        pose: {xyz: [0.0, 0.0, 1.90]}
    frames:
      front: {xyz: [-0.25, 0.0, 1.465]}   # the front edge of the CTB's shelf, at its middle

  ctb:                                    # a soft Cargo Transfer Bag, a virtual object
    # On its shelf, front face (x = -0.215 in its frame) flush with the rack's front.
    pose: {xyz: [1.07, 0.0, 1.59]}
    shapes:
      - box: [0.43, 0.43, 0.25]
    frames:
      # Each frame is where a hand works, oriented as that hand's palm frame is when it does
      # (palm x = the fingers' direction, palm z = out of the palm). The waypoint sets below
      # place the palm relative to them.
      #
      # The front strap, a carry handle across the front face right of centre. The right
      # hand hooks it palm down, fingers turned 45 degrees inwards (towards +y): the wrist
      # then stays 0.27 m right of the bag's centre line, clear of the chest.
      strap_front: {xyz: [-0.215, -0.15, 0.0], rpy_deg: [180, 0, 45]}
      # The side straps, on the side faces near the front. A hand takes one with its palm
      # flat against the side (palm facing the bag, thumb up), fingers forward and turned 20
      # degrees towards the bag.
      strap_left: {xyz: [-0.10, 0.215, 0.0], rpy_deg: [90, 0, -20]}
      strap_right: {xyz: [-0.10, -0.215, 0.0], rpy_deg: [-90, 0, 20]}
      # The restraint's push button, on the front face left of centre, pressed with the left
      # hand's finger tips, palm down, fingers turned 45 degrees inwards (towards -y).
      buckle: {xyz: [-0.215, 0.15, 0.06], rpy_deg: [180, 0, -45]}
    waypoints:
      # Targets are the palm's pose in the named frame (identity rotation: the palm lines up
      # with the frame). `contact: true` lets the listed links touch the bag from there on.
      press_buckle:                       # the left hand pushes the restraint's button
        frame: r2/left_palm
        allow: [r2/left_index_*, r2/left_middle_*, r2/left_ring_*, r2/left_little_*]
        sequence:
          - relative_to: buckle           # 7 cm short of the button, along the fingers
            target: {xyz: [-0.27, 0.0, 0.0]}
            position: {sphere: 0.02}
            orientation: {tolerance: 0.3}
          - relative_to: buckle           # finger tips 1 cm into the button
            target: {xyz: [-0.20, 0.0, 0.0]}
            position: {sphere: 0.01}
            orientation: {tolerance: 0.2}
            contact: true
          - relative_to: buckle           # back off: 12 cm straight back (world -x), 5 cm up,
            target: {xyz: [-0.285, 0.085, -0.05]}   # so the bag can be pulled past the hand
            position: {sphere: 0.02}
            orientation: {tolerance: 0.3}
      right_grasp:                        # the right hand hooks its fingers into the front strap
        frame: r2/right_palm
        allow: [r2/right_palm, r2/right_index_*, r2/right_middle_*, r2/right_ring_*, r2/right_little_*, r2/right_thumb_*]
        sequence:
          - relative_to: strap_front      # 9 cm back along the fingers and 5 cm above (z is down)
            target: {xyz: [-0.26, 0.0, -0.05]}
            position: {sphere: 0.02}
            orientation: {tolerance: 0.3}
          - relative_to: strap_front      # finger tips 4 cm behind the strap
            target: {xyz: [-0.17, 0.0, 0.0]}
            position: {sphere: 0.01}
            orientation: {tolerance: 0.15}
            contact: true
      left_grasp:                         # the left hand takes the left side strap
        frame: r2/left_palm
        allow: [r2/left_palm, r2/left_index_*, r2/left_middle_*, r2/left_ring_*, r2/left_little_*, r2/left_thumb_*]
        sequence:
          - relative_to: strap_left       # 8 cm further back, 5 cm off the side, 3 cm higher
            target: {xyz: [-0.21, 0.03, -0.08]}
            position: {sphere: 0.02}
            orientation: {tolerance: 0.3}
          - relative_to: strap_left       # the palm 7.5 cm off the side, fingers along the strap
            target: {xyz: [-0.13, 0.0, -0.035]}
            position: {sphere: 0.01}
            orientation: {tolerance: 0.15}
            contact: true
      right_side_grasp:                   # the same on the right side strap (mirror image)
        frame: r2/right_palm
        allow: [r2/right_palm, r2/right_index_*, r2/right_middle_*, r2/right_ring_*, r2/right_little_*, r2/right_thumb_*]
        sequence:
          - relative_to: strap_right
            target: {xyz: [-0.21, -0.03, -0.08]}
            position: {sphere: 0.02}
            orientation: {tolerance: 0.3}
          - relative_to: strap_right
            target: {xyz: [-0.13, 0.0, -0.035]}
            position: {sphere: 0.01}
            orientation: {tolerance: 0.15}
            contact: true
