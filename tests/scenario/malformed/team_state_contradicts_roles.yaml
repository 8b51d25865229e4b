name: team_state_contradicts_roles
time_limit: 2
teams:
  blue: {policy: bt}
  yellow: {policy: idle}
start:
  roles: {blue: [Goalkeeper, Fullback, Wingback]}
  team_state: {blue: attacking}
expect:
  always:
    - valid_roles: blue
