name: start_key_typo
time_limit: 5
teams:
  blue: {policy: bt}
  yellow: {policy: fsm}
start:
  bal: {position: [0, 0]}
expect:
  always:
    - inside_field: true
