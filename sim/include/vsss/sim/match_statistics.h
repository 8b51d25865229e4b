#pragma once
// Game statistics gathered tick by tick from the world state: shots on target, saves,
// possession, speeds, where the ball was. docs/TOURNAMENT.md#game-statistics defines each. The
// recorder only reads the state (no physics, no randomness), so games are unchanged by it.
#include <array>
#include <cstdint>
#include <optional>

#include "vsss/sim/field.h"
#include "vsss/sim/sim_config.h"
#include "vsss/sim/world_state.h"

namespace vsss::sim {

struct TeamStatistics {
  int shots_on_target = 0;       // shots by this team at the other goal
  int saves = 0;                 // the other team's shots on target this team's robots stopped
  double possession = 0.0;       // s of play in which this team touched the ball last
  double robot_speed_sum = 0.0;  // m/s, the team's mean robot speed summed over play ticks
  double own_third = 0.0;        // s of play the ball spent in the third in front of its goal
  bool operator==(const TeamStatistics&) const = default;
};

struct MatchStatistics {
  std::int64_t ticks = 0;                     // every tick the recorder saw
  std::int64_t play_ticks = 0;                // ticks of GAME_ON
  double dt = 0.0;                            // s per tick
  double ball_speed_sum = 0.0;                // m/s summed over play ticks
  double middle_third = 0.0;                  // s of play with the ball in the middle third
  std::array<TeamStatistics, kTeams> team{};  // by colour

  double playTime() const { return static_cast<double>(play_ticks) * dt; }
  double inPlayFraction() const {
    return ticks ? static_cast<double>(play_ticks) / static_cast<double>(ticks) : 0.0;
  }
  double meanBallSpeed() const { return play_ticks ? ball_speed_sum / play_ticks : 0.0; }
  double meanRobotSpeed(Team t) const {
    return play_ticks ? team[index(t)].robot_speed_sum / play_ticks : 0.0;
  }
  // The share of the possessed play time `t` had, in [0, 1]; 0.5 when nobody touched the ball.
  double possessionShare(Team t) const;
  bool operator==(const MatchStatistics&) const = default;
};

class MatchStatisticsRecorder {
 public:
  // A shot is on target when the ball moves at least this fast (m/s) ...
  // A shot starts on a tick no robot touches the ball, the last touch being the attacking team's.
  static constexpr double kShotSpeed = 0.25;
  // ... and its straight path crosses the goal line between the posts within this time (s).
  static constexpr double kShotHorizon = 1.0;
  // A robot touches the ball when the ball's surface is this close to the robot's square (m):
  // a little more than the vision noise, so a push is seen as touching on every tick.
  static constexpr double kTouchGap = 0.005;

  MatchStatisticsRecorder(const FieldModel& field, const SimConfig& config);
  // After each tick: the state and whether the tick was played in GAME_ON.
  void add(const WorldState& s, bool playing);
  const MatchStatistics& statistics() const { return stats_; }

 private:
  std::optional<Team> toucher(const WorldState& s) const;
  // The team attacking the goal the ball is heading into, on target; nullopt when it is not.
  std::optional<Team> shotBy(const WorldState& s) const;

  FieldModel field_;
  double robot_half_ = 0.0;   // m
  double ball_radius_ = 0.0;  // m
  MatchStatistics stats_;
  std::optional<Team> last_touch_;  // reset at every stoppage
  std::optional<Team> shot_;        // the team whose shot on target is under way
};

}  // namespace vsss::sim
