# Mistakes the language layer catches: a duplicate key, an unknown key, a negative radius.
version: 1
name: language-errors
robot: r2c6
subtasks:
  - name: reach
    goal:
      - frame: r2/left_palm
        target: {xyz: [0.3, 0.3, 0.3]}
        position: {sphere: -0.01}
        orientaton: {tolerance: 0.1}
    name: again
