name: ball_velocity_absurd
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
start:
  ball: {position: [0, 0], velocity: [1e300, 1e300]}
expect:
  always:
    - inside_field: true
