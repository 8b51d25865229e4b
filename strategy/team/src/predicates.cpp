#include "vsss/strategy/predicates.h"

namespace vsss::strategy {

double Predicates::projectedBallX(const sim::Observation& obs) const {
  return obs.ball.position.x + obs.ball.velocity.x * p_.lookahead;
}

bool Predicates::dwelt(const CoachState& s, SwapKind k) const {
  // Never in the tick the team went to attack or defense: the BT can do both in one tick, and
  // a robot then changes twice at once (Assistant to Fullback to Wingback), which no
  // compatibility of the roles spec allows.
  return s.now - s.last_swap[static_cast<int>(k)] >= p_.swap_dwell && s.now > s.last_group_change;
}

// A ball struck hard moves the projection by tenths of a metre in one tick, across the whole
// hysteresis band: the dwell keeps one such tick from flipping the team there and back.
bool Predicates::shouldContinueAttacking(const sim::Observation& obs, const CoachState& s) const {
  return s.now - s.last_group_change < p_.group_dwell || projectedBallX(obs) >= p_.attack_exit_x;
}

bool Predicates::shouldContinueDefending(const sim::Observation& obs, const CoachState& s) const {
  return s.now - s.last_group_change < p_.group_dwell || projectedBallX(obs) <= p_.defense_exit_x;
}

bool Predicates::shouldSwapStrikerAssistant(const sim::Observation& obs,
                                            const CoachState& s) const {
  const int striker = robotWith(s.roles, Role::Striker);
  const int assistant = robotWith(s.roles, Role::Assistant);
  if (striker < 0 || assistant < 0 || !dwelt(s, SwapKind::StrikerAssistant)) return false;
  const sim::Vec2 ball = obs.ball.position;
  return approachCost(obs.own[assistant], ball) + p_.swap_margin <
         approachCost(obs.own[striker], ball);
}

bool Predicates::shouldSwapFullbackWingback(const sim::Observation& obs,
                                            const CoachState& s) const {
  const int fullback = robotWith(s.roles, Role::Fullback);
  const int wingback = robotWith(s.roles, Role::Wingback);
  if (fullback < 0 || wingback < 0 || !dwelt(s, SwapKind::FullbackWingback)) return false;
  // The Wingback presses the ball; the better-placed robot should be the one pressing.
  const sim::Vec2 ball = obs.ball.position;
  return approachCost(obs.own[fullback], ball) + p_.swap_margin <
         approachCost(obs.own[wingback], ball);
}

bool Predicates::shouldSwapGoalkeeperWingback(const sim::Observation& obs,
                                              const CoachState& s) const {
  const int keeper = robotWith(s.roles, Role::Goalkeeper);
  const int wingback = robotWith(s.roles, Role::Wingback);
  if (keeper < 0 || wingback < 0 || !dwelt(s, SwapKind::GoalkeeperWingback)) return false;
  const sim::Vec2 goal = obs.field->goalCentre(sim::Side::Left);
  const double keeper_gap = sim::distance(obs.own[keeper].pose.position, goal);
  const double wingback_gap = sim::distance(obs.own[wingback].pose.position, goal);
  return keeper_gap > p_.keeper_out_distance && wingback_gap + p_.swap_margin < keeper_gap;
}

bool Predicates::shouldLeaveTwoStrikersMode(const sim::Observation& obs,
                                            const CoachState& s) const {
  if (!s.playing) return false;
  return s.now - s.play_started >= p_.two_strikers_time ||
         sim::distance(obs.ball.position, s.restart_ball) > p_.two_strikers_distance;
}

bool Predicates::shouldEndPenaltyMode(const sim::Observation& obs, const CoachState& s) const {
  if (!s.playing) return false;
  return s.now - s.play_started >= p_.penalty_time ||
         sim::distance(obs.ball.position, s.restart_ball) > p_.penalty_distance;
}

}  // namespace vsss::strategy
