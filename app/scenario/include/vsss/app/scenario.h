#pragma once
// A scenario: a scripted situation with expectations, read from a YAML file (docs/SCENARIOS.md
// gives the format). The same files are ctest regressions, CLI runs, replays and reports.
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/match.h"
#include "vsss/strategy/roles.h"

namespace vsss::app {

// A bad scenario file: the message starts with "file:line:column: ".
struct ScenarioError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct SourceSpot {
  int line = 0;  // 1-based
  int column = 0;
};

// A region of the field, in the world frame, possibly named after a team's end.
struct Region {
  enum class Kind { Box, GoalArea, Goal, Half } kind = Kind::Box;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // m, for Box
  sim::Team team = sim::Team::Blue;       // whose goal area, goal or half
  bool contains(sim::Vec2 p, const sim::FieldModel& f, sim::Team left_team) const;
  std::string describe() const;
};

struct Condition {
  enum class Kind {
    Roles,            // a team's roles: one robot's, or the set of all three
    TeamState,        // the coach's attacking/defending
    Blackboard,       // a key on the BT coach's blackboard
    Goal,             // a goal scored by a team (annulled goals do not count)
    Foul,             // the referee issued a command (restart), optionally for a team / quadrant
    BallIn,           // the ball is in a region
    RobotIn,          // a robot is in a region
    ValidRoles,       // the assignment is a composition and every change follows the spec
    InsideField,      // no body outside the field
    RoleChangeRate,   // at most N robots change role in any one second
    StillDuringStop,  // the team's policy never asks to move outside GAME_ON
  };
  Kind kind = Kind::Roles;
  SourceSpot spot;
  sim::Team team = sim::Team::Blue;
  int robot = -1;                     // -1: the set of roles
  std::vector<strategy::Role> roles;  // one role (robot >= 0) or the set
  std::string key;                    // blackboard key
  std::string value;                  // team_state or blackboard value, as text
  sim::Foul foul = sim::Foul::Halt;
  std::optional<sim::Team> foul_team;
  sim::Quadrant quadrant = sim::Quadrant::None;
  Region region;
  int max_changes = 0;  // per second
  double within = 0.0;  // s, deadline of an `eventually` goal
  std::string describe() const;
};

struct TimelineEvent {
  enum class Kind { Referee, Kick, TeleportBall, TeleportRobot, SwitchOff, SwitchOn };
  Kind kind = Kind::Referee;
  double at = 0.0;  // s
  SourceSpot spot;
  sim::RefereeCommand command;
  sim::BallState ball;
  sim::Team team = sim::Team::Blue;
  int robot = 0;
  sim::Pose pose;
};

struct TeamSetup {
  std::string policy;  // bt, fsm, idle, chaser, scripted
  std::string tree;    // bt only: a tree file instead of the built-in one (path as resolved)
  std::vector<sim::ScriptRow> script;             // scripted only
  std::optional<strategy::RoleAssignment> roles;  // bt/fsm: starting roles
  // bt/fsm: the coach's team state at the start (true: attacking). Unset: from the starting
  // roles' group (attack or defense), or the coach's own start without roles.
  std::optional<bool> attacking;
};

struct Scenario {
  std::string file;  // as given
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  double time_limit = 10.0;  // s simulated
  std::array<TeamSetup, sim::kTeams> teams;
  sim::Team left_team = sim::Team::Blue;  // defending -x at the start
  std::optional<sim::Placement> start;
  bool automatic_referee = true;
  double half_duration = 300.0;  // s
  sim::VisionNoise vision;
  sim::SimConfig physics;               // `physics:` (a profile or a YAML file), default firasim
  std::vector<TimelineEvent> timeline;  // sorted by time
  std::vector<Condition> eventually, always, never;

  const TeamSetup& team(sim::Team t) const { return teams[sim::index(t)]; }
};

Scenario parseScenario(const std::string& yaml_text, const std::string& file);
// Reads and parses a file; throws ScenarioError (also for a missing or unreadable file).
Scenario loadScenario(const std::string& file);

}  // namespace vsss::app
