// The input contract's helpers: strict numbers, bounded files, strict YAML, safe outputs.
#include <sys/stat.h>

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include "tournament_fixtures.h"
#include "vsss/app/input.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/tournament.h"

using namespace vsss::app;
using vsss::app::testing::outDir;
using vsss::app::testing::slurp;
namespace fs = std::filesystem;

TEST_CASE("numbers are read whole, decimal, finite and inside their range") {
  const NumberRange seconds{0.0, 3600.0, "s", true};
  CHECK(parseNumber("5", "--seconds", seconds) == 5.0);
  CHECK(parseNumber("2.5e1", "--seconds", seconds) == 25.0);
  CHECK(parseNumber("+.5", "--seconds", seconds) == 0.5);
  // Each of these was once accepted as something else (5 s, 0, 0 ticks, a day).
  CHECK_THROWS_WITH(parseNumber("5abc", "--seconds", seconds),
                    "--seconds '5abc' is not a decimal number (in (0, 3600] s)");
  CHECK_THROWS_WITH(parseNumber("0x10", "--seconds", seconds),
                    "--seconds '0x10' is not a decimal number (in (0, 3600] s)");
  CHECK_THROWS_WITH(parseNumber("1e19", "--seconds", seconds),
                    "--seconds '1e19' is outside the allowed range: must be in (0, 3600] s");
  CHECK_THROWS_WITH(parseNumber("1e400", "--seconds", seconds),
                    "--seconds '1e400' is outside the allowed range: must be in (0, 3600] s");
  CHECK_THROWS(parseNumber("0", "--seconds", seconds));  // (0, ...: open at 0
  for (const char* bad : {"", " 5", "5 ", "inf", "nan", "-", "1e", "1.2.3", "٣"}) {
    INFO(bad);
    CHECK_THROWS_AS(parseNumber(bad, "--x", seconds), std::invalid_argument);
  }
  CHECK(parseWhole("60", "--latency", 0, 60, "ticks") == 60);
  CHECK_THROWS_WITH(parseWhole("1e9", "--latency", 0, 60, "ticks"),
                    "--latency '1e9' is not a decimal whole number (in 0..60 ticks)");
  CHECK_THROWS_WITH(parseWhole("4294967300", "--games", 1, 100000),
                    "--games '4294967300' is outside the allowed range: must be in 1..100000");
  CHECK_THROWS(parseWhole("4.7", "--games", 1, 100000));
  CHECK(parseSeed("18446744073709551615", "--seed") == 18446744073709551615ull);
  CHECK_THROWS(parseSeed("-1", "--seed"));
  CHECK_THROWS(parseSeed("18446744073709551616", "--seed"));
}

TEST_CASE("input files must be regular files below the cap, and are read with a bound") {
  CHECK_THROWS_WITH(readInputFile("/dev/zero", 1024), "/dev/zero: not a regular file (a device)");
  const fs::path dir = outDir("input-files");
  fs::create_directories(dir);
  CHECK_THROWS_WITH(readInputFile(dir.string(), 1024),
                    dir.string() + ": not a regular file (a directory)");
  // A FIFO would block (or read for ever): refused without opening it.
  const fs::path fifo = dir / "fifo";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(readInputFile(fifo.string(), 1024),
                    fifo.string() + ": not a regular file (a FIFO)");
  const fs::path big = dir / "big.yaml";
  std::ofstream(big) << std::string(2000, 'x');
  CHECK_THROWS_WITH(readInputFile(big.string(), 1024),
                    big.string() + ": 2000 bytes, more than the 1024 this format allows");
  CHECK(readInputFile(big.string(), 2000).size() == 2000);
  CHECK_THROWS_WITH(readInputFile((dir / "none").string(), 10),
                    (dir / "none").string() + ": no such file");
}

TEST_CASE("a YAML file is one document without duplicate keys") {
  CHECK(loadYamlDocument("a: 1\nb: {c: 2}\n", "f.yaml")["b"]["c"].as<int>() == 2);
  CHECK_THROWS_WITH(loadYamlDocument("a: 1\nb: {c: 2, c: 3}\n", "f.yaml"),
                    "f.yaml:2:11: duplicate key 'c'");
  CHECK_THROWS_WITH(loadYamlDocument("a: 1\na: 2\n", "f.yaml"), "f.yaml:2:1: duplicate key 'a'");
  CHECK_THROWS_WITH(
      loadYamlDocument("a: 1\n---\na: 2\n", "f.yaml"),
      "f.yaml:2:1: a second YAML document ('---'): a file holds exactly one document");
  CHECK_THROWS_WITH(loadYamlDocument("a: [1\n", "f.yaml"), Catch::StartsWith("f.yaml:2:1: "));
  // yaml-cpp's LoadAll never returned on this one (found by fuzz_scenario_yaml).
  CHECK_THROWS_AS(loadYamlDocument(",\t", "f.yaml"), std::invalid_argument);
}

