name: bt_ball_outside_own_area
description: >
  A still ball a few cm in front of our goal area (outside the keeper's margin), our BT team
  defending: somebody must play it away (the keeper sweeps it; nobody else can get behind it
  without entering the area) instead of leaving it until the referee calls a free ball.
seed: 21
time_limit: 8
teams:
  blue: {policy: bt}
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
    - ball_in: {x: [-0.42, 0.75], y: [-0.65, 0.65]}
      within: 2.0
  always:
    - valid_roles: blue
  never:
    - foul: FREE_BALL
    - foul: {command: PENALTY_KICK, team: yellow}
    - goal: yellow
