// docs/EXTENDING.md, done exactly as it says: a new role change (the Assistant joins the Striker
// when the ball is deep in their third) added to both coaches from outside strategy/. The BT
// takes one node class and one line in a copy of the tree; the FSM a test-only variant with one
// state and three transitions.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "vsss/app/policies.h"
#include "vsss/app/scenario.h"
#include "vsss/app/scenario_runner.h"
#include "vsss/bt/bt.h"
#include "vsss/strategy/bt_coach.h"
#include "vsss/strategy/coach_state.h"
#include "vsss/strategy/coached_team.h"
#include "vsss/strategy/fsm_coach.h"

using namespace vsss;
using strategy::CoachState;
using strategy::Role;

namespace {

// --- Step 1 (docs/EXTENDING.md): the condition and the transition function, shared by both
// coaches as the paper's are.
constexpr double kPressX = 0.45;    // m, own frame: the ball this deep calls a second Striker
constexpr double kReleaseX = 0.30;  // m: back behind this, the farther Striker assists again

bool shouldPress(const sim::Observation& o, const CoachState& s) {
  return s.playing && strategy::countOf(s.roles, Role::Assistant) == 1 &&
         strategy::countOf(s.roles, Role::Striker) == 1 && o.ball.position.x > kPressX;
}

bool shouldRelease(const sim::Observation& o, const CoachState& s) {
  return s.playing && strategy::countOf(s.roles, Role::Striker) == 2 &&
         o.ball.position.x < kReleaseX;
}

void press(CoachState& s) {
  strategy::RoleAssignment next = s.roles;
  for (auto& r : next) {
    if (r == Role::Assistant) r = Role::Striker;
  }
  strategy::setRoles(s, next);
}

// --- Step 2, BT: one node class. SUCCESS when it changed the roles, FAILURE otherwise, like the
// paper's swaps, so the Attack Swapper's fallback moves on.
class PressWithTwoStrikers : public bt::ActionNode {
 public:
  PressWithTwoStrikers(const std::string& name, const bt::NodeConfig& config,
                       strategy::BtCoach* coach)
      : ActionNode(name, config), coach_(coach), kickoff_mode_(input<bool>("kickoff_mode")) {}
  static bt::PortsList providedPorts() {
    return {bt::InputPort<bool>("kickoff_mode", "the kickoff's two-strikers mode is on")};
  }

 protected:
  bt::Status tick() override {
    CoachState& s = coach_->mutableState();
    const sim::Observation& o = coach_->observation();
    if (shouldPress(o, s)) {
      press(s);
      return bt::Status::Success;
    }
    if (!kickoff_mode_.get() && shouldRelease(o, s)) {
      return strategy::leaveTwoStrikers(s, o) ? bt::Status::Success : bt::Status::Failure;
    }
    return bt::Status::Failure;
  }

 private:
  strategy::BtCoach* coach_;
  bt::Input<bool> kickoff_mode_;
};

void registerPressNode() {
  app::registerBtNodes([](bt::Factory& f, strategy::BtCoach& coach) {
    f.registerNodeType<PressWithTwoStrikers>("PressWithTwoStrikers", &coach);
  });
}

// --- Step 2, FSM: a test-only variant of the paper's machine.
strategy::FsmCoach::Machine pressMachine() {
  using strategy::FsmCoach;
  using strategy::FsmState;
  FsmCoach::Machine m = FsmCoach::paperMachine();
  const int attack = static_cast<int>(FsmState::Attack);
  const int defense = static_cast<int>(FsmState::Defense);
  const int pressing = m.addState("TwoStrikersPress", true);
  // Attack's transitions are tried in order; the new one goes after "attack ends" so that going
  // to defense keeps its priority.
  auto at = m.transitions.begin();
  while (!(at->from == attack && at->name == "attack ends")) ++at;
  m.transitions.insert(
      at + 1,
      {attack, pressing,
       [](const FsmCoach& c, const sim::Observation& o) { return shouldPress(o, c.state()); },
       [](FsmCoach& c, const sim::Observation&) { press(c.mutableState()); }, "press"});
  // The new state must repeat the exit every attack state has ...
  m.transitions.push_back({pressing, defense,
                           [](const FsmCoach& c, const sim::Observation& o) {
                             return !c.predicates().shouldContinueAttacking(o, c.state());
                           },
                           [](FsmCoach& c, const sim::Observation& o) {
                             strategy::toDefenseRoles(c.mutableState(), o);
                           },
                           "attack ends"});
  // ... and has its own way back.
  m.transitions.push_back(
      {pressing, attack,
       [](const FsmCoach& c, const sim::Observation& o) { return shouldRelease(o, c.state()); },
       [](FsmCoach& c, const sim::Observation& o) {
         strategy::leaveTwoStrikers(c.mutableState(), o);
       },
       "release"});
  return m;
}

void registerPressFsm() {
  app::registerPolicy(
      "fsm_press",
      [](const std::string&) -> std::unique_ptr<sim::TeamPolicy> {
        return std::make_unique<strategy::CoachedTeam>(std::make_unique<strategy::FsmCoach>(
            strategy::PredicateParams{}, strategy::FsmOptions{}, pressMachine()));
      },
      true);
}

std::string source(const std::string& path) {
  return std::string(VSSS_SOURCE_DIR) + "/" + path;
}

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string failures(const app::ScenarioResult& r) {
  std::string out;
  for (const auto& e : r.expectations) {
    if (e.outcome != app::ExpectationResult::Outcome::Passed) {
      out += std::string(app::toString(e.outcome)) + " " + e.description + ": " + e.detail + "\n";
    }
  }
  return out;
}

// Registrations last for the test case only.
struct Registered {
  Registered() {
    registerPressNode();
    registerPressFsm();
  }
  ~Registered() { app::clearPolicyRegistrations(); }
};

}  // namespace

