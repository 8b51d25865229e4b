name: kick_too_fast
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
timeline:
  - {at: 1, kick: [1e38, 0]}
expect:
  always:
    - inside_field: true
