name: within_typo
time_limit: 5
teams:
  blue: {policy: bt}
  yellow: {policy: fsm}
expect:
  eventually:
    - {goal: blue, witihn: 3}
