#pragma once
// The condition predicates both coaches use, with their hysteresis margins (docs/TEAM.md).
// Positions are in the team's own frame: our goal at -x.
#include "vsss/sim/team_policy.h"
#include "vsss/strategy/coach_state.h"

namespace vsss::strategy {

struct PredicateParams {
  double lookahead = 0.25;              // s the ball is projected ahead along its velocity
  double attack_exit_x = -0.15;         // m: stop attacking when the projected ball is behind this
  double defense_exit_x = 0.10;         // m: stop defending when it is beyond this (0.25 m band)
  double group_dwell = 0.3;             // s after going to attack or defense before going back
  double swap_margin = 0.10;            // m a robot must be better placed by to take a role
  double swap_dwell = 0.5;              // s after a swap before the same swap may fire again
  double keeper_out_distance = 0.25;    // m from our goal centre: the goalkeeper is out of goal
  double two_strikers_time = 1.5;       // s of play after our kickoff in two-strikers mode
  double two_strikers_distance = 0.30;  // m the ball may travel before the mode ends
  double penalty_time = 1.0;            // s of play after a penalty before penalty mode ends
  double penalty_distance = 0.15;       // m the ball may travel before it ends
};

class Predicates {
 public:
  explicit Predicates(const PredicateParams& p = {}) : p_(p) {}
  const PredicateParams& params() const { return p_; }

  bool shouldContinueAttacking(const sim::Observation& obs, const CoachState& s) const;
  bool shouldContinueDefending(const sim::Observation& obs, const CoachState& s) const;
  bool shouldSwapStrikerAssistant(const sim::Observation& obs, const CoachState& s) const;
  bool shouldSwapFullbackWingback(const sim::Observation& obs, const CoachState& s) const;
  bool shouldSwapGoalkeeperWingback(const sim::Observation& obs, const CoachState& s) const;
  bool shouldLeaveTwoStrikersMode(const sim::Observation& obs, const CoachState& s) const;
  bool shouldEndPenaltyMode(const sim::Observation& obs, const CoachState& s) const;

 private:
  double projectedBallX(const sim::Observation& obs) const;
  bool dwelt(const CoachState& s, SwapKind k) const;
  PredicateParams p_;
};

}  // namespace vsss::strategy
