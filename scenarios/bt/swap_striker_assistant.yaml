name: bt_swap_striker_assistant
description: >
  Attacking; the ball lies on the Assistant's side, far from the Striker: the Attack Swapper
  swaps them at the first tick. The game starts in GAME_ON with the roles and team state given
  (no kickoff: the initializer's starting roles never run) and the team stays attacking, so the
  swap is the Attack Swapper's, not an initial assignment or a trip through defense. (The run
  ends once the swap is seen, so the 0.5 s dwell is not tested here.)
seed: 8
time_limit: 3
teams:
  blue: {policy: bt}
  yellow: {policy: idle}
start:
  ball: [0.20, 0.30]
  blue:
    - [-0.70, 0.00, 90]
    - [0.35, -0.40, 0]
    - [0.05, 0.30, 0]
  yellow:
    - [0.70, 0.00, 90]
    - [0.50, -0.20, 0]
    - [0.50, 0.55, 0]
  roles:
    blue: [Goalkeeper, Striker, Assistant]
  team_state:
    blue: attacking
expect:
  eventually:
    - roles: {team: blue, set: [Goalkeeper, Striker, Assistant]}
      within: 0.1
    - roles: {team: blue, robot: 2, role: Striker}
      within: 0.5
    - roles: {team: blue, robot: 1, role: Assistant}
      within: 0.5
  always:
    - valid_roles: blue
    - team_state: {team: blue, is: attacking}
    - max_role_changes_per_second: {team: blue, at_most: 2}