TEST_CASE("an output directory refuses another run's files unless forced, and stages its own") {
  const fs::path dir = outDir("output-dir");
  fs::create_directories(dir);
  std::ofstream(dir / "frame_000009.png") << "old";
  std::ofstream(dir / "notes.txt") << "mine";  // not a file the command writes: kept
  CHECK_THROWS_WITH(OutputDir(dir, "--out", kFrameFiles, false),
                    "--out " + dir.string() +
                        " already holds another run's files (frame_000009.png); choose another "
                        "directory, or give --force to replace them");
  CHECK(fs::exists(dir / "frame_000009.png"));
  {
    OutputDir out(dir, "--out", kFrameFiles, true);
    CHECK_FALSE(fs::exists(dir / "frame_000009.png"));  // --force clears that run's files
    std::ofstream(out.staging() / "frame_000000.png") << "new";
    CHECK_FALSE(fs::exists(dir / "frame_000000.png"));  // nothing in place before commit()
    out.commit();
  }
  CHECK(slurp(dir / "frame_000000.png") == "new");
  CHECK(slurp(dir / "notes.txt") == "mine");
  CHECK(ownFilesIn(dir, kFrameFiles) == std::vector<std::string>{"frame_000000.png"});
  {  // not committed (an error, a signal): the directory keeps what it had, no staging left
    OutputDir out(dir, "--out", {}, false);
    std::ofstream(out.staging() / "frame_000000.png") << "half";
  }
  CHECK(slurp(dir / "frame_000000.png") == "new");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);
}

TEST_CASE("an output file is created before the work and renamed into place") {
  const fs::path dir = outDir("output-file");
  fs::create_directories(dir);
  CHECK_THROWS_WITH(OutputFile((dir / "no" / "x.rec").string(), "--record"),
                    "--record " + (dir / "no" / "x.rec").string() + ": cannot create a file there");
  {
    OutputFile f((dir / "x.rec").string(), "--record");
    std::ofstream(f.temporary()) << "data";
    CHECK_FALSE(fs::exists(dir / "x.rec"));
    f.commit();
  }
  CHECK(slurp(dir / "x.rec") == "data");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

TEST_CASE("report folder names come from the file name and a sanitised name, unique per run") {
  std::vector<std::string> taken;
  CHECK(reportFolderName("scenarios/bt/penalty_for.yaml", "penalty for blue", taken) ==
        "penalty_for--penalty-for-blue");
  // A name that was a path stays one folder name: no separators, no "..".
  CHECK(reportFolderName("a/x.yaml", "../../escape", taken) == "x--escape");
  CHECK(reportFolderName("b/x.yaml", "/etc/passwd", taken) == "x--etc-passwd");
  CHECK(reportFolderName("c/x.yaml", "../../escape", taken) == "x--escape-2");
  CHECK(reportFolderName("d/y.yaml", "...", taken) == "y--unnamed");
  CHECK(reportFolderName("e/z.yaml", std::string(500, 'a'), taken).size() == 63);
}

namespace {

// A tournament directory whose manifest has `field` replaced by `value`.
std::string manifestWith(const std::string& name, const std::string& field,
                         const std::string& value) {
  const std::string dir = outDir(name);
  const TournamentSettings s = vsss::app::testing::smallTournament(2);
  writeTournament(dir, s, Shard{}, {}, std::nullopt);
  std::string text = slurp(fs::path(dir) / "tournament.json");
  const auto at = text.find("\"" + field + "\": ");
  REQUIRE(at != std::string::npos);
  const auto start = at + field.size() + 4, end = text.find_first_of(",\n", start);
  text.replace(start, end - start, value);
  std::ofstream(fs::path(dir) / "tournament.json", std::ios::binary) << text;
  return dir;
}

}  // namespace

TEST_CASE("a manifest's numbers are exact whole numbers in range, its keys given once") {
  // These once narrowed silently (4294967300 -> 4, 4.7 -> 4) or allocated gigabytes.
  CHECK_THROWS_WITH(readTournament(manifestWith("m-big", "games", "2147483647"), true),
                    Catch::Contains("'games' is 2147483647, not a whole number in 1..100000"));
  CHECK_THROWS_WITH(readTournament(manifestWith("m-wrap", "games", "4294967300"), true),
                    Catch::Contains("'games' is 4294967300, not a whole number in 1..100000"));
  CHECK_THROWS_WITH(readTournament(manifestWith("m-frac", "games", "4.7"), true),
                    Catch::Contains("'games' is 4.7, not a whole number in 1..100000"));
  CHECK_THROWS_WITH(readTournament(manifestWith("m-dur", "duration", "1e300"), true),
                    Catch::Contains("'duration' is 1e+300, not a number in (0, 1200] s"));
  CHECK_THROWS_WITH(readTournament(manifestWith("m-pol", "first", "\"../x\""), true),
                    Catch::Contains("'first' names an unknown policy '../x'"));
  CHECK_THROWS_WITH(readTournament(manifestWith("m-dup", "games", "2, \"games\": 3"), true),
                    Catch::Contains("duplicate key 'games'"));
  // The unchanged manifest reads (no games yet: an interrupted run that played none).
  CHECK(readTournament(manifestWith("m-ok", "games", "2"), true).games.empty());
  CHECK_THROWS_WITH(readTournament(manifestWith("m-partial", "games", "2")),
                    Catch::Contains("an interrupted run, 0 of 2 games"));
}
