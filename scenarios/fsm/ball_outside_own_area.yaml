name: fsm_ball_outside_own_area
description: >
  A still ball a few cm in front of our goal area (outside the keeper's margin), our FSM team
  defending: somebody must play it away before the referee calls it stuck (a free ball after 5 s).
seed: 21
time_limit: 8
teams:
  blue: {policy: fsm}
  yellow: {policy: idle}
start:
  ball: [-0.555, 0.12]
  blue:
    - [-0.70, 0.00, 90]
    - [-0.35, 0.30, 0]
    - [-0.30, -0.25, 0]
  yellow:
    - [0.70, 0.00, 90]
    - [0.40, 0.55, 0]
    - [0.40, -0.55, 0]
  roles:
    blue: [Goalkeeper, Wingback, Fullback]
expect:
  eventually:
    - ball_in: {x: [-0.40, 0.75], y: [-0.65, 0.65]}
      within: 4.5
  always:
    - valid_roles: blue
  never:
    - foul: FREE_BALL
    - foul: {command: PENALTY_KICK, team: yellow}
    - goal: yellow
