#pragma once
// A match: the world, the referee and two team policies stepping together in simulated time, in
// lockstep, on one thread. It owns the match's seeded random numbers and, optionally, a recording.
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "vsss/sim/match_statistics.h"
#include "vsss/sim/random.h"
#include "vsss/sim/recording.h"
#include "vsss/sim/referee.h"
#include "vsss/sim/team_policy.h"
#include "vsss/sim/world.h"

namespace vsss::sim {

// What the cameras get wrong. Off by default; deterministic (seeded) when on.
struct VisionNoise {
  double position_sd = 0.0;  // m, Gaussian on every x and y, >= 0
  double heading_sd = 0.0;   // rad, Gaussian on robot headings, >= 0
  int latency_ticks = 0;     // observations are this many ticks old, >= 0
};

struct MatchConfig {
  SimConfig sim;
  FieldModel field;
  RefereeConfig referee;
  VisionNoise vision;
  std::uint64_t seed = 1;
  std::optional<Team> first_kickoff;  // drawn from the seed when unset
  Team first_left = Team::Blue;       // the team defending the -x goal in the first half
  std::optional<Placement> start;     // bodies' start; the kickoff line-up when unset
  // Open with the first KICKOFF's cycle (automatic referee); false: straight into GAME_ON.
  bool begin_with_kickoff = true;
  bool record = false;
  std::string description;  // kept in the recording
  std::string build;        // the program's version, kept in the recording (RecordingInfo::build)
};

struct PolicyCounters {
  int moves_while_stopped = 0;  // ticks with non-zero wheel commands outside GAME_ON
  int placements_proposed = 0;  // restarts for which the team proposed its own placement
  int placements_rejected = 0;  // proposals replaced by the default
  int fouls_conceded = 0;       // restarts given to the other team for its fouls
  bool operator==(const PolicyCounters&) const = default;
};

struct CommandRecord {
  std::int64_t tick = 0;
  RefereeCommand command;
  bool operator==(const CommandRecord&) const = default;
};

struct MatchResult {
  Score score;
  std::vector<GoalRecord> goals;
  std::vector<CommandRecord> commands;
  std::array<PolicyCounters, kTeams> counters;
  std::vector<PlacementRejection> rejections;
  std::int64_t ticks = 0;
  double time = 0.0;  // s simulated (play plus stoppages)
  bool finished = false;
  std::uint64_t final_hash = 0;
  MatchStatistics statistics;
};

// The parts of one Match::step, for profilers (bench_match). sim reads no clock; a probe may.
enum class TickPhase : std::uint8_t { Observation, Policy, Physics, Referee, Recording, Done };
class TickProbe {
 public:
  virtual ~TickProbe() = default;
  virtual void enter(TickPhase phase) = 0;  // as each part of a step begins; Done at its end
};

class Match {
 public:
  Match(const MatchConfig& config, std::unique_ptr<TeamPolicy> blue,
        std::unique_ptr<TeamPolicy> yellow);

  // One control tick.
  void step();
  // Steps until the game ends or `until` seconds of simulated time have passed.
  MatchResult run(std::optional<double> until = std::nullopt);
  bool finished() const { return referee_.finished(); }

  // Orders a referee command now (scripted scenarios).
  void order(const RefereeCommand& command);

  World& world() { return world_; }
  const World& world() const { return world_; }
  const Referee& referee() const { return referee_; }
  TeamPolicy& policy(Team t) { return *policies_[index(t)]; }
  const TeamPolicy& policy(Team t) const { return *policies_[index(t)]; }
  const MatchConfig& config() const { return config_; }
  // The recording so far (config.record), else nullptr.
  const Recording* recording() const { return record_ ? &recording_ : nullptr; }
  MatchResult result() const;
  // Every referee command so far and the per-policy counters (what result() copies).
  const std::vector<CommandRecord>& commands() const { return commands_; }
  const PolicyCounters& counters(Team t) const { return counters_[index(t)]; }
  // What `team` sees now (with vision noise and latency as configured).
  Observation observe(Team team);
  // Told where each step is (nullptr: nobody, the default).
  void setProbe(TickProbe* probe) { probe_ = probe; }

 private:
  void apply(const RefereeStep& step);
  RefereeView viewFor(Team team, const RefereeCommand& c) const;
  void recordTick();
  void mark(TickPhase phase) {
    if (probe_) probe_->enter(phase);
  }

  MatchConfig config_;
  World world_;
  Referee referee_;
  std::array<std::unique_ptr<TeamPolicy>, kTeams> policies_;
  std::array<Rng, kTeams> vision_rng_;
  std::deque<WorldState> seen_;  // the last latency_ticks + 1 states, newest at the back
  std::vector<CommandRecord> commands_;
  std::array<PolicyCounters, kTeams> counters_{};
  bool record_;
  Recording recording_;
  std::array<TeamLabels, kTeams> last_labels_;
  std::vector<std::string> notes_;  // scratch for takeNotes
  TickProbe* probe_ = nullptr;
  MatchStatisticsRecorder statistics_;
};

// The team that kicks off first, drawn from the match seed.
Team drawFirstKickoff(std::uint64_t seed);

}  // namespace vsss::sim
