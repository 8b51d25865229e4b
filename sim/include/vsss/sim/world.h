#pragma once
// The physics world: field, ball and six differential-drive robots, advanced one control tick at a
// time. Box2D stays inside world.cpp; this header speaks SI units only.
#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "vsss/sim/commands.h"
#include "vsss/sim/field.h"
#include "vsss/sim/sim_config.h"
#include "vsss/sim/world_state.h"

namespace vsss::sim {

// Where to teleport bodies. Absent entries stay where they are. Placed bodies start at rest
// (the ball with the given velocity) and placed robots' wheels stop.
struct Placement {
  std::optional<BallState> ball;
  std::array<std::array<std::optional<Pose>, kRobotsPerTeam>, kTeams> robots;

  std::optional<Pose>& robot(Team t, int id) { return robots[index(t)][id]; }
  const std::optional<Pose>& robot(Team t, int id) const { return robots[index(t)][id]; }
};

// A placement that would overlap bodies or put one outside the field.
struct PlacementError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The world reached a state it cannot be in (a non-finite number, a body outside the field or
// faster than state_limits.h allows): the physics profile asks for what the models cannot
// simulate. The message names the tick, the body and the profile fields most likely responsible.
// A bad input (exit 2), never a hang: the check runs before every Box2D step and after each tick.
struct ImpossibleStateError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// What happened during one control tick.
struct StepEvents {
  std::optional<Side> goal;  // the goal the whole ball entered this tick, if any
};

class World {
 public:
  // Throws std::invalid_argument naming the field when `config` is outside configFields()'
  // ranges or breaks checkConfig() (physics_profiles.h).
  explicit World(const SimConfig& config = {}, const FieldModel& field = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldState& state() const;
  const SimConfig& config() const;
  const FieldModel& field() const;

  // Advances exactly one control tick (config().dt) with `commands` held constant. Commands of
  // disabled robots are ignored; wheel speeds beyond the motor limit are clamped. Throws
  // ImpossibleStateError for a state no world can be in.
  StepEvents step(const Commands& commands);

  // Why `p` cannot be applied to the current state (a body outside the field or two bodies
  // overlapping), or nullopt if it can.
  std::optional<std::string> checkPlacement(const Placement& p) const;
  // Teleports bodies; throws PlacementError with checkPlacement's reason if it cannot.
  void place(const Placement& p);

  // The team whose robots Box2D created, and so solves, first. With config().body_order 0 it
  // changes at every place() of all six robots: the first such placement puts yellow first.
  Team solvedFirst() const;
  // Recreates Box2D's bodies with `t`'s robots first; state() stays the same bit for bit, only
  // the solver's contact cache starts afresh.
  void solveFirst(Team t);

  void setRobotEnabled(Team t, int id, bool enabled);
  void setScore(const Score& s);
  void setLeftTeam(Team t);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Why the bodies `p` places cannot stand like that (one outside the field, two overlapping),
// looking only at those bodies, or nullopt if they can.
std::optional<std::string> checkLayout(const Placement& p, const FieldModel& field,
                                       const SimConfig& config = {});

// The start of a game: each team in its own half facing the other goal, ball on the centre mark.
// `left` is the team defending the -x goal.
Placement kickoffLineup(const FieldModel& field, Team left = Team::Blue);

}  // namespace vsss::sim
