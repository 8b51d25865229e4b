#pragma once
// The world's boundary: which body states are physically possible on a VSSS field. World::place
// (placements, teleports, kicks) and the recording reader refuse anything beyond these limits,
// naming the body, so an absurd number never reaches Box2D (whose time-of-impact solver can spin
// for ever on a ball at 1e38 m/s) or a report.
#include <optional>
#include <string>
#include <string_view>

#include "vsss/sim/field.h"
#include "vsss/sim/sim_config.h"
#include "vsss/sim/world.h"
#include "vsss/sim/world_state.h"

namespace vsss::sim {

struct StateLimits {
  // m/s. VSSS robots top out at 1.2-2 m/s (docs/SOURCES.md); a ball hit by one leaves at
  // about twice the robot's speed (restitution 0.3), so 10 m/s is far beyond any real kick.
  static constexpr double kMaxBallSpeed = 10.0;
  // m/s. Our robots' top speed is 50 rad/s x 0.026 m = 1.3 m/s (sim_config.h); 5 m/s leaves room
  // for a push by another robot and catches only the impossible.
  static constexpr double kMaxRobotSpeed = 5.0;
  // rad/s. Spinning on the spot at top wheel speed: 2 x 1.3 m/s / 0.065 m = 40 rad/s.
  static constexpr double kMaxAngularSpeed = 200.0;
  // rad. A placed heading may be given unwrapped (the world wraps it), up to two turns either way;
  // beyond that it is a typo, and far beyond it Box2D's float angle becomes inf.
  static constexpr double kMaxPlacedHeading = 4.0 * kPi;
  // m. How far outside the field's outline (walls and goals) a body's centre may be seen: Box2D
  // lets a body sink a little into a wall during a hard contact.
  static constexpr double kOutsideTolerance = 0.02;
};

// Each returns why the state is impossible, naming the body ("the ball", "blue robot 2"), or
// nullopt. Positions must lie inside the field's outline (with kOutsideTolerance), speeds below the
// limits, every number finite.
std::optional<std::string> checkBallState(const BallState& ball, const FieldModel& field);
std::optional<std::string> checkPlacedPose(const Pose& pose, const FieldModel& field,
                                           std::string_view body);
std::optional<std::string> checkRobotState(const RobotState& robot, const FieldModel& field,
                                           const SimConfig& config, std::string_view body);
// Every body of a world state, plus time >= 0 and finite, headings wrapped to [-pi, pi].
std::optional<std::string> checkWorldState(const WorldState& state, const FieldModel& field,
                                           const SimConfig& config = {});
// The bodies a placement moves: placed poses and the placed ball's position and velocity.
std::optional<std::string> checkPlacementLimits(const Placement& p, const FieldModel& field);

// Throws PlacementError("impossible placement: " + why) when checkPlacementLimits refuses `p`.
void requirePossiblePlacement(const Placement& p, const FieldModel& field);

// "blue robot 2"
std::string robotName(Team team, int id);

}  // namespace vsss::sim