TEST_CASE("the tree copy is the paper's tree plus exactly one line") {
  const auto paper = lines(source("strategy/trees/coach.xml"));
  const auto copy = lines(source("tests/app/extending/press_coach.xml"));
  REQUIRE(copy.size() == paper.size() + 1);
  std::size_t added = 0;
  while (added < paper.size() && paper[added] == copy[added]) ++added;
  CHECK(copy[added].find("<PressWithTwoStrikers") != std::string::npos);
  for (std::size_t i = added; i < paper.size(); ++i) CHECK(copy[i + 1] == paper[i]);
}

TEST_CASE("the BT coach takes the new role change from one node class and one line") {
  const Registered registered;
  const app::ScenarioResult r =
      app::runScenario(app::loadScenario(source("tests/app/extending/press_bt.yaml")));
  INFO(failures(r));
  CHECK(r.passed);

  // Without the line the paper's tree never makes the change: the scenario fails.
  app::Scenario paper = app::loadScenario(source("tests/app/extending/press_bt.yaml"));
  paper.teams[0].tree.clear();
  CHECK_FALSE(app::runScenario(paper).passed);
}

TEST_CASE("the FSM variant takes the new role change from one state and three transitions") {
  const Registered registered;
  const auto variant = pressMachine();
  const auto paper = strategy::FsmCoach::paperMachine();
  CHECK(variant.states.size() == paper.states.size() + 1);
  CHECK(variant.transitions.size() == paper.transitions.size() + 3);

  const app::ScenarioResult r =
      app::runScenario(app::loadScenario(source("tests/app/extending/press_fsm.yaml")));
  INFO(failures(r));
  CHECK(r.passed);

  app::Scenario plain = app::loadScenario(source("tests/app/extending/press_fsm.yaml"));
  plain.teams[0].policy = "fsm";
  CHECK_FALSE(app::runScenario(plain).passed);
}

TEST_CASE("the new role change goes back when the ball leaves their third, in both coaches") {
  const Registered registered;
  for (const std::string& spec :
       {"bt:" + source("tests/app/extending/press_coach.xml"), std::string("fsm_press")}) {
    INFO(spec);
    auto policy = app::makePolicy(spec);
    auto& team = dynamic_cast<strategy::CoachedTeam&>(*policy);
    team.coach().forceRoles({Role::Goalkeeper, Role::Striker, Role::Assistant}, true);
    sim::FieldModel field;
    sim::RobotModel robot;
    sim::Observation o;
    o.field = &field;
    o.robot = &robot;
    o.playing = true;
    o.dt = 1.0 / 60;
    o.own[0].pose.position = {-0.70, 0.0};
    o.own[1].pose.position = {0.40, -0.10};
    o.own[2].pose.position = {0.10, 0.30};
    o.referee.foul = sim::Foul::GameOn;
    team.onReferee(o.referee, o);
    o.ball.position = {0.60, 0.20};
    for (int i = 0; i < 3; ++i) {
      o.time += o.dt;
      team.tick(o);
    }
    CHECK(strategy::countOf(team.coach().roles(), Role::Striker) == 2);
    CHECK(team.coach().teamState() == "attacking");
    o.ball.position = {0.20, 0.20};  // still attacking (x >= -0.15 m), out of their third
    for (int i = 0; i < 3; ++i) {
      o.time += o.dt;
      team.tick(o);
    }
    CHECK(strategy::countOf(team.coach().roles(), Role::Striker) == 1);
    CHECK(strategy::countOf(team.coach().roles(), Role::Assistant) == 1);
    CHECK(team.coach().roles()[0] == Role::Goalkeeper);
  }
}
