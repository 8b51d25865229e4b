// Policy specs: bt:TREE.xml and fsm:transitions=N, what they stand for, and registrations.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "vsss/app/cli.h"
#include "vsss/app/policies.h"
#include "vsss/sim/hash.h"
#include "vsss/strategy/coached_team.h"
#include "vsss/strategy/fsm_coach.h"

using namespace vsss;
using namespace vsss::app;

namespace {
std::string source(const std::string& path) {
  return std::string(VSSS_SOURCE_DIR) + "/" + path;
}
std::string fnv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  sim::Fnv1a h;
  h.str(text);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.value()));
  return hex;
}
const strategy::FsmCoach& fsmOf(const sim::TeamPolicy& p) {
  return dynamic_cast<const strategy::FsmCoach&>(
      dynamic_cast<const strategy::CoachedTeam&>(p).coach());
}
}  // namespace

TEST_CASE("a bt spec names its tree file and the hash of its bytes") {
  const std::string tree = source("strategy/trees/ablations/no_reactive.xml");
  const PolicyInfo info = describePolicy("bt:" + tree);
  CHECK(info.name == "bt");
  CHECK(info.tree == tree);
  CHECK(info.tree_hash == fnv(tree));
  CHECK(info.coached);
  // The built-in tree is the file strategy/trees/coach.xml, embedded.
  const PolicyInfo paper = describePolicy("bt");
  CHECK(paper.tree == "strategy/trees/coach.xml");
  CHECK(paper.tree_hash == fnv(source("strategy/trees/coach.xml")));
  CHECK(paper.tree_hash != info.tree_hash);
  CHECK(describePolicy("fsm").tree.empty());
}

TEST_CASE("every ablation tree loads") {
  for (const char* name : {"no_reactive", "running_modes", "running_modes_no_reactive",
                           "defense_gw_first", "swaps_before_modes"}) {
    INFO(name);
    CHECK_NOTHROW(
        makePolicy("bt:" + source(std::string("strategy/trees/ablations/") + name + ".xml")));
  }
}

TEST_CASE("bad specs are usage errors that name the spec") {
  auto message = [](const std::string& spec) {
    try {
      makePolicy(spec);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message("tikitaka") == "unknown policy 'tikitaka' (known: bt, fsm, idle, chaser)");
  CHECK(message("bt:") == "policy 'bt:': bt: needs a tree file after the colon");
  CHECK(message("bt:no/such.xml") ==
        "policy 'bt:no/such.xml': the tree file no/such.xml: no such file");
  CHECK(message("fsm:transitions=0") ==
        "policy 'fsm:transitions=0': transitions must be a whole number from 1 to 64, not '0'");
  CHECK(message("fsm:transitions=2x") ==
        "policy 'fsm:transitions=2x': transitions must be a whole number from 1 to 64, not '2x'");
  CHECK(message("fsm:speed=3") ==
        "policy 'fsm:speed=3': unknown FSM option 'speed' (known: transitions=N)");
  CHECK(message("idle:3") == "policy 'idle' has no variants, got 'idle:3'");
  // A tree that does not parse is the loader's error, with its file and line.
  CHECK_THROWS_AS(makePolicy("bt:" + source("tests/bt/data/errors/malformed.xml")),
                  std::invalid_argument);
}

TEST_CASE("fsm:transitions=N lets the FSM pass through a swap state within one tick") {
  auto one = makePolicy("fsm");
  auto three = makePolicy("fsm:transitions=3");
  CHECK(fsmOf(*one).options().transitions_per_tick == 1);
  CHECK(fsmOf(*three).options().transitions_per_tick == 3);
  sim::FieldModel field;
  sim::RobotModel robot;
  sim::Observation o;
  o.field = &field;
  o.robot = &robot;
  o.playing = true;
  o.dt = 1.0 / 60;
  o.time = 5.0;
  o.own[0].pose.position = {-0.70, 0.0};
  o.own[1].pose.position = {-0.30, -0.40};  // the Striker, far from the ball
  o.own[2].pose.position = {0.15, 0.30};    // the Assistant, right behind it
  o.ball.position = {0.25, 0.30};
  o.referee.foul = sim::Foul::GameOn;
  for (auto* p : {one.get(), three.get()}) {
    auto& team = dynamic_cast<strategy::CoachedTeam&>(*p);
    team.coach().forceRoles(
        {strategy::Role::Goalkeeper, strategy::Role::Striker, strategy::Role::Assistant}, true);
    team.onReferee(o.referee, o);
    team.tick(o);
  }
  // Both swapped; the paper's FSM stays in the swap state for this tick, the relaxed one is
  // back in Attack.
  for (auto* p : {one.get(), three.get()}) {
    CHECK(dynamic_cast<strategy::CoachedTeam&>(*p).coach().roles()[2] == strategy::Role::Striker);
  }
  CHECK(fsmOf(*one).activePath() == "SwapStrikerAssistant");
  CHECK(fsmOf(*three).activePath() == "Attack");
}

TEST_CASE("policy lists and registered policies") {
  CHECK(splitPolicyList("bt,bt:a.xml,fsm:transitions=2", "--blue") ==
        std::vector<std::string>{"bt", "bt:a.xml", "fsm:transitions=2"});
  CHECK_THROWS_AS(splitPolicyList("bt,,fsm", "--blue"), UsageError);
  registerPolicy(
      "still", [](const std::string&) { return makePolicy("idle"); }, false);
  CHECK(policyNames().back() == "still");
  CHECK(makePolicy("still")->name() == "idle");
  CHECK_FALSE(isCoachedPolicy("still"));
  CHECK_THROWS_AS(registerPolicy("still", {}, false), std::invalid_argument);
  CHECK_THROWS_AS(registerPolicy("bt", {}, false), std::invalid_argument);
  clearPolicyRegistrations();
  CHECK_THROWS_AS(makePolicy("still"), UsageError);
}
