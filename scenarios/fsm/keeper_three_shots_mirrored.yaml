name: fsm_keeper_three_shots_mirrored
description: >
  Three shots 1.5 s apart, near post, far post, near post again: our keeper alone (the field
  defenders are switched off) must leave the post after each save and reach the next shot's
  crossing point. Before, it stayed beside the post after a save and the next shot went in.
seed: 5
time_limit: 7
referee: scripted
teams:
  blue: {policy: idle}
  yellow: {policy: fsm}
start:
  ball: [0.3, -0.3]
  blue:
    - [-0.7, 0, 270]
    - [-0.4, -0.58, 180]
    - [-0.4, 0.58, 180]
  yellow:
    - [0.7, 0, 270]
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
    teleport_ball: {position: [0.3, -0.3], velocity: [0.9, 0.35]}
  - at: 2.5
    teleport_ball: {position: [0.25, 0.25], velocity: [0.95, -0.4]}
  - at: 4.0
    teleport_ball: {position: [0.3, -0.25], velocity: [0.95, 0.3]}
expect:
  always:
    - valid_roles: yellow
  never:
    - goal: blue
