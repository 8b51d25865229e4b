name: fsm_free_ball_own_half_forward
description: >
  A free ball in our half by the side wall (own Q3 mark), against the FSM/BT team: our team
  must take it forward, over the half-way line, within 10 s of the restart.
seed: 4
time_limit: 14
teams:
  blue: {policy: fsm}
  yellow: {policy: bt}
timeline:
  - at: 0
    referee: {command: FREE_BALL, quadrant: Q3}
expect:
  eventually:
    - ball_in: {x: [0.05, 0.75]}
      within: 12
  always:
    - valid_roles: blue
