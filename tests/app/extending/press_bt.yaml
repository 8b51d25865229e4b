name: bt_press_with_two_strikers
description: >
  docs/EXTENDING.md: the coach extended with a new role change, the Assistant joining the
  Striker when the ball is deep in their third (one node class registered by the test, one line
  in a copy of the paper's tree). Attacking with the ball at x = 0.55 m: the Assistant (robot 2)
  becomes a second Striker at once; the roles stay a valid composition throughout.
seed: 4
time_limit: 1
teams:
  blue: {policy: bt, tree: press_coach.xml}
  yellow: {policy: idle}
start:
  ball: [0.55, 0.25]
  blue:
    - [-0.70, 0.00, 90]
    - [0.30, -0.15, 0]
    - [0.05, 0.30, 0]
  yellow:
    - [0.70, -0.25, 90]
    - [0.20, -0.50, 0]
    - [0.20, 0.50, 0]
  roles:
    blue: [Goalkeeper, Striker, Assistant]
expect:
  eventually:
    - roles: {team: blue, set: [Goalkeeper, Striker, Striker]}
      within: 0.1
    - roles: {team: blue, robot: 2, role: Striker}
      within: 0.1
  always:
    - valid_roles: blue
    - team_state: {team: blue, is: attacking}
