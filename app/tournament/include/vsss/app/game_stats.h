#pragma once
// The statistics of one game, whichever world played it (a GameLog): the game statistics of a
// tournament's games.jsonl and summary.json (the same sim::MatchStatisticsRecorder, fed the
// logged states), the restarts the referee called, and where the ball and robots were: free
// balls by place, ball speeds, time against walls and in corners, contests.
// docs/SIM.md#game-statistics defines each.
#include <array>
#include <string>
#include <vector>

#include "vsss/app/game_log.h"
#include "vsss/sim/field.h"
#include "vsss/sim/match_statistics.h"
#include "vsss/sim/sim_config.h"

namespace vsss::app {

// Where the ball is, by the nearest walls (m, ball centre).
enum class BallPlace { Corner, SideWall, EndWall, NearWall, Open };
inline constexpr std::array<const char*, 5> kBallPlaceNames = {"corner", "side wall", "end wall",
                                                               "near a wall", "open"};
// Within this distance (m) of both a side wall and a goal line (a square in each corner that
// holds its 7 cm triangle).
inline constexpr double kCornerZone = 0.15;
// The ball's surface this close (m) to a wall counts as against it (side or end wall, by the
// nearer one; the goal's walls are end walls) ...
inline constexpr double kWallGap = 0.01;
// ... and its centre this close (m) as near a wall (the league harness's "|y| > 0.55").
inline constexpr double kNearWall = 0.10;
BallPlace ballPlace(const sim::FieldModel& field, double ball_radius, sim::Vec2 ball);

// Ball speed bins (m/s, lower edges); the last is open-ended.
inline constexpr std::array<double, 5> kBallSpeedEdges = {0.0, 0.05, 0.25, 0.5, 1.0};
// Below this speed (m/s) the ball is still (VSSReferee's stuck-ball threshold, about 0.1 m/s).
inline constexpr double kStillSpeed = 0.1;
// Two robots are in contact when their centres are closer than this (m): face to face 0.075.
inline constexpr double kRobotContact = 0.085;

struct GameStats {
  std::string source;
  sim::MatchStatistics match;  // as in games.jsonl
  // By the scoring colour: the referee's goals, each a KICKOFF called in play for the other team
  // (VSSReferee and ours; VSSReferee calls a goal a little earlier: docs/SIM.md).
  std::array<int, sim::kTeams> goals{};
  std::array<int, sim::kTeams> penalty_kicks{};  // by the kicking colour
  std::array<int, sim::kTeams> goal_kicks{};
  int free_balls = 0;
  std::array<int, kBallPlaceNames.size()>
      free_ball_places{};  // BallPlace of the last state in play before the call
  // s of play:
  std::array<double, kBallSpeedEdges.size()> ball_speed_time{};
  double ball_still = 0.0;
  std::array<double, kBallPlaceNames.size()> ball_place_time{};  // by BallPlace
  double contested = 0.0;          // robots of both teams touching the ball
  double robots_in_contact = 0.0;  // some robot in contact with an opponent
  double fast_robot_time = 0.0;    // robot-seconds above 0.5 m/s, over the 6 robots

  int totalGoals() const { return goals[0] + goals[1]; }
};

// One game's statistics. `config` gives the sizes (robot, ball); the field is the league's.
GameStats gameStats(const GameLog& log, const sim::SimConfig& config);

// Per minute of play: a count and its exact 95 % Poisson interval.
struct Rate {
  int count = 0;
  double per_minute = 0.0;
  double low = 0.0, high = 0.0;
};
Rate ratePerMinute(int count, double play_seconds);

// The rates, means and shares that `vsss stats` prints, as text (a table per game and the
// whole set) and as JSON (the same numbers, keyed).
std::string statsText(const std::vector<GameStats>& games, const GameStats& all);
std::string statsJson(const std::vector<GameStats>& games, const GameStats& all);

// Several games as one: counts and times summed (the logs must share their dt).
GameStats combine(const std::vector<GameStats>& games);

}  // namespace vsss::app
