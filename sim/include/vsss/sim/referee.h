#pragma once
// The automatic referee: VSSReferee's checks (docs/SOURCES.md) and the command cycle
// foul -> placements -> STOP -> GAME_ON, all in simulated time. It knows nothing of strategy:
// teams appear only as proposed placements. docs/REFEREE.md describes every rule.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsss/sim/field.h"
#include "vsss/sim/placement_rules.h"
#include "vsss/sim/referee_command.h"
#include "vsss/sim/world.h"

namespace vsss::sim {

struct RefereeConfig {
  bool automatic = true;         // false: fouls and restarts only when ordered (scripted scenarios)
  double half_duration = 300.0;  // s of play per half, > 0
  bool overtime = false;         // two overtime halves when the game ends level
  double overtime_half_duration = 180.0;   // s, > 0
  double stuck_speed = 0.1;                // m/s, the ball is "stuck" at or below this
  double stuck_time = 5.0;                 // s (VSSReferee; the rulebook says 10)
  double near_ball_distance = 0.1125;      // m, "near" for the stuck-in-area rule
  double play_time_limit = 3.0;            // s a foul may stay pending in a play
  int crowd_limit = 2;                     // this many robots of a team in a goal area is a foul
  double placement_time = 4.0;             // s from a foul to the placement
  double placement_time_after_goal = 8.0;  // s from a goal to the kickoff placement
  double stop_time = 4.0;                  // s from STOP to GAME_ON (the transition time)
};

enum class Phase : std::uint8_t {
  Playing,  // GAME_ON
  Placing,  // a restart was called; teams are placing (robots must stand still)
  Stopped,  // STOP: placed, waiting for GAME_ON
  Halted,   // HALT: half time or the end
};

struct GoalRecord {
  Team scorer = Team::Blue;
  Half half = Half::First;
  double half_time = 0.0;  // s into the half
  std::int64_t tick = 0;
  bool annulled = false;  // scored during a pending goal kick
  bool operator==(const GoalRecord&) const = default;
};

// Why a team's proposal was replaced by the default placement.
struct PlacementRejection {
  Team team = Team::Blue;
  Foul foul = Foul::Kickoff;
  std::int64_t tick = 0;
  std::string reason;
};

// What the referee decided during one tick; the match carries it out.
struct RefereeStep {
  std::vector<RefereeCommand> commands;  // issued this tick, in order
  bool wants_placements = false;   // a restart was issued: ask both teams for their placements
  std::optional<Placement> place;  // teleport the bodies now
  bool swap_sides = false;         // half time: the teams change ends
  std::optional<GoalRecord> goal;  // a goal was scored (or annulled) this tick
};

class Referee {
 public:
  Referee(const RefereeConfig& config, const FieldModel& field, Team first_kickoff);

  // The first command of the game: KICKOFF when automatic and `kickoff`, else GAME_ON.
  RefereeStep start(const WorldState& s, bool kickoff = true);
  // Called after every world step.
  RefereeStep update(const World& world, const StepEvents& events);
  // Orders a command now (scripted scenarios, tests). A restart starts the placement cycle.
  RefereeStep order(const RefereeCommand& command, const World& world);
  // The teams' answers to `wants_placements`, in their own frames (nullopt: no proposal).
  // Missing or invalid proposals are replaced by the default placement; rejections() says why.
  void submitPlacements(const World& world,
                        const std::array<std::optional<TeamPlacement>, kTeams>& proposals);

  const RefereeCommand& lastCommand() const { return last_; }
  // The restart being prepared while placing (its command), else the last command.
  const RefereeCommand& currentRestart() const { return restart_; }
  Phase phase() const { return phase_; }
  Half half() const { return half_; }
  double halfTime() const { return half_time_; }  // s of play into the current half
  const Score& score() const { return score_; }
  bool finished() const { return finished_; }
  const std::vector<GoalRecord>& goals() const { return goals_; }
  const std::vector<PlacementRejection>& rejections() const { return rejections_; }
  const RefereeConfig& config() const { return config_; }
  // The ball's spot for the restart being prepared (world frame).
  Vec2 restartBall() const { return restart_ball_; }

 private:
  struct Play {  // the ball is in `side`'s goal area
    Side side;
    std::optional<RefereeCommand> pending;
    double pending_since = 0.0;  // half time, s
  };

  RefereeCommand command(Foul foul, std::optional<Team> team = std::nullopt,
                         Quadrant q = Quadrant::None) const;
  void issue(RefereeStep& out, const RefereeCommand& c);
  void callRestart(RefereeStep& out, const RefereeCommand& c, const WorldState& s,
                   double placement_time);
  void checkPlay(RefereeStep& out, const World& world, const StepEvents& events);
  void checkStuckBall(RefereeStep& out, const World& world);
  void endHalf(RefereeStep& out, const WorldState& s);
  Team defenderOf(Side side, const WorldState& s) const;
  int robotsInArea(const WorldState& s, Team team, Side side) const;

  RefereeConfig config_;
  FieldModel field_;
  Team first_kickoff_;
  Phase phase_ = Phase::Halted;
  Half half_ = Half::First;
  double half_time_ = 0.0;
  std::int64_t half_ticks_ = 0;  // control ticks of play into the current half
  double phase_until_ = 0.0;     // world time (s) when the current Placing/Stopped phase ends
  bool auto_game_on_ = true;     // Stopped ends by itself (false after an ordered STOP)
  RefereeCommand last_;
  RefereeCommand restart_;
  Vec2 restart_ball_;
  std::optional<Placement> pending_placement_;
  std::optional<Play> play_;
  double stuck_for_ = 0.0;  // s the ball has been at or below stuck_speed
  Score score_;
  bool finished_ = false;
  std::vector<GoalRecord> goals_;
  std::vector<PlacementRejection> rejections_;
};

}  // namespace vsss::sim
