name: fsm_keeper_wedged_after_save
description: >
  A shot banked off the side wall toward the near post: the FSM Goalkeeper saves it but ends up
  turned, a corner against the end wall beside the post. It must free itself and save the second
  shot, at the far post, 3 s later (wedged, it never moves again).
# The wedge was found, and is reproduced, in the real-robot world. In the firasim world the
# keeper frees itself, but this second shot (1.2 m/s at the far post, 0.66 s away) is faster than
# its 2.4 kg body covers the 0.27 m from the near post (0.67 s at 1.26 m/s^2 plus 16 ms latency),
# so there the file would test the physics, not the unwedge.
physics: real-robot
seed: 5
time_limit: 6
referee: scripted
teams:
  blue: {policy: fsm}
  yellow: {policy: idle}
start:
  ball: [-0.30, -0.30]
  blue:
    - [-0.70, 0.00, 90]
    - [0.55, 0.45, 0]
    - [0.55, -0.45, 0]
  yellow:
    - [0.70, 0.00, 90]
    - [0.40, 0.58, 0]
    - [0.40, -0.58, 0]
  roles:
    blue: [Goalkeeper, Fullback, Wingback]
timeline:
  - at: 0
    switch_off: {team: blue, robot: 1}
  - at: 0
    switch_off: {team: blue, robot: 2}
  - at: 1.0
    teleport_ball: {position: [-0.30, -0.30], velocity: [-0.34, 1.15]}
  - at: 4.0
    teleport_ball: {position: [-0.20, -0.25], velocity: [-1.17, 0.28]}
expect:
  always:
    - valid_roles: blue
  never:
    - goal: yellow
