// `vsss stats`' reader and statistics: the same numbers from a recording as the match loop's
// own, and from FIRASim frames logs (tests/data/firasim_games, provenance in its PROVENANCE.md).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "vsss/app/game_stats.h"
#include "vsss/app/policies.h"
#include "vsss/app/stats.h"
#include "vsss/sim/match.h"
#include "vsss/sim/physics_profiles.h"

using namespace vsss;
using namespace vsss::app;

namespace {

const std::string kGames = VSSS_SOURCE_DIR "/tests/data/firasim_games/";

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A scratch frames log: the free-ball cut's header and referee.txt, then `rows`.
std::string scratchFrames(const std::string& name, const std::string& rows) {
  const std::filesystem::path dir = std::filesystem::path(VSSS_BINARY_DIR) / "stats_scratch" / name;
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kGames + "game2_free_ball/referee.txt", dir / "referee.txt",
                             std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(kGames + "game2_free_ball/frames.csv");
  std::string header;
  std::getline(in, header);
  std::ofstream(dir / "frames.csv") << header << "\n" << rows;
  return (dir / "frames.csv").string();
}

}  // namespace

TEST_CASE("a recording's statistics are the match loop's own, restarts included") {
  sim::MatchConfig config;
  config.sim = sim::firasimProfile();
  config.seed = 5;
  config.record = true;
  config.referee.half_duration = 75.0;  // s: the game goes through half time
  sim::Match match(config, makePolicy("bt"), makePolicy("fsm"));
  const sim::MatchResult result = match.run(180.0);
  const std::filesystem::path path =
      std::filesystem::path(VSSS_BINARY_DIR) / "stats_scratch" / "bt_fsm.rec";
  std::filesystem::create_directories(path.parent_path());
  match.recording()->save(path.string());

  const GameStats g = gameStats(readGameLog(path.string()), config.sim);
  // Exactly the match loop's numbers, but for the tick at half time: the recording holds the
  // state after the referee changed ends, the loop's recorder saw it before.
  const sim::MatchStatistics& m = result.statistics;
  CHECK(g.match.ticks == m.ticks);
  CHECK(g.match.play_ticks == m.play_ticks);
  const double dt = config.sim.dt;
  CHECK(g.match.ball_speed_sum == Approx(m.ball_speed_sum).margin(2.0));
  CHECK(g.match.middle_third == Approx(m.middle_third).margin(dt + 1e-9));
  for (int t = 0; t < sim::kTeams; ++t) {
    CHECK(g.match.team[t].shots_on_target == m.team[t].shots_on_target);
    CHECK(g.match.team[t].saves == m.team[t].saves);
    CHECK(g.match.team[t].possession == Approx(m.team[t].possession).margin(dt + 1e-9));
    CHECK(g.match.team[t].own_third == Approx(m.team[t].own_third).margin(dt + 1e-9));
    CHECK(g.match.team[t].robot_speed_sum == Approx(m.team[t].robot_speed_sum).margin(2.0));
  }
  int free_balls = 0, penalties = 0, goal_kicks = 0;
  for (const auto& c : result.commands) {
    free_balls += c.command.foul == sim::Foul::FreeBall;
    penalties += c.command.foul == sim::Foul::PenaltyKick;
    goal_kicks += c.command.foul == sim::Foul::GoalKick;
  }
  REQUIRE(free_balls + penalties + goal_kicks > 0);  // the game has restarts to count
  CHECK(g.free_balls == free_balls);
  CHECK(g.penalty_kicks[0] + g.penalty_kicks[1] == penalties);
  CHECK(g.goal_kicks[0] + g.goal_kicks[1] == goal_kicks);
  int free_ball_places = 0;
  for (int k : g.free_ball_places) free_ball_places += k;
  CHECK(free_ball_places == free_balls);
  // Goals: the referee's, a kickoff called in play.
  REQUIRE(result.score.of(sim::Team::Blue) + result.score.of(sim::Team::Yellow) > 0);
  CHECK(g.goals[0] == result.score.of(sim::Team::Blue));
  CHECK(g.goals[1] == result.score.of(sim::Team::Yellow));
}

