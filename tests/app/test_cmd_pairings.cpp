// `vsss tournament` with several pairings, tree files, --games auto, and the summary's power and
// game statistics.
#include <algorithm>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "tournament_fixtures.h"
#include "vsss/app/cli.h"
#include "vsss/app/stats.h"

using namespace vsss::app;
using vsss::app::testing::outDir;
using vsss::app::testing::slurp;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

int tournament(std::vector<std::string> args) {
  args.insert(args.begin(), "tournament");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return runTournament(static_cast<int>(argv.size()), argv.data());
}

std::string tree(const std::string& name) {
  // Appended step by step: GCC 12 at -O3 reports a false -Warray-bounds for the chained
  // operator+ here (GCC bug 105329's family).
  std::string path = VSSS_SOURCE_DIR;
  path += "/strategy/trees/ablations/";
  path += name;
  path += ".xml";
  return path;
}

std::vector<Json> lines(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::vector<Json> out;
  for (std::string l; std::getline(in, l);) out.push_back(Json::parse(l));
  return out;
}

}  // namespace

TEST_CASE("several --blue specs against one opponent: one directory each and one table") {
  const std::string out = outDir("pairings");
  REQUIRE(tournament({"--blue", "bt,bt:" + tree("no_reactive") + ",fsm:transitions=3", "--yellow",
                      "fsm", "--games", "2", "--duration", "20", "--jobs", "2", "--out", out}) ==
          kExitOk);
  const Json table = Json::parse(slurp(fs::path(out) / "pairings.json"));
  REQUIRE(table.at("pairings").size() == 3);
  std::vector<std::vector<Json>> games;
  for (const auto& row : table.at("pairings")) {
    const fs::path dir = fs::path(out) / row.at("dir").get<std::string>();
    CHECK(fs::exists(dir / "report.md"));
    games.push_back(lines(dir / "games.jsonl"));
    CHECK(games.back().size() == 2);
    CHECK(row.at("games").get<int>() == 2);
  }
  CHECK(table["pairings"][0]["dir"] == "00-bt-vs-fsm");
  CHECK(table["pairings"][1]["dir"] == "01-bt-no_reactive-vs-fsm");
  CHECK(table["pairings"][2]["dir"] == "02-fsm-transitions-3-vs-fsm");
  // The tree file and its hash are in every game and in the table.
  const Json& abl = games[1][0];
  CHECK(abl.at("trees").at("blue").at("file") == tree("no_reactive"));
  CHECK(games[0][0].at("trees").at("blue").at("hash") != abl.at("trees").at("blue").at("hash"));
  CHECK(games[1][1].at("trees").at("yellow").at("hash") == abl.at("trees").at("blue").at("hash"));
  CHECK(table["pairings"][1]["first"]["tree_hash"] == abl.at("trees").at("blue").at("hash"));
  CHECK_FALSE(games[2][0].contains("trees"));
  // No leaf of the paper's tree ever runs, so its reactive sequences behave as plain ones: the
  // reactivity ablation plays the paper's games exactly.
  for (int i = 0; i < 2; ++i) CHECK(games[0][i]["hash"] == games[1][i]["hash"]);
  CHECK(table["pairings"][1]["same_games_as"] == "bt");
  CHECK(table["pairings"][0]["same_games_as"].is_null());
  const std::string report = slurp(fs::path(out) / "report.md");
  CHECK(report.find("| Policy | Opponent | Games | Mean goal difference | 95 % CI |") !=
        std::string::npos);
  CHECK(report.find("FNV-1a") != std::string::npos);
}

