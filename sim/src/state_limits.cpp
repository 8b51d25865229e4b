// The world's boundary: physically possible body states (state_limits.h says why each limit).
#include "vsss/sim/state_limits.h"

#include <cmath>
#include <cstdio>

namespace vsss::sim {
namespace {

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

std::string text(const char* format, double a, double b = 0.0) {
  char out[160];
  std::snprintf(out, sizeof out, format, a, b);
  return out;
}

std::optional<std::string> checkPosition(Vec2 p, const FieldModel& field, std::string_view body) {
  if (!finite(p)) return std::string(body) + " has a non-finite position";
  if (!field.contains(p, -StateLimits::kOutsideTolerance)) {
    return std::string(body) + text(" at (%.3g, %.3g) m is outside the field", p.x, p.y);
  }
  return std::nullopt;
}

std::optional<std::string> checkSpeed(Vec2 v, double limit, std::string_view body) {
  if (!finite(v)) return std::string(body) + " has a non-finite velocity";
  const double speed = std::hypot(v.x, v.y);
  if (speed > limit) {
    return std::string(body) +
           text(" moves at %.3g m/s, more than the %.3g m/s possible", speed, limit);
  }
  return std::nullopt;
}

}  // namespace

void requirePossiblePlacement(const Placement& p, const FieldModel& field) {
  if (auto why = checkPlacementLimits(p, field)) {
    throw PlacementError("impossible placement: " + *why);
  }
}

std::string robotName(Team team, int id) {
  return std::string(toString(team)) + " robot " + std::to_string(id);
}

std::optional<std::string> checkBallState(const BallState& ball, const FieldModel& field) {
  if (auto why = checkPosition(ball.position, field, "the ball")) return why;
  return checkSpeed(ball.velocity, StateLimits::kMaxBallSpeed, "the ball");
}

std::optional<std::string> checkPlacedPose(const Pose& pose, const FieldModel& field,
                                           std::string_view body) {
  if (auto why = checkPosition(pose.position, field, body)) return why;
  if (!std::isfinite(pose.heading) || std::fabs(pose.heading) > StateLimits::kMaxPlacedHeading) {
    return std::string(body) + text(
                                   " has heading %.3g rad; a placed heading must be within +-%.3g "
                                   "rad (two turns)",
                                   pose.heading, StateLimits::kMaxPlacedHeading);
  }
  return std::nullopt;
}

std::optional<std::string> checkRobotState(const RobotState& robot, const FieldModel& field,
                                           const SimConfig& config, std::string_view body) {
  if (auto why = checkPosition(robot.pose.position, field, body)) return why;
  // Headings in a state are wrapped to [-pi, pi] (a float's rounding may reach a little past).
  if (!std::isfinite(robot.pose.heading) || std::fabs(robot.pose.heading) > kPi + 1e-6) {
    return std::string(body) + text(" has heading %.3g rad, not in [-pi, pi]", robot.pose.heading);
  }
  if (auto why = checkSpeed(robot.velocity, StateLimits::kMaxRobotSpeed, body)) return why;
  if (!std::isfinite(robot.angular_velocity) ||
      std::fabs(robot.angular_velocity) > StateLimits::kMaxAngularSpeed) {
    return std::string(body) + text(" turns at %.3g rad/s, more than the %.3g rad/s possible",
                                    robot.angular_velocity, StateLimits::kMaxAngularSpeed);
  }
  // The wheels are what the encoders read: the floor speed under each wheel, so a robot pushed by
  // another reads more than its motor gives. Their bound is what a body within the speed limits
  // above can show: (kMaxRobotSpeed + kMaxAngularSpeed x track / 2) / wheel radius.
  const double wheel_limit =
      (StateLimits::kMaxRobotSpeed + StateLimits::kMaxAngularSpeed * config.robot.wheel_track / 2) /
      config.robot.wheel_radius;
  for (double w : {robot.wheel_left, robot.wheel_right}) {
    if (!std::isfinite(w) || std::fabs(w) > wheel_limit) {
      return std::string(body) + text(
                                     " has a wheel reading %.3g rad/s, beyond the %.3g rad/s a "
                                     "body within the speed limits can show",
                                     w, wheel_limit);
    }
  }
  return std::nullopt;
}

std::optional<std::string> checkWorldState(const WorldState& state, const FieldModel& field,
                                           const SimConfig& config) {
  if (!std::isfinite(state.time) || state.time < 0.0) {
    return text("the world's time %.3g s is not a finite time >= 0", state.time);
  }
  if (state.tick < 0) return std::string("the world's tick is negative");
  if (auto why = checkBallState(state.ball, field)) return why;
  for (Team t : {Team::Blue, Team::Yellow}) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (auto why = checkRobotState(state.robot(t, i), field, config, robotName(t, i))) return why;
    }
  }
  if (state.score.blue < 0 || state.score.yellow < 0) return std::string("a negative score");
  return std::nullopt;
}

std::optional<std::string> checkPlacementLimits(const Placement& p, const FieldModel& field) {
  if (p.ball) {
    if (auto why = checkBallState(*p.ball, field)) return why;
  }
  for (Team t : {Team::Blue, Team::Yellow}) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (const auto& pose = p.robot(t, i)) {
        if (auto why = checkPlacedPose(*pose, field, robotName(t, i))) return why;
      }
    }
  }
  return std::nullopt;
}

}  // namespace vsss::sim
