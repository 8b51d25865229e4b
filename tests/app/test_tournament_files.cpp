#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tournament_fixtures.h"
#include "vsss/app/cli.h"
#include "vsss/app/text_file.h"

using namespace vsss::app;
using vsss::app::testing::outDir;
using vsss::app::testing::slurp;
using vsss::app::testing::smallTournament;
namespace fs = std::filesystem;

namespace {

std::string playInto(const std::string& name, const TournamentSettings& s, const Shard& shard,
                     int jobs = 2) {
  const std::string dir = outDir(name);
  writeTournament(dir, s, shard, playGames(s, shardGames(s.games, shard), jobs),
                  RunInfo{jobs, 1.0});
  return dir;
}

// summary.json without its wall-clock "run" section.
nlohmann::json summaryWithoutRun(const std::string& dir) {
  auto j = nlohmann::json::parse(slurp(fs::path(dir) / "summary.json"));
  j.erase("run");
  return j;
}

}  // namespace

TEST_CASE("a tournament directory holds the manifest, the games and the reports") {
  const TournamentSettings s = smallTournament(4);
  const std::string dir = playInto("files", s, {});
  for (const char* f :
       {"tournament.json", "games.jsonl", "summary.json", "report.md", "report.html"}) {
    INFO(f);
    CHECK(fs::file_size(fs::path(dir) / f) > 0);
  }
  CHECK(fs::file_size(fs::path(dir) / "goal_difference.png") > 1000);
  const TournamentDir back = readTournament(dir);
  CHECK(back.settings == s);
  CHECK(back.shard == Shard{0, 1});
  REQUIRE(back.games.size() == 4);
  CHECK(back.games[3].plan == planGame(s, 3));

  const auto summary = nlohmann::json::parse(slurp(fs::path(dir) / "summary.json"));
  CHECK(summary["games"] == 4);
  CHECK(summary["run"]["jobs"] == 2);
  const int wins = summary["results"]["wins"]["games"];
  const int ties = summary["results"]["ties"]["games"];
  const int losses = summary["results"]["losses"]["games"];
  CHECK(wins + ties + losses == 4);
  const std::string report = slurp(fs::path(dir) / "report.md");
  CHECK(report.find("| bt wins | 34.80 % |") != std::string::npos);
  CHECK(report.find("Goal difference per game (bt - fsm)") != std::string::npos);
}

TEST_CASE("merged shards equal a single run") {
  const TournamentSettings s = smallTournament(5, 11);
  const std::string single = playInto("single", s, {}, 1);
  std::vector<TournamentDir> shards;
  for (int k : {2, 0, 1}) {  // any order
    shards.push_back(readTournament(playInto("shard" + std::to_string(k), s, {k, 3})));
  }
  CHECK(shards[0].games.size() == 1);  // games 2 of 0..4
  const TournamentDir merged = mergeShards(shards);
  const std::string out = outDir("merged");
  writeTournament(out, merged.settings, merged.shard, merged.games, std::nullopt);
  for (const char* f : {"games.jsonl", "tournament.json", "report.md", "report.html"}) {
    INFO(f);
    CHECK(slurp(fs::path(out) / f) == slurp(fs::path(single) / f));
  }
  CHECK(slurp(fs::path(out) / "goal_difference.png") ==
        slurp(fs::path(single) / "goal_difference.png"));
  CHECK(summaryWithoutRun(out) == summaryWithoutRun(single));
  CHECK_FALSE(nlohmann::json::parse(slurp(fs::path(out) / "summary.json")).contains("run"));
}

TEST_CASE("merging refuses shards that do not make one tournament") {
  const TournamentSettings s = smallTournament(4, 3);
  const TournamentDir a = readTournament(playInto("m0", s, {0, 2}));
  const TournamentDir b = readTournament(playInto("m1", s, {1, 2}));
  CHECK(mergeShards({a, b}).games.size() == 4);
  CHECK_THROWS_WITH(mergeShards({a, a, b}), Catch::Contains("overlapping"));
  CHECK_THROWS_WITH(mergeShards({b}), Catch::Contains("missing shard(s) 0 of 2"));
  CHECK_THROWS_AS(mergeShards({}), std::invalid_argument);

  TournamentSettings other = s;
  other.seed = 4;
  const TournamentDir c = readTournament(playInto("m-other", other, {1, 2}));
  CHECK_THROWS_WITH(mergeShards({a, c}), Catch::Contains("another tournament"));
  const TournamentDir d = readTournament(playInto("m-three", s, {1, 3}));
  CHECK_THROWS_WITH(mergeShards({a, d}), Catch::Contains("split the tournament differently"));
}

