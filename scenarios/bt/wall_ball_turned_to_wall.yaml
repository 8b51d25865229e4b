name: bt_wall_ball_turned_to_wall
description: >
  A still ball 9 cm from the side wall, our Wingback 0.27 m behind it along the wall and turned
  toward the wall: it must go for the ball (driving backwards if that is shorter) and take it
  forward, not sit beside the wall until the referee calls a free ball.
seed: 7
time_limit: 8
teams:
  blue: {policy: bt}
  yellow: {policy: idle}
start:
  ball: [-0.2, 0.56]
  blue:
    - [-0.7, 0, 90]
    - [-0.47, 0.53, -60]
    - [-0.4, -0.1, 0]
  yellow:
    - [0.7, 0, 90]
    - [0.4, -0.3, 0]
    - [0.4, -0.55, 0]
  roles:
    blue: [Goalkeeper, Wingback, Fullback]
expect:
  eventually:
    - ball_in: {x: [0, 0.75]}
      within: 6
  always:
    - valid_roles: blue
  never:
    - foul: FREE_BALL
