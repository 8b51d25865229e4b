name: heading_absurd
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
start:
  blue: [[-0.6, 0, 1e300], [-0.3, 0.2, 0], [-0.3, -0.2, 0]]
expect:
  always:
    - inside_field: true
