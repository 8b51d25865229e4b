name: fsm_no_self_inflicted_fouls
description: >
  Two minutes against the BT team with the automatic referee: the FSM team concedes no penalty
  (two defenders in its own area) and no goal kick (two attackers in theirs).
seed: 17
time_limit: 120
teams:
  blue: {policy: fsm}
  yellow: {policy: bt}
vision: {position_sd: 0.002, heading_sd: 0.01}
timeline:
  - at: 0
    referee: {command: KICKOFF, team: blue}
expect:
  always:
    - valid_roles: blue
    - still_during_stop: blue
    - inside_field: true
    - max_role_changes_per_second: {team: blue, at_most: 6}
  never:
    - foul: {command: PENALTY_KICK, team: yellow}
    - foul: {command: GOAL_KICK, team: yellow}
