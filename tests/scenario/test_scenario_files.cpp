#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "vsss/app/scenario.h"

using namespace vsss::app;

namespace {
std::string malformed(const std::string& name) {
  return "tests/scenario/malformed/" + name;
}

std::string errorOf(const std::string& file) {
  try {
    loadScenario(std::string(VSSS_SOURCE_DIR) + "/" + file);
  } catch (const ScenarioError& e) {
    // Report paths relative to the source tree, as ctest runs from there.
    std::string what = e.what();
    const std::string root = std::string(VSSS_SOURCE_DIR) + "/";
    if (what.rfind(root, 0) == 0) what = what.substr(root.size());
    return what;
  }
  return "no error";
}
}  // namespace

TEST_CASE("malformed scenario files are refused with the file, line, column and problem") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"unknown_key.yaml",
       ":6:1: unknown key 'colour' in a scenario (known: name, description, seed, time_limit, "
       "teams, "
       "sides, start, referee, vision, timeline, expect, physics)"},
      {"unknown_policy.yaml", ":5:20: unknown policy 'tikitaka' (bt, fsm, idle, chaser, scripted)"},
      {"unknown_role.yaml",
       ":8:43: unknown role 'Sweeper' (Goalkeeper, Striker, Assistant, Fullback, Wingback, "
       "PenaltyKicker, PenaltyDefender)"},
      {"wrong_type.yaml", ":2:13: time_limit (s) must be a number, not 'soon'"},
      {"outside_field.yaml", ":7:9: the ball at (0.000, 0.800) is outside the field"},
      {"overlapping_start.yaml",
       ":7:3: impossible start: blue robot 1 at (0.200, 0.200) overlaps blue robot 2 at (0.230, "
       "0.220)"},
      {"unknown_command.yaml",
       ":8:24: unknown referee command 'CORNER_KICK' (KICKOFF, PENALTY_KICK, GOAL_KICK, FREE_BALL, "
       "STOP, GAME_ON, HALT)"},
      {"penalty_without_team.yaml", ":8:14: PENALTY_KICK needs a team"},
      {"blackboard_on_fsm.yaml", ":8:26: only a bt team has a blackboard"},
      {"event_after_limit.yaml", ":7:9: the event is after the time_limit"},
      {"invariant_in_eventually.yaml", ":8:7: 'valid_roles' cannot be used in eventually"},
      {"bad_yaml.yaml", ":5:9: end of map flow not found"},
      {"missing_name.yaml", ":1:1: a scenario needs 'name'"},
      {"robot_out_of_range.yaml", ":8:39: robot must be a whole number from 0 to 2"},
      {"roles_for_idle.yaml", ":8:20: the blue team (idle) has no coach"},
      // The input contract (docs/INPUT.md): each of these was accepted, hung or made NaN physics.
      {"kick_too_fast.yaml", ":7:20: a kick's velocity (m/s) must be in [-10, 10] m/s"},
      {"ball_velocity_absurd.yaml", ":7:39: the ball's velocity (m/s) must be in [-10, 10] m/s"},
      {"heading_absurd.yaml", ":7:20: a heading must be in [-720, 720] degrees"},
      {"duplicate_key.yaml", ":6:1: duplicate key 'time_limit'"},
      {"two_documents.yaml",
       ":9:1: a second YAML document ('---'): a file holds exactly one document"},
      {"hex_number.yaml", ":2:13: time_limit (s) must be a number, not '0x10'"},
      {"infinite_number.yaml", ":7:16: position_sd must be a number, not '.inf'"},
      {"noise_absurd.yaml", ":7:16: position_sd must be in [0, 0.1] m"},
      {"tree_device.yaml", ":4:28: the tree file /dev/zero: not a regular file (a device)"},
      {"event_at_absurd.yaml", ":7:10: at (s) must be in [0, 1200] s"},
      // A typo is named as one, with the closest key (it once read "an expectation needs exactly
      // one condition").
      {"within_typo.yaml",
       ":8:20: unknown key 'witihn' in an expectation (did you mean 'within'?)"},
      // start.team_state: attacking or defending, for a coached team, agreeing with the roles.
      {"team_state_contradicts_roles.yaml",
       ":8:22: team state attacking contradicts the starting roles [Goalkeeper, Fullback, "
       "Wingback] (the defense group; set start.roles)"},
      {"team_state_typo.yaml",
       ":8:22: unknown team state 'atacking' (attacking, defending) (did you mean 'attacking'?)"},
      {"team_state_for_idle.yaml", ":7:16: a team state needs a bt or fsm team"},
      {"start_key_typo.yaml",
       ":7:3: unknown key 'bal' in start (did you mean 'ball'?) (known: ball, blue, yellow, "
       "roles, team_state)"},
  };
  for (const auto& [file, message] : cases) {
    INFO(file);
    CHECK(errorOf(malformed(file)) == malformed(file) + message);
  }
  CHECK(errorOf("tests/scenario/no_such_file.yaml") ==
        "tests/scenario/no_such_file.yaml: no such file (a scenario file)");
  // A device or FIFO is never read (it never ends): only regular files below 1 MiB.
  CHECK_THROWS_WITH(loadScenario("/dev/zero"),
                    "/dev/zero: not a regular file (a device) (a scenario file)");
}

