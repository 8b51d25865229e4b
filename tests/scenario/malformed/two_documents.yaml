name: two_documents
time_limit: 5
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
expect:
  always:
    - inside_field: true
---
name: ignored_until_now
