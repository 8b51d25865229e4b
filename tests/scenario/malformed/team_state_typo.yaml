name: team_state_typo
time_limit: 2
teams:
  blue: {policy: bt}
  yellow: {policy: idle}
start:
  roles: {blue: [Goalkeeper, Striker, Assistant]}
  team_state: {blue: atacking}
expect:
  always:
    - valid_roles: blue
