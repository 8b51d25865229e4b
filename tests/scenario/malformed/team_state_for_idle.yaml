name: team_state_for_idle
time_limit: 2
teams:
  blue: {policy: bt}
  yellow: {policy: idle}
start:
  team_state: {yellow: defending}
expect:
  always:
    - valid_roles: blue
