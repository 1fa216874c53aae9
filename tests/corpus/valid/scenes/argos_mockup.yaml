# The ARGOS mock-up: two handrails on the floor and a rack holding a bag.
version: 1
description: ARGOS mock-up with two handrails, a rack and a cargo transfer bag.
objects:
  handrail_1:
    pose: {xyz: [0.0, 0.0, 0.0]}
    shapes:
      - cylinder: {radius: 0.0175, length: 0.60}
        pose: {rpy_deg: [0, 90, 0]}
    frames:
      grasp: {xyz: [0.0, 0.0, 0.02]}
  handrail_2:
    pose: {xyz: [0.45, 0.0, 0.0]}
    shapes:
      - cylinder: {radius: 0.0175, length: 0.60}
        pose: {rpy_deg: [0, 90, 0]}
  rack:
    pose: {xyz: [1.30, 0.0, 0.55]}
    shapes:
      - box: [0.20, 0.80, 1.10]