TEST_CASE("a FIRASim free ball: counted once, where the ball lay, and the still time before it") {
  const GameLog log = readGameLog(kGames + "game2_free_ball/frames.csv");
  CHECK(log.dt == Approx(0.016));
  REQUIRE(log.states.size() == 238);
  const GameStats g = gameStats(log, sim::firasimProfile());
  CHECK(g.free_balls == 1);
  // The ball lay at (-0.728, 0.351): against the goal-line wall beside blue's goal.
  CHECK(g.free_ball_places[static_cast<int>(BallPlace::EndWall)] == 1);
  // In play from the first frame (step 109008) to the call (step 112240): 202 frames of 16 ms,
  // the ball still throughout and against that wall.
  CHECK(g.match.play_ticks == 202);
  CHECK(g.match.playTime() == Approx(3.232));
  CHECK(g.ball_still == Approx(3.232));
  CHECK(g.ball_place_time[static_cast<int>(BallPlace::EndWall)] == Approx(3.232));
  CHECK(g.match.team[0].own_third == Approx(3.232));  // blue defends -x
  CHECK(g.totalGoals() == 0);
  CHECK(g.penalty_kicks == std::array<int, 2>{0, 0});
}

TEST_CASE("a FIRASim goal from an xz frames log: the scorer, the shot, no earlier restart") {
  const GameStats g =
      gameStats(readGameLog(kGames + "game2_goal/frames.csv.xz"), sim::firasimProfile());
  CHECK(g.goals == std::array<int, 2>{1, 0});  // blue, into yellow's goal at +x
  CHECK(g.match.team[0].shots_on_target >= 1);
  // The restarts called before the cut's first frame are not the cut's.
  CHECK(g.free_balls == 0);
  CHECK(g.match.meanBallSpeed() > 0.05);
}

TEST_CASE("games of two worlds are not summed, and rates carry their Poisson interval") {
  const GameStats a =
      gameStats(readGameLog(kGames + "game2_free_ball/frames.csv"), sim::firasimProfile());
  GameStats b = a;
  b.match.dt = 1.0 / 60;
  CHECK_THAT(errorOf([&] {
               combine({a, b});
             }),
             Catch::Contains("combine games of one world at a time"));
  const GameStats two = combine({a, a});
  CHECK(two.free_balls == 2);
  CHECK(two.match.playTime() == Approx(2 * 3.232));
  // 15 goals in 70 minutes: the exact interval [0.120, 0.353] per minute.
  const Rate r = ratePerMinute(15, 70 * 60.0);
  CHECK(r.per_minute == Approx(15.0 / 70));
  CHECK(r.low == Approx(0.1199).epsilon(0.002));
  CHECK(r.high == Approx(0.3534).epsilon(0.002));
}

TEST_CASE("bad game logs are refused naming the file and line") {
  CHECK_THAT(errorOf([] { readGameLog("game.txt"); }), Catch::Contains("not a game log"));
  const std::string short_row = scratchFrames("short_row", "0.004,4752,0.0,0.0,0.0,0.0\n");
  CHECK_THAT(errorOf([&] { readGameLog(short_row); }), Catch::Contains("frames.csv:2: 6 columns"));
  std::string row = "0.004,4752,x1";
  for (int i = 0; i < 33; ++i) row += ",0";
  const std::string not_number = scratchFrames("not_number", row + "\n");
  CHECK_THAT(errorOf([&] { readGameLog(not_number); }),
             Catch::Contains("frames.csv:2: 'x1' is not a number"));
  std::filesystem::remove(std::filesystem::path(not_number).parent_path() / "referee.txt");
  CHECK_THAT(errorOf([&] { readGameLog(not_number); }), Catch::Contains("referee.txt"));
}
