name: noise_absurd
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
vision:
  position_sd: 1e300
expect:
  always:
    - inside_field: true
