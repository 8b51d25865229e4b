name: hex_number
time_limit: 0x10
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
expect:
  always:
    - inside_field: true
