name: fsm_free_ball_own_half_forward_mirrored
description: >
  A free ball in our half by the side wall (own Q3 mark), against the FSM/BT team: our team
  must take it forward, over the half-way line, within 10 s of the restart.
seed: 4
time_limit: 14
teams:
  blue: {policy: bt}
  yellow: {policy: fsm}
timeline:
  - at: 0
    referee: {command: FREE_BALL, quadrant: Q1}
expect:
  eventually:
    - ball_in: {x: [-0.75, -0.05]}
      within: 12
  always:
    - valid_roles: yellow
