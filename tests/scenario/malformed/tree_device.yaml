name: tree_device
time_limit: 5
teams:
  blue: {policy: bt, tree: /dev/zero}
  yellow: {policy: idle}
expect:
  always:
    - inside_field: true
