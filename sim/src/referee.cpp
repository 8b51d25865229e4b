#include "vsss/sim/referee.h"

#include <stdexcept>

#include "vsss/sim/team_frame.h"

namespace vsss::sim {

Referee::Referee(const RefereeConfig& config, const FieldModel& field, Team first_kickoff)
    : config_(config), field_(field), first_kickoff_(first_kickoff) {}

RefereeCommand Referee::command(Foul foul, std::optional<Team> team, Quadrant q) const {
  return {foul, team, q, half_, half_time_};
}

void Referee::issue(RefereeStep& out, const RefereeCommand& c) {
  last_ = c;
  last_.half = half_;
  last_.half_time = half_time_;
  out.commands.push_back(last_);
}

void Referee::callRestart(RefereeStep& out, const RefereeCommand& c, const WorldState& s,
                          double placement_time) {
  issue(out, c);
  restart_ = last_;
  restart_ball_ = restartBallSpot(restart_, field_, s.left_team, s.ball.position);
  phase_ = Phase::Placing;
  phase_until_ = s.time + placement_time;
  auto_game_on_ = true;
  pending_placement_.reset();
  play_.reset();
  stuck_for_ = 0.0;
  out.wants_placements = true;
}

RefereeStep Referee::start(const WorldState& s, bool kickoff) {
  RefereeStep out;
  half_ = Half::First;
  half_time_ = 0.0;
  half_ticks_ = 0;
  if (config_.automatic && kickoff) {
    callRestart(out, command(Foul::Kickoff, first_kickoff_), s, config_.placement_time);
  } else {
    issue(out, command(Foul::GameOn));
    phase_ = Phase::Playing;
  }
  return out;
}

RefereeStep Referee::order(const RefereeCommand& c, const World& world) {
  RefereeStep out;
  const WorldState& s = world.state();
  switch (c.foul) {
    case Foul::FreeKick:
      throw std::invalid_argument("FREE_KICK is never given by the referee");
    case Foul::Stop:
      issue(out, c);
      phase_ = Phase::Stopped;
      auto_game_on_ = false;
      break;
    case Foul::GameOn:
      issue(out, c);
      phase_ = Phase::Playing;
      break;
    case Foul::Halt:
      issue(out, c);
      phase_ = Phase::Halted;
      break;
    default:
      callRestart(out, c, s, config_.placement_time);
      break;
  }
  return out;
}

Team Referee::defenderOf(Side side, const WorldState& s) const {
  return side == Side::Left ? s.left_team : other(s.left_team);
}

int Referee::robotsInArea(const WorldState& s, Team team, Side side) const {
  int n = 0;
  for (const auto& r : s.robots[index(team)]) n += field_.inGoalArea(side, r.pose.position) ? 1 : 0;
  return n;
}

RefereeStep Referee::update(const World& world, const StepEvents& events) {
  RefereeStep out;
  if (finished_) return out;
  const WorldState& s = world.state();
  switch (phase_) {
    case Phase::Placing:
      if (s.time + 1e-9 >= phase_until_) {
        if (!pending_placement_) submitPlacements(world, {});
        out.place = pending_placement_;
        pending_placement_.reset();
        issue(out, command(Foul::Stop));
        phase_ = Phase::Stopped;
        phase_until_ = s.time + config_.stop_time;
      }
      break;
    case Phase::Stopped:
      if (auto_game_on_ && s.time + 1e-9 >= phase_until_) {
        issue(out, command(Foul::GameOn));
        phase_ = Phase::Playing;
        stuck_for_ = 0.0;
      }
      break;
    case Phase::Halted:
      break;
    case Phase::Playing: {
      // From a tick count, not a running sum, so reported times carry no rounding drift.
      half_time_ = static_cast<double>(++half_ticks_) * world.config().dt;
      checkPlay(out, world, events);
      if (phase_ == Phase::Playing) checkStuckBall(out, world);
      const double duration = half_ == Half::OvertimeFirst || half_ == Half::OvertimeSecond
                                  ? config_.overtime_half_duration
                                  : config_.half_duration;
      if (phase_ == Phase::Playing && half_time_ + 1e-9 >= duration) endHalf(out, s);
      break;
    }
  }
  return out;
}

void Referee::checkPlay(RefereeStep& out, const World& world, const StepEvents& events) {
  const WorldState& s = world.state();
  if (events.goal) {
    const Team defender = defenderOf(*events.goal, s);
    const bool annulled = play_ && play_->side == *events.goal && play_->pending &&
                          play_->pending->foul == Foul::GoalKick;
    const GoalRecord goal{other(defender), half_, half_time_, s.tick, annulled};
    goals_.push_back(goal);
    out.goal = goal;
    play_.reset();
    if (annulled) {
      if (config_.automatic) {
        callRestart(out, command(Foul::GoalKick, defender), s, config_.placement_time);
      }
      return;
    }
    ++score_.of(goal.scorer);
    if (config_.automatic) {
      callRestart(out, command(Foul::Kickoff, defender), s, config_.placement_time_after_goal);
    }
    return;
  }

  const Vec2 ball = s.ball.position;
  std::optional<Side> area;
  if (field_.inGoalArea(Side::Left, ball)) area = Side::Left;
  if (field_.inGoalArea(Side::Right, ball)) area = Side::Right;

  if (play_ && area != play_->side) {  // the ball left the area: the play ends
    const auto pending = play_->pending;
    play_.reset();
    if (pending && config_.automatic) {
      callRestart(out, *pending, s, config_.placement_time);
      return;
    }
  }
  if (!play_ && area) play_ = Play{*area, std::nullopt};
  if (!play_ || !config_.automatic) return;

  const Team defender = defenderOf(play_->side, s);
  if (!play_->pending) {
    if (robotsInArea(s, defender, play_->side) >= config_.crowd_limit) {
      play_->pending = command(Foul::PenaltyKick, other(defender));
    } else if (robotsInArea(s, other(defender), play_->side) >= config_.crowd_limit) {
      play_->pending = command(Foul::GoalKick, defender);
    }
    play_->pending_since = half_time_;
  }
  if (play_->pending && half_time_ - play_->pending_since + 1e-9 >= config_.play_time_limit) {
    const RefereeCommand pending = *play_->pending;
    callRestart(out, pending, s, config_.placement_time);
  }
}

void Referee::checkStuckBall(RefereeStep& out, const World& world) {
  const WorldState& s = world.state();
  if (norm(s.ball.velocity) > config_.stuck_speed) {
    stuck_for_ = 0.0;
    return;
  }
  stuck_for_ += world.config().dt;
  if (!config_.automatic || stuck_for_ + 1e-9 < config_.stuck_time) return;

  const Vec2 ball = s.ball.position;
  for (Side side : {Side::Left, Side::Right}) {
    if (!field_.inGoalArea(side, ball)) continue;
    bool near[kTeams] = {false, false};
    for (int t = 0; t < kTeams; ++t) {
      for (const auto& r : s.robots[t]) {
        near[t] = near[t] || distance(r.pose.position, ball) <= config_.near_ball_distance;
      }
    }
    const Team defender = defenderOf(side, s);
    const RefereeCommand c = near[0] && near[1] ? command(Foul::GoalKick, defender)
                                                : command(Foul::PenaltyKick, other(defender));
    callRestart(out, c, s, config_.placement_time);
    return;
  }
  callRestart(out, command(Foul::FreeBall, std::nullopt, field_.quadrantOf(ball)), s,
              config_.placement_time);
}

void Referee::endHalf(RefereeStep& out, const WorldState& s) {
  issue(out, command(Foul::Halt));
  phase_ = Phase::Halted;
  play_.reset();
  stuck_for_ = 0.0;
  const bool level = score_.blue == score_.yellow;
  switch (half_) {
    case Half::First:
      half_ = Half::Second;
      break;
    case Half::Second:
      if (!(config_.overtime && level)) {
        finished_ = true;
        return;
      }
      half_ = Half::OvertimeFirst;
      break;
    case Half::OvertimeFirst:
      half_ = Half::OvertimeSecond;
      break;
    default:
      finished_ = true;
      return;
  }
  half_time_ = 0.0;
  half_ticks_ = 0;
  out.swap_sides = true;
  // Kickoff alternates each half: the first team kicks off the first half of each pair.
  const bool first_of_pair = half_ == Half::OvertimeFirst;
  const Team kicker = first_of_pair ? first_kickoff_ : other(first_kickoff_);
  WorldState swapped = s;
  swapped.left_team = other(s.left_team);
  callRestart(out, command(Foul::Kickoff, kicker), swapped, config_.placement_time);
}

void Referee::submitPlacements(const World& world,
                               const std::array<std::optional<TeamPlacement>, kTeams>& proposals) {
  const WorldState& s = world.state();
  restart_ball_ = restartBallSpot(restart_, field_, s.left_team, s.ball.position);
  std::array<TeamPlacement, kTeams> chosen, defaults;
  std::array<bool, kTeams> proposed{};
  for (Team team : {Team::Blue, Team::Yellow}) {
    const int t = index(team);
    const RestartView view = restartView(restart_, team, s.left_team, restart_ball_);
    defaults[t] = chosen[t] = defaultPlacement(view, field_);
    if (!proposals[t]) continue;
    auto why = checkRestartConstraints(view, *proposals[t], field_);
    if (!why) {  // the team's robots against the ball and each other
      const TeamFrame frame(team, s.left_team);
      Placement own;
      own.ball = BallState{restart_ball_, {0.0, 0.0}};
      for (int i = 0; i < kRobotsPerTeam; ++i) own.robot(team, i) = frame.pose((*proposals[t])[i]);
      why = checkLayout(own, field_, world.config());
    }
    if (why) {
      rejections_.push_back({team, restart_.foul, s.tick, *why});
      continue;
    }
    chosen[t] = *proposals[t];
    proposed[t] = true;
  }

  auto assemble = [&](const std::array<TeamPlacement, kTeams>& own) {
    Placement p;
    p.ball = BallState{restart_ball_, {0.0, 0.0}};
    for (Team team : {Team::Blue, Team::Yellow}) {
      const TeamFrame frame(team, s.left_team);
      for (int i = 0; i < kRobotsPerTeam; ++i) p.robot(team, i) = frame.pose(own[index(team)][i]);
    }
    return p;
  };

  // The two teams must not overlap: the kicking team's proposal wins over the other team's.
  const Team first_to_yield = restart_.team ? other(*restart_.team) : Team::Yellow;
  for (Team yielding : {first_to_yield, other(first_to_yield)}) {
    const auto why = world.checkPlacement(assemble(chosen));
    if (!why) break;
    const int t = index(yielding);
    if (!proposed[t]) continue;
    rejections_.push_back({yielding, restart_.foul, s.tick, *why});
    chosen[t] = defaults[t];
    proposed[t] = false;
  }
  pending_placement_ = assemble(chosen);
}

}  // namespace vsss::sim