TEST_CASE("reading a directory checks its games against the manifest") {
  const TournamentSettings s = smallTournament(4, 5);
  const std::string dir = playInto("check", s, {0, 2});
  const fs::path games = fs::path(dir) / "games.jsonl";
  const std::string lines = slurp(games);
  // An unfinished shard: one of its two games is missing.
  std::ofstream(games, std::ios::binary) << lines.substr(0, lines.find('\n') + 1);
  CHECK_THROWS_WITH(readTournament(dir), Catch::Contains("1 of 2 games"));
  // A game of another shard.
  std::ofstream(games, std::ios::binary) << lines.substr(lines.find('\n') + 1) << lines;
  CHECK_THROWS_WITH(readTournament(dir), Catch::Contains("games.jsonl:1: game 2 does not belong"));
  std::ofstream(games, std::ios::binary) << "{\n";
  CHECK_THROWS_WITH(readTournament(dir), Catch::Contains("games.jsonl:1:"));
  CHECK_THROWS_WITH(readTournament(outDir("nothing")), Catch::Contains("tournament.json"));
}

TEST_CASE("a resumed run reads games appended after the manifest, and names a damaged line") {
  TournamentSettings s = smallTournament(4, 5);
  validate(s);
  const std::vector<GameRecord> games = playGames(s, shardGames(s.games, {}), 2);
  // What a killed run leaves: the manifest of its start (no games) and the games appended since.
  const std::string dir = outDir("appended");
  writeTournamentGames(dir, s, {}, {});
  {
    GameLog log(dir, {0, 1, 2, 3});
    log.add(games[1]);  // finishing out of order: held back until game 0 is in
    CHECK(slurp(fs::path(dir) / "games.jsonl").empty());
    log.add(games[0]);
    log.add(games[2]);
  }
  const std::string three = slurp(fs::path(dir) / "games.jsonl");
  CHECK(three ==
        gameToJson(games[0]) + "\n" + gameToJson(games[1]) + "\n" + gameToJson(games[2]) + "\n");
  CHECK(readTournament(dir, true).games == std::vector<GameRecord>(games.begin(), games.end() - 1));
  CHECK_THROWS_WITH(readTournament(dir), Catch::Contains("3 of 0 games"));
  // A last line cut short by the kill is not a game.
  std::ofstream(fs::path(dir) / "games.jsonl", std::ios::binary | std::ios::app)
      << gameToJson(games[3]).substr(0, 40);
  CHECK(readTournament(dir, true).games.size() == 3);
  CHECK(readTournament(dir, true).damage.empty());
  // A damaged line: named, and the games before it are the valid prefix.
  std::ofstream(fs::path(dir) / "games.jsonl", std::ios::binary)
      << gameToJson(games[0]) << "\n{\"garbage\": 1}\n"
      << gameToJson(games[2]) << "\n";
  const TournamentDir damaged = readTournament(dir, true);
  CHECK(damaged.games.size() == 1);
  CHECK_THAT(damaged.damage, Catch::StartsWith((fs::path(dir) / "games.jsonl").string() + ":2: "));
}

TEST_CASE("games played in another world do not pass as the manifest's") {
  TournamentSettings s = smallTournament(2, 5);
  validate(s);
  const std::string dir = outDir("other-world");
  std::vector<GameRecord> games = playGames(s, shardGames(s.games, {}), 2);
  games[1].physics = "p.yaml 0123456789abcdef";  // e.g. the profile file edited mid-run
  writeTournament(dir, s, {}, games, std::nullopt);
  CHECK_THROWS_WITH(readTournament(dir),
                    Catch::Contains("games.jsonl:2: game 1 was played with physics p.yaml "
                                    "0123456789abcdef, not the manifest's firasim "));
  // Shards of two worlds: the merge names both.
  TournamentSettings a = smallTournament(4, 3), b = a;
  validate(a);
  b.physics = "real-robot";
  validate(b);
  const TournamentDir s0 = readTournament(playInto("w0", a, {0, 2}));
  const TournamentDir s1 = readTournament(playInto("w1", b, {1, 2}));
  CHECK_THROWS_WITH(mergeShards({s0, s1}),
                    Catch::Contains("physics firasim ") && Catch::Contains(" against real-robot "));
}

TEST_CASE("a full disk is an environment failure naming the file and the OS's reason") {
  // /dev/full takes the open and refuses the write with ENOSPC, like a full disk.
  CHECK_THROWS_AS(writeTextFile("/dev/full", "x"), EnvironmentError);
  CHECK_THROWS_WITH(writeTextFile("/dev/full", "x"),
                    "cannot write /dev/full: No space left on device");
  CHECK_THROWS_WITH(writeTextFile("/nonexistent-dir/f.json", "x"),
                    "cannot create /nonexistent-dir/f.json: No such file or directory");
}
