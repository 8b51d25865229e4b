name: bt_keeper_three_shots
description: >
  Three shots 1.5 s apart, near post, far post, near post again: our keeper alone (the field
  defenders are switched off) must leave the post after each save and reach the next shot's
  crossing point. Before, it stayed beside the post after a save and the next shot went in.
seed: 5
time_limit: 7
referee: scripted
teams:
  blue: {policy: bt}
  yellow: {policy: idle}
start:
  ball: [-0.3, 0.3]
  blue:
    - [-0.7, 0, 90]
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
    teleport_ball: {position: [-0.3, 0.3], velocity: [-0.9, -0.35]}
  - at: 2.5
    teleport_ball: {position: [-0.25, -0.25], velocity: [-0.95, 0.4]}
  - at: 4.0
    teleport_ball: {position: [-0.3, 0.25], velocity: [-0.95, -0.3]}
expect:
  always:
    - valid_roles: blue
  never:
    - goal: yellow