TEST_CASE("every shipped scenario file parses, and there are at least 30 of them") {
  std::size_t count = 0;
  for (const auto& e :
       std::filesystem::recursive_directory_iterator(std::string(VSSS_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    ++count;
    const std::string rel = std::filesystem::relative(e.path(), VSSS_SOURCE_DIR).string();
    INFO(rel);
    CHECK(errorOf(rel) == "no error");
  }
  CHECK(count >= 30);
}

TEST_CASE("the CLI exits 2 for a malformed file and 1 for a failing scenario") {
  const std::string vsss = std::string(VSSS_BINARY_DIR) + "/app/vsss";
  const std::string cd = "cd " + std::string(VSSS_SOURCE_DIR) + " && ";
  const auto exitCode = [&](const std::string& args) {
    const int status = std::system((cd + vsss + " scenario " + args + " > /dev/null 2>&1").c_str());
    return WEXITSTATUS(status);
  };
  CHECK(exitCode(malformed("unknown_key.yaml")) == 2);
  CHECK(exitCode("tests/scenario/failing/idle_never_scores.yaml") == 1);
  CHECK(exitCode("scenarios/bt/kickoff_for.yaml") == 0);
  CHECK(exitCode("--bogus scenarios/bt/kickoff_for.yaml") == 2);
}

TEST_CASE("a run of several files ends with one line counting passes, failures and bad files") {
  const std::string vsss = std::string(VSSS_BINARY_DIR) + "/app/vsss";
  const std::string out = std::string(VSSS_BINARY_DIR) + "/scenario_summary.txt";
  const std::string failing = "tests/scenario/failing/idle_never_scores.yaml";
  const std::string bad = malformed("unknown_key.yaml");
  const int status = std::system(("cd " + std::string(VSSS_SOURCE_DIR) + " && " + vsss +
                                  " scenario scenarios/bt/kickoff_for.yaml " + failing + " " + bad +
                                  " > " + out + " 2> /dev/null")
                                     .c_str());
  CHECK(WEXITSTATUS(status) == 2);
  std::ifstream in(out);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  CHECK(last == "1 passed, 1 failed: " + failing + ", 1 bad file: " + bad);
}

TEST_CASE("a scenario runs with the seed given on the command line, and replays with it") {
  const std::string vsss = std::string(VSSS_BINARY_DIR) + "/app/vsss";
  const std::string cd = "cd " + std::string(VSSS_SOURCE_DIR) + " && ";
  const std::string out = std::string(VSSS_BINARY_DIR) + "/test-seed-override.txt";
  const int status = std::system(
      (cd + vsss + " scenario --seed 7 scenarios/bt/kickoff_for.yaml > " + out + " 2>&1").c_str());
  CHECK(WEXITSTATUS(status) == 0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("(scenarios/bt/kickoff_for.yaml), seed 7") != std::string::npos);

  const std::string frames = std::string(VSSS_BINARY_DIR) + "/test-seed-replay";
  const int replay = std::system((cd + vsss +
                                  " replay scenarios/bt/kickoff_for.yaml --seed 7 --from 0 --to "
                                  "0.05 --force --out " +
                                  frames + " > /dev/null 2>&1")
                                     .c_str());
  CHECK(WEXITSTATUS(replay) == 0);
  const int bad = std::system(
      (cd + vsss + " scenario --seed x scenarios/bt/kickoff_for.yaml > /dev/null 2>&1").c_str());
  CHECK(WEXITSTATUS(bad) == 2);
}
