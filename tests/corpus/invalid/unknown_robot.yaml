# A robot that is not on the search path.
version: 1
name: unknown-robot
robot: r2c7
subtasks:
  - {name: stow, goal: {pose: stow}}
