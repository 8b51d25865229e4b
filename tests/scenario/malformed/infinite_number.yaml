name: infinite_number
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
vision:
  position_sd: .inf
expect:
  always:
    - inside_field: true
