name: duplicate_key
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
time_limit: 600
expect:
  always:
    - inside_field: true
