# Only warnings: a duplicate, a redundant goal, an empty constraint (exit 0, 1 with --strict).
version: 1
name: redundant-warnings
robot: r2c6
constraints:
  level: {frame: r2/waist_center, orientation: {tolerance: [0.01, 0.01, .inf]}}
  loose: {frame: r2/left_palm, target: {xyz: [0.4, 0.3, 0.9]}, position: {sphere: 0.3}}
  nothing: {frame: r2/right_palm}
subtasks:
  - name: reach
    fixed: [r2/left_leg/gripper/tip]
    path: [level, level, loose, nothing]
    goal:
      - {frame: r2/left_palm, target: {xyz: [0.4, 0.3, 0.9]}, position: {sphere: 0.5}}
      - {frame: r2/right_palm, target: {xyz: [0.4, -0.3, 0.9]}, position: {sphere: 0.05}}
  - name: stow
    fixed: [r2/left_leg/gripper/tip]
    goal: {pose: ready}
