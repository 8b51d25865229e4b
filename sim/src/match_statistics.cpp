#include "vsss/sim/match_statistics.h"

#include <algorithm>
#include <cmath>

#include "vsss/sim/touch.h"

namespace vsss::sim {

double distanceToSquare(const Pose& robot, double half, Vec2 p) {
  const Vec2 local = rotate(p - robot.position, -robot.heading);
  const double dx = std::max(std::fabs(local.x) - half, 0.0);
  const double dy = std::max(std::fabs(local.y) - half, 0.0);
  return std::hypot(dx, dy);
}

double MatchStatistics::possessionShare(Team t) const {
  const double total = team[0].possession + team[1].possession;
  return total > 0.0 ? team[index(t)].possession / total : 0.5;
}

MatchStatisticsRecorder::MatchStatisticsRecorder(const FieldModel& field, const SimConfig& config)
    : field_(field), robot_half_(config.robot.size / 2), ball_radius_(config.ball.radius) {
  stats_.dt = config.dt;
}

std::optional<Team> MatchStatisticsRecorder::toucher(const WorldState& s) const {
  // The robot whose square is nearest the ball's surface, within kTouchGap of it.
  std::optional<Team> who;
  double best = ball_radius_ + kTouchGap;
  for (Team t : {Team::Blue, Team::Yellow}) {
    for (const RobotState& r : s.robots[index(t)]) {
      // Most robots are far from the ball: skip the rotation for them.
      const Vec2 d = s.ball.position - r.pose.position;
      const double reach = robot_half_ * std::sqrt(2.0) + best;
      if (d.x * d.x + d.y * d.y > reach * reach) continue;
      const double gap = distanceToSquare(r.pose, robot_half_, s.ball.position);
      if (gap <= best) {
        best = gap;
        who = t;
      }
    }
  }
  return who;
}

std::optional<Team> MatchStatisticsRecorder::shotBy(const WorldState& s) const {
  const Vec2 p = s.ball.position, v = s.ball.velocity;
  if (norm(v) < kShotSpeed || v.x == 0.0) return std::nullopt;
  const Side goal = v.x > 0 ? Side::Right : Side::Left;
  const double line = sign(goal) * field_.halfLength();
  const double t = (line - p.x) / v.x;  // s until the goal line
  if (t < 0.0 || t > kShotHorizon) return std::nullopt;
  if (std::fabs(p.y + v.y * t) > field_.goal_width / 2) return std::nullopt;
  // The team defending `goal` is the left team for the left goal.
  const Team defender = goal == Side::Left ? s.left_team : other(s.left_team);
  return other(defender);
}

void MatchStatisticsRecorder::add(const WorldState& s, bool playing) {
  ++stats_.ticks;
  if (!playing) {
    last_touch_.reset();
    shot_.reset();
    return;
  }
  ++stats_.play_ticks;
  const double dt = stats_.dt;
  stats_.ball_speed_sum += norm(s.ball.velocity);
  for (Team t : {Team::Blue, Team::Yellow}) {
    double sum = 0.0;
    for (const RobotState& r : s.robots[index(t)]) sum += norm(r.velocity);
    stats_.team[index(t)].robot_speed_sum += sum / kRobotsPerTeam;
  }
  const double third = field_.length / 6;  // m, half of the middle third's length
  const double x = s.ball.position.x;
  if (x < -third) {
    stats_.team[index(s.left_team)].own_third += dt;
  } else if (x > third) {
    stats_.team[index(other(s.left_team))].own_third += dt;
  } else {
    stats_.middle_third += dt;
  }

  const std::optional<Team> touching = toucher(s);
  if (const auto t = touching) {
    // A defender's touch ends a shot under way as a save.
    if (shot_ && *t != *shot_) {
      ++stats_.team[index(*t)].saves;
      shot_.reset();
    }
    last_touch_ = t;
  }
  if (last_touch_) stats_.team[index(*last_touch_)].possession += dt;

  const std::optional<Team> shot = shotBy(s);
  const bool on_target = shot && last_touch_ == shot;
  if (!on_target) {
    shot_.reset();
  } else if (!shot_ && !touching) {
    // A shot starts once the ball has left the robot: a ball being pushed is not yet a shot.
    shot_ = shot;
    ++stats_.team[index(*shot)].shots_on_target;
  }
}

}  // namespace vsss::sim
