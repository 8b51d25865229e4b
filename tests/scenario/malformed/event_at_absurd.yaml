name: event_at_absurd
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
timeline:
  - {at: 1e300, kick: [1, 0]}
expect:
  always:
    - inside_field: true
