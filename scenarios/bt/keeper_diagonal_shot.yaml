name: bt_keeper_diagonal_shot
description: >
  A fast diagonal shot from the wing toward the far post, our keeper alone: it must move at
  once toward where the shot crosses its line (predicted from the ball's velocity), not follow
  the bisector of the ball's current position.
seed: 9
time_limit: 4
referee: scripted
teams:
  blue: {policy: bt}
  yellow: {policy: idle}
start:
  ball: [-0.3, 0.45]
  blue:
    - [-0.7, 0.1, 90]
    - [0.55, 0.45, 0]
    - [0.55, -0.45, 0]
  yellow:
    - [0.7, 0, 90]
    - [0.4, 0.58, 0]
    - [0.4, -0.58, 0]
  roles:
    blue: [Goalkeeper, Fullback, Wingback]
timeline:
  - at: 0
    switch_off: {team: blue, robot: 1}
  - at: 0
    switch_off: {team: blue, robot: 2}
  - at: 1.0
    teleport_ball: {position: [-0.3, 0.45], velocity: [-0.75, -0.9]}
expect:
  always:
    - valid_roles: blue
  never:
    - goal: yellow
