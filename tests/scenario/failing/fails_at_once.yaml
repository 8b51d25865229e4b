name: fails_at_once
description: Fails on purpose at the first tick (tests/scenario checks its report) - blue robot 1 is never in the box it must stay in.
seed: 1
time_limit: 6
teams:
  blue: {policy: idle}
  yellow: {policy: idle}
expect:
  eventually:
    - goal: yellow
      within: 5
  always:
    - robot_in: {team: blue, robot: 1, region: {x: [0.6, 0.7], y: [0.5, 0.6]}}
