// vsss fairness: the blue - yellow and -x - +x differences of a policy against itself, and the
// command's flags.
#include <catch2/catch.hpp>

#include <iostream>
#include <sstream>

#include "commands.h"
#include "tournament_fixtures.h"
#include "vsss/app/cli.h"
#include "vsss/app/fairness.h"

using namespace vsss::app;
using vsss::app::testing::outDir;
using vsss::sim::Half;
using vsss::sim::Team;

namespace {

GameRecord selfGame(int index, Team first_left, vsss::sim::Score score,
                    std::vector<vsss::sim::GoalRecord> goals = {}) {
  GameRecord g;
  g.plan.index = index;
  g.plan.first_left = first_left;
  g.blue = g.yellow = "fsm";
  g.score = score;
  g.goals = std::move(goals);
  return g;
}

const FairnessRow& find(const FairnessTable& t, FairnessSplit split, const std::string& q) {
  for (const auto& r : t.rows) {
    if (r.split == split && r.quantity == q) return r;
  }
  FAIL("no row " << q);
  throw;
}

struct Captured {
  int code;
  std::string out, err;
};

Captured fairness(std::vector<std::string> args) {
  args.insert(args.begin(), "fairness");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  const int code = runFairness(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  return {code, out.str(), err.str()};
}

}  // namespace

TEST_CASE("the colour rows are blue - yellow per game with a Student t interval") {
  std::vector<GameRecord> games{selfGame(0, Team::Blue, {2, 0}), selfGame(1, Team::Blue, {1, 1}),
                                selfGame(2, Team::Yellow, {0, 1})};
  games[0].stats.team[0].shots_on_target = 5;
  games[0].stats.team[1].shots_on_target = 1;
  games[1].stats.team[1].saves = 3;
  games[2].counters[0].fouls_conceded = 2;
  games[2].stats.team[0].possession = 3.0;
  games[2].stats.team[1].possession = 1.0;
  const FairnessTable t = fairnessTable("fsm", games);
  CHECK(t.games == 3);
  const FairnessRow& goals = find(t, FairnessSplit::Colour, "goals");
  CHECK(goals.first == Approx(1.0));
  CHECK(goals.second == Approx(2.0 / 3.0));
  REQUIRE(goals.difference);
  // Differences 2, 0, -1: mean 1/3, sd sqrt(7/3), t(2, 0.975) = 4.302653.
  CHECK(goals.difference->mean == Approx(1.0 / 3.0));
  const double half_width = 4.302653 * std::sqrt(7.0 / 3.0) / std::sqrt(3.0);
  CHECK(goals.difference->ci.low == Approx(1.0 / 3.0 - half_width).epsilon(1e-5));
  CHECK(goals.difference->ci.high == Approx(1.0 / 3.0 + half_width).epsilon(1e-5));
  CHECK(find(t, FairnessSplit::Colour, "shots on target").difference->mean == Approx(4.0 / 3.0));
  CHECK(find(t, FairnessSplit::Colour, "saves").difference->mean == Approx(-1.0));
  CHECK(find(t, FairnessSplit::Colour, "fouls conceded").first == Approx(2.0 / 3.0));
  // Possession shares: 0.5 and 0.5 with nobody touching the ball, then 0.75 and 0.25.
  CHECK(find(t, FairnessSplit::Colour, "possession").difference->mean == Approx(0.5 / 3.0));
}

TEST_CASE("side goals count for the end the scorer defended in that half") {
  using G = vsss::sim::GoalRecord;
  std::vector<GameRecord> games{
      selfGame(0, Team::Blue, {2, 1},
               {G{Team::Blue, Half::First, 1.0, 60, false},               // blue defends -x
                G{Team::Blue, Half::Second, 1.0, 9000, false},            // blue now defends +x
                G{Team::Yellow, Half::Second, 2.0, 9100, false},          // yellow now defends -x
                G{Team::Yellow, Half::Second, 3.0, 9200, true},           // annulled
                G{Team::Blue, Half::OvertimeFirst, 1.0, 20000, false}}),  // overtime: left out
      selfGame(1, Team::Yellow, {0, 1}, {G{Team::Yellow, Half::First, 5.0, 300, false}})};
  const FairnessTable table = fairnessTable("fsm", games);  // kept: find returns a row of it
  const FairnessRow& side = find(table, FairnessSplit::Side, "goals");
  CHECK(side.first == Approx(1.5));   // from -x: 2 in game 0 (blue, then yellow), 1 in game 1
  CHECK(side.second == Approx(0.5));  // from +x: 1 in game 0, 0 in game 1
  CHECK(side.difference->mean == Approx(1.0));
}

TEST_CASE("a game that is not the policy against itself is refused") {
  std::vector<GameRecord> games{selfGame(0, Team::Blue, {0, 0})};
  games[0].yellow = "bt";
  CHECK_THROWS_AS(fairnessTable("fsm", games), std::invalid_argument);
  CHECK(fairnessMarkdown({fairnessTable("fsm", {selfGame(0, Team::Blue, {1, 0})})})
            .find("| fsm | 1 | blue - yellow | goals | 1.000 | 0.000 |  |  |") !=
        std::string::npos);
}

TEST_CASE("vsss fairness plays the tournament's games and rejects bad flags with exit code 2") {
  const Captured played =
      fairness({"--policies", "chaser", "--games", "2", "--duration", "10", "--jobs", "2"});
  REQUIRE(played.code == kExitOk);
  CHECK(played.out.find("| chaser | 2 | -x - +x | goals |") != std::string::npos);

  // The same games from a `vsss tournament` run of chaser against itself.
  const std::string dir = outDir("fairness-from");
  std::vector<std::string> args{"tournament", "--blue", "chaser",     "--yellow", "chaser",
                                "--games",    "2",      "--duration", "10",       "--jobs",
                                "1",          "--out",  dir};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream quiet;
  auto* old = std::cout.rdbuf(quiet.rdbuf());
  const int code = runTournament(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old);
  REQUIRE(code == kExitOk);
  const Captured read = fairness({"--from", dir});
  REQUIRE(read.code == kExitOk);
  CHECK(read.out == played.out);

  for (const auto& [bad, flag] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--games", "1"}, "--games"},
           {{"--games", "many"}, "--games"},
           {{"--jobs", "0"}, "--jobs"},
           {{"--policies", "nosuch"}, "nosuch"},
           {{"--duration", "-5"}, "--duration"},
           {{"--from", dir, "--games", "4"}, "--games"},
           {{"--from", outDir("fairness-none")}, "fairness-none"},
           {{"--bogus"}, "bogus"}}) {
    const Captured c = fairness(bad);
    INFO(c.err);
    CHECK(c.code == kExitBadInput);
    CHECK(c.err.find(flag) != std::string::npos);
  }
}