TEST_CASE("the summary has the power analysis and the game statistics") {
  const std::string out = outDir("pairings-summary");
  REQUIRE(tournament({"--blue", "bt", "--yellow", "fsm", "--games", "4", "--duration", "30",
                      "--out", out}) == kExitOk);
  const Json s = Json::parse(slurp(fs::path(out) / "summary.json"));
  const Json& power = s.at("power");
  REQUIRE(power.at("rows").size() == 4);
  const double sd = s.at("goal_difference").at("sd").get<double>();
  CHECK(power.at("sd").get<double>() == sd);
  if (sd > 0) {
    CHECK(power["rows"][2]["effect"] == 0.2);
    CHECK(power["rows"][2]["games_needed"].get<long>() == *valuesNeeded(0.2, sd));
  }
  const Json& g = s.at("game_statistics");
  for (const char* key : {"goals", "free_balls", "penalty_kicks", "goal_kicks", "ball_in_play",
                          "ball_speed", "play_time"}) {
    INFO(key);
    CHECK(g.at(key).contains("mean"));
    CHECK(g.at(key).contains("sd"));
  }
  for (const char* key : {"shots_on_target", "saves", "possession", "robot_speed", "team_goals"}) {
    CHECK(g.at(key).at("first").contains("mean"));
  }
  CHECK(g["possession"]["first"]["mean"].get<double>() +
            g["possession"]["second"]["mean"].get<double>() ==
        Approx(1.0));
  const double goals =
      s["goals"]["first"]["mean"].get<double>() + s["goals"]["second"]["mean"].get<double>();
  CHECK(g["goals"]["mean"].get<double>() == Approx(goals));
  CHECK(g["ball_in_play"]["mean"].get<double>() > 0.0);
  CHECK(g["ball_in_play"]["mean"].get<double>() < 1.0);
  CHECK(slurp(fs::path(out) / "report.md").find("Shots on target") != std::string::npos);
}

TEST_CASE("games auto plays the games the effect needs") {
  // With --sd: planned up front, 10 games for 1 goal at sd 1.
  const std::string planned = outDir("auto-sd");
  REQUIRE(tournament({"--blue", "bt", "--yellow", "fsm", "--games", "auto", "--effect", "1", "--sd",
                      "1", "--duration", "5", "--out", planned}) == kExitOk);
  CHECK(lines(fs::path(planned) / "games.jsonl").size() == 10);
  CHECK(Json::parse(slurp(fs::path(planned) / "tournament.json"))["settings"]["games"] == 10);
  // From a pilot: at least the pilot's games, as many as its sd asks for.
  const std::string pilot = outDir("auto-pilot");
  REQUIRE(tournament({"--blue", "bt", "--yellow", "fsm", "--games", "auto", "--effect", "3",
                      "--pilot", "4", "--duration", "60", "--out", pilot}) == kExitOk);
  const auto games = lines(fs::path(pilot) / "games.jsonl");
  std::vector<double> d;
  for (std::size_t i = 0; i < 4; ++i) d.push_back(games[i]["difference"].get<double>());
  REQUIRE(sampleSd(d) > 0);
  CHECK(static_cast<long>(games.size()) == std::max(4L, *valuesNeeded(3, sampleSd(d))));
  // A pilot whose games all end alike (sd 0) plans nothing: it used to plan "4 games to detect".
  CHECK(tournament({"--blue", "bt", "--yellow", "fsm", "--games", "auto", "--effect", "3",
                    "--pilot", "4", "--duration", "10", "--out", outDir("auto-sd0")}) ==
        kExitBadInput);
}

TEST_CASE("bad pairings and game counts are refused with exit code 2") {
  const std::string out = outDir("pairings-bad");
  auto bad = [&](std::vector<std::string> args) {
    args.insert(args.end(), {"--duration", "5", "--out", out});
    return tournament(args);
  };
  CHECK(bad({"--blue", "bt,,fsm", "--yellow", "fsm"}) == kExitBadInput);
  CHECK(bad({"--blue", "bt:no/such/tree.xml", "--yellow", "fsm"}) == kExitBadInput);
  CHECK(bad({"--blue", "fsm:transitions=0", "--yellow", "fsm"}) == kExitBadInput);
  CHECK(bad({"--blue", "bt", "--yellow", "fsm", "--games", "auto"}) == kExitBadInput);
  CHECK(bad({"--blue", "bt", "--yellow", "fsm", "--games", "4", "--effect", "0.2"}) ==
        kExitBadInput);
  CHECK(bad({"--blue", "bt", "--yellow", "fsm", "--games", "auto", "--effect", "0.2", "--shard",
             "0/2"}) == kExitBadInput);
  CHECK(bad({"--blue", "bt", "--yellow", "fsm", "--games", "auto", "--effect", "0.01", "--sd", "3",
             "--max-games", "100"}) == kExitBadInput);
  CHECK(bad({"--blue", "bt", "--yellow", "bt,bt"}) == kExitBadInput);  // only bt vs bt: none
}
