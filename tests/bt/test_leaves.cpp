// Built-in leaves (strategy/bt/src/leaves.cpp).
#include "bt_test_helpers.h"

using namespace bt_test;

namespace {
enum class TeamState { attacking, defending };

Factory coachFactory() {
  Factory f;
  f.registerEnum<TeamState>(
      "TeamState", {{"attacking", TeamState::attacking}, {"defending", TeamState::defending}});
  return f;
}
}  // namespace

TEST_CASE("AlwaysSuccess and AlwaysFailure return their status") {
  Factory f;
  CHECK(f.createTreeFromText(wrap("<AlwaysSuccess/>")).tick() == Status::Success);
  Factory g;
  CHECK(g.createTreeFromText(wrap("<AlwaysFailure/>")).tick() == Status::Failure);
}

TEST_CASE("SetBlackboard converts its literal to the type of the entry it writes") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<SetBlackboard output_key=\"n\" value=\"7\"/>"));
  tree.blackboard().set("n", 1);
  CHECK(tree.tick() == Status::Success);
  CHECK(tree.blackboard().get<int>("n") == 7);
}

TEST_CASE("SetBlackboard refuses a literal into an enum entry, as BehaviorTree.CPP does") {
  Factory f = coachFactory();
  Tree tree = f.createTreeFromText(
      wrap("<SetBlackboard output_key=\"team_state\" value=\"defending\"/>"), "c.xml");
  tree.blackboard().set("team_state", TeamState::attacking);
  CHECK_THROWS_WITH(tree.tick(), Catch::StartsWith("c.xml:1: node 'SetBlackboard'") &&
                                     Catch::Contains("holds an enum (TeamState)") &&
                                     Catch::Contains("team_state := defending"));
  // The portable form: a Script.
  Factory g = coachFactory();
  Tree script = g.createTreeFromText(wrap("<Script code=\"team_state := defending\"/>"), "c.xml");
  script.blackboard().set("team_state", TeamState::attacking);
  CHECK(script.tick() == Status::Success);
  CHECK(script.blackboard().get<TeamState>("team_state") == TeamState::defending);
}

TEST_CASE("SetBlackboard refuses a literal into an entry a Script created") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<Sequence><Script code=\"flag := true\"/>"
                                        "<SetBlackboard output_key=\"flag\" value=\"false\"/>"
                                        "</Sequence>"),
                                   "s.xml");
  CHECK_THROWS_WITH(tree.tick(), Catch::Contains("which was created by a script"));
}

TEST_CASE("SetBlackboard writes a string into a new entry that typed reads convert") {
  Factory f;
  Tree tree =
      f.createTreeFromText(wrap("<Sequence><SetBlackboard output_key=\"n\" value=\"42\"/>"
                                "<ScriptCondition code=\"n == 42\"/></Sequence>"));
  CHECK(tree.tick() == Status::Success);
  CHECK(tree.blackboard().get<int>("n") == 42);
  CHECK(tree.blackboard().get<std::string>("n") == "42");
}

TEST_CASE("SetBlackboard copies another entry given as {key}") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<SetBlackboard output_key=\"{b}\" value=\"{a}\"/>"));
  tree.blackboard().set("a", 2.5);
  CHECK(tree.tick() == Status::Success);
  CHECK(tree.blackboard().get<double>("b") == 2.5);
}

TEST_CASE("SetBlackboard fails when the entry it copies has no value") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<SetBlackboard output_key=\"b\" value=\"{a}\"/>"));
  CHECK(tree.tick() == Status::Failure);
}

TEST_CASE("SetBlackboard reports a literal that does not fit the entry's type") {
  Factory f;
  Tree tree =
      f.createTreeFromText(wrap("<SetBlackboard output_key=\"n\" value=\"many\"/>"), "set.xml");
  tree.blackboard().set("n", 1);
  CHECK_THROWS_WITH(tree.tick(),
                    "set.xml:1: node 'SetBlackboard' (ID SetBlackboard): port "
                    "'value': blackboard entry 'n': cannot convert 'many' to int");
}

TEST_CASE("Script assigns blackboard entries and always succeeds") {
  Factory f = coachFactory();
  Tree tree = f.createTreeFromText(
      wrap("<Script code=\"count := 3; ratio := count / 2; state := defending; ok := !false\"/>"));
  CHECK(tree.tick() == Status::Success);
  CHECK(tree.blackboard().get<int>("count") == 3);
  CHECK(tree.blackboard().get<double>("ratio") == 1.5);
  CHECK(tree.blackboard().get<TeamState>("state") == TeamState::defending);
  CHECK(tree.blackboard().get<bool>("ok"));
}

TEST_CASE("ScriptCondition succeeds when its script is true") {
  Factory f = coachFactory();
  Tree tree = f.createTreeFromText(
      wrap("<ScriptCondition code=\"team_state == attacking &amp;&amp; goals &gt;= 2\"/>"));
  tree.blackboard().set("team_state", TeamState::attacking);
  tree.blackboard().set("goals", 2);
  CHECK(tree.tick() == Status::Success);
  tree.blackboard().set("goals", 1);
  CHECK(tree.tick() == Status::Failure);
  tree.blackboard().set("goals", 5);
  tree.blackboard().set("team_state", TeamState::defending);
  CHECK(tree.tick() == Status::Failure);
}

TEST_CASE("ScriptCondition reports a missing variable with the node and line") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<ScriptCondition code=\"ready\"/>"), "sc.xml");
  CHECK_THROWS_WITH(tree.tick(),
                    "sc.xml:1: node 'ScriptCondition' (ID ScriptCondition): "
                    "script 'ready': unknown variable or enum value 'ready'");
}

TEST_CASE("A script syntax error is reported at load time with its column") {
  Factory f;
  CHECK_THROWS_WITH(f.createTreeFromText(wrap("<Script code=\"x := (1 + \"/>"), "s.xml"),
                    "s.xml:1: node 'Script' (ID Script): port 'code': cannot parse script "
                    "'x := (1 + ': column 11: expected an expression at the end of the script");
}

TEST_CASE("Sleep runs for msec of simulated time") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<Sleep msec=\"20\"/>"));
  CHECK(tree.tick(10) == Status::Running);
  CHECK(tree.tick(10) == Status::Running);
  CHECK(tree.tick(10) == Status::Success);
}
