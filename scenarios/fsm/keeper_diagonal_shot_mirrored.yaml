name: fsm_keeper_diagonal_shot_mirrored
description: >
  A fast diagonal shot from the wing toward the far post, our keeper alone: it must move at
  once toward where the shot crosses its line (predicted from the ball's velocity), not follow
  the bisector of the ball's current position.
seed: 9
time_limit: 4
referee: scripted
teams:
  blue: {policy: idle}
  yellow: {policy: fsm}
start:
  ball: [0.3, -0.45]
  blue:
    - [-0.7, 0, 270]
    - [-0.4, -0.58, 180]
    - [-0.4, 0.58, 180]
  yellow:
    - [0.7, -0.1, 270]
    - [-0.55, -0.45, 180]
    - [-0.55, 0.45, 180]
  roles:
    yellow: [Goalkeeper, Fullback, Wingback]
timeline:
  - at: 0
    switch_off: {team: yellow, robot: 1}
  - at: 0
    switch_off: {team: yellow, robot: 2}
  - at: 1.0
    teleport_ball: {position: [0.3, -0.45], velocity: [0.75, 0.9]}
expect:
  always:
    - valid_roles: yellow
  never:
    - goal: blue
