# planar3: a planar three-link arm for fast unit tests. Units: metres, radians, seconds.
# yaml-language-server: $schema=../../schemas/robot.schema.json
name: planar3
urdf: planar3.urdf
base: base

groups:
  arm: {chain: [base, tip]}
  whole_body: {groups: [arm], floating_base: true}

end_effectors:
  hand: {tip: tip, group: arm, links: [link3, tip]}

limits:
  velocity: {"*": 1.0}
  acceleration: {"*": 2.0}

poses:
  home: {joint1: 0.0, joint2: 0.0, joint3: 0.0}
  folded: {joint1: 0.5, joint2: 2.0, joint3: -2.0}

collision:
  link1:
    - capsule: {a: [0.05, 0, 0], b: [0.45, 0, 0], radius: 0.04}
  link2:
    - capsule: {a: [0.05, 0, 0], b: [0.35, 0, 0], radius: 0.035}
  link3:
    - capsule: {a: [0.05, 0, 0], b: [0.25, 0, 0], radius: 0.03}

disabled_collisions:
  - [link1, link2, adjacent]
  - [link2, link3, adjacent]
