# Every kind of unknown name, each with a did-you-mean.
version: 1
name: unknown-names
robot: r2c6
objects:
  ctb:
    pose: {xyz: [0.6, -0.3, 0.3]}
    frames: {strap_front: {xyz: [-0.2, 0, 0]}}
    waypoints:
      right_grasp:
        frame: r2/right_palm
        sequence: [{relative_to: strap_front, position: {sphere: 0.01}}]
start: {pose: stwo, joints: {r2/waist/joint00: 0.1}}
constraints:
  level: {frame: r2/waist_centre, orientation: {tolerance: [0.01, 0.01, .inf]}}
subtasks:
  - name: reach
    path: [levl]
    goal:
      - {frame: r2/left_palm, relative_to: ctb/strap_fornt, target: {xyz: [-0.1, 0, 0]},
         position: {sphere: 0.01}}
  - name: grab
    goal: {waypoints: ctb/rigth_grasp}
  - name: take
    action: {grasp: r2/right_palm, object: cbt}
