#pragma once
// What a match leaves behind: every tick's snapshot plus the events between them (referee
// commands, goals, placements, label changes such as roles, policy notes such as behavior-tree
// transitions). Saved as a versioned binary file; loading refuses other versions and truncation.
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsss/sim/referee_command.h"
#include "vsss/sim/world_state.h"

namespace vsss::sim {

// Per-team text a policy exposes for people: a label per robot (its role), the team's state
// (e.g. "attacking") and the active path of its decision logic. Changes are recorded as events.
struct TeamLabels {
  std::array<std::string, kRobotsPerTeam> robots;
  std::string team_state;
  std::string active_path;
  bool operator==(const TeamLabels&) const = default;
};

struct Snapshot {
  WorldState world;
  RefereeCommand command;  // the referee's last command at this tick
  // Where each robot's skill is heading (world frame), when its policy says.
  std::array<std::array<std::optional<Vec2>, kRobotsPerTeam>, kTeams> targets;
  bool operator==(const Snapshot&) const = default;
};

enum class EventKind : std::uint8_t {
  Referee = 0,    // a command; text is e.g. "PENALTY_KICK blue"
  Goal = 1,       // text "blue" (scorer) or "annulled blue"
  Placement = 2,  // a team's proposal replaced by the default; text says why
  Labels = 3,     // a team's labels changed; see Recording::labels
  Note = 4,       // a policy's note, e.g. a behavior-tree transition
};

struct Event {
  std::int64_t tick = 0;
  EventKind kind = EventKind::Note;
  std::optional<Team> team;
  std::string text;
  bool operator==(const Event&) const = default;
};

struct LabelChange {
  std::int64_t tick = 0;
  Team team = Team::Blue;
  TeamLabels labels;
  bool operator==(const LabelChange&) const = default;
};

struct RecordingInfo {
  std::uint64_t seed = 0;
  double dt = 1.0 / 60.0;  // s per tick
  std::string blue_policy;
  std::string yellow_policy;
  std::string description;
  std::string physics;  // the profile and its hash (describePhysics), since version 2
  std::string build;    // the version of the program that wrote it, since version 3 (else empty)
  bool operator==(const RecordingInfo&) const = default;
};

class Recording {
 public:
  static constexpr std::uint32_t kVersion = 3;        // 2: info.physics, 3: info.build
  static constexpr std::uint32_t kOldestVersion = 2;  // still read

  RecordingInfo info;
  std::vector<Snapshot> snapshots;         // one per tick, in order
  std::vector<Event> events;               // in tick order
  std::vector<LabelChange> label_changes;  // in tick order

  // The labels in force for `team` at `tick` (empty before the first change).
  TeamLabels labels(Team team, std::int64_t tick) const;
  // Index of the snapshot at or just before simulated time t (s); clamps to the ends.
  std::size_t indexAt(double t) const;

  void save(const std::string& path) const;  // throws std::runtime_error on I/O failure
  // Throws RecordingError naming the file and the problem (missing, not a recording, other
  // version, truncated).
  static Recording load(const std::string& path);

  bool operator==(const Recording&) const = default;
};

struct RecordingError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace vsss::sim
