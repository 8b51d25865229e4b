#include <catch2/catch.hpp>

#include <fstream>
#include <memory>

#include "strategy_fixtures.h"
#include "vsss/strategy/bt_coach.h"
#include "vsss/strategy/fsm_coach.h"
#include "vsss/strategy/roles_spec.h"

using namespace vsss;
using namespace vsss::strategy;
using namespace vsss::strategy::testing;
using sim::Foul;
using sim::Quadrant;
using sim::Whose;
using R = Role;

namespace {

// Both coaches, fresh, for the same checks.
std::vector<std::unique_ptr<Coach>> bothCoaches() {
  std::vector<std::unique_ptr<Coach>> v;
  v.push_back(std::make_unique<BtCoach>());
  v.push_back(std::make_unique<FsmCoach>());
  return v;
}

struct Start {
  sim::RefereeView command;
  RoleAssignment roles;
  const char* team_state;
};

// Robot 0 by our goal, robot 1 nearest the ball spot, robot 2 elsewhere.
const sim::Observation kLineup =
    observation({0.0, 0.0}, {{{-0.70, 0.0}, {-0.15, 0.0}, {-0.40, 0.2}}});

// Starts the coach from `command` and plays on until GAME_ON.
void restart(Coach& coach, const sim::RefereeView& command, const sim::Observation& obs) {
  sim::Observation stopped = obs;
  stopped.playing = false;
  coach.onReferee(command, stopped);
  coach.onReferee(testing::command(Foul::Stop), stopped);
  coach.onReferee(testing::command(Foul::GameOn), obs);
}

}  // namespace

TEST_CASE("each coach sets the starting roles of every referee restart") {
  const std::vector<Start> starts = {
      {command(Foul::Kickoff, Whose::Us), {R::Goalkeeper, R::Striker, R::Striker}, "attacking"},
      {command(Foul::Kickoff, Whose::Them), {R::Goalkeeper, R::Wingback, R::Fullback}, "defending"},
      {command(Foul::PenaltyKick, Whose::Us),
       {R::Goalkeeper, R::PenaltyKicker, R::Assistant},
       "attacking"},
      {command(Foul::PenaltyKick, Whose::Them),
       {R::PenaltyDefender, R::Wingback, R::Fullback},
       "defending"},
      {command(Foul::GoalKick, Whose::Us), {R::Goalkeeper, R::Wingback, R::Fullback}, "defending"},
      {command(Foul::GoalKick, Whose::Them),
       {R::Goalkeeper, R::Striker, R::Assistant},
       "attacking"},
      {command(Foul::FreeBall, Whose::Nobody, Quadrant::Q1),
       {R::Goalkeeper, R::Striker, R::Assistant},
       "attacking"},
      {command(Foul::FreeBall, Whose::Nobody, Quadrant::Q4),
       {R::Goalkeeper, R::Striker, R::Assistant},
       "attacking"},
      {command(Foul::FreeBall, Whose::Nobody, Quadrant::Q2),
       {R::Goalkeeper, R::Wingback, R::Fullback},
       "defending"},
      {command(Foul::FreeBall, Whose::Nobody, Quadrant::Q3),
       {R::Goalkeeper, R::Wingback, R::Fullback},
       "defending"},
  };
  for (const Start& s : starts) {
    for (auto& coach : bothCoaches()) {
      INFO(coach->name() << " after " << sim::toString(s.command.foul) << " quadrant "
                         << sim::toString(s.command.quadrant));
      sim::Observation stopped = kLineup;
      stopped.playing = false;
      coach->onReferee(s.command, stopped);
      CHECK(describe(coach->roles()) == describe(s.roles));
      CHECK(coach->teamState() == s.team_state);
      CHECK_FALSE(RolesSpec::builtin().checkAssignment(coach->roles()));
      // STOP, GAME_ON and HALT keep the roles.
      coach->onReferee(command(Foul::Stop), stopped);
      coach->onReferee(command(Foul::GameOn), kLineup);
      coach->onReferee(command(Foul::Halt), stopped);
      CHECK(describe(coach->roles()) == describe(s.roles));
    }
  }
}

TEST_CASE("two-strikers mode ends after our kickoff and the farther striker assists") {
  for (auto& coach : bothCoaches()) {
    INFO(coach->name());
    restart(*coach, command(Foul::Kickoff, Whose::Us), kLineup);
    coach->update(kLineup);  // just after GAME_ON: still two strikers
    CHECK(countOf(coach->roles(), R::Striker) == 2);
    sim::Observation later = kLineup;
    later.time += 1.6;  // past the mode's 1.5 s
    coach->update(later);
    CHECK(describe(coach->roles()) == describe({R::Goalkeeper, R::Striker, R::Assistant}));
  }
}

TEST_CASE("after a penalty the kicker becomes the striker and the defender the goalkeeper") {
  for (auto& coach : bothCoaches()) {
    INFO(coach->name());
    sim::Observation at_mark =
        observation({0.375, 0.0}, {{{-0.65, 0.0}, {0.30, 0.0}, {-0.10, -0.4}}});
    restart(*coach, command(Foul::PenaltyKick, Whose::Us), at_mark);
    coach->update(at_mark);
    CHECK(robotWith(coach->roles(), R::PenaltyKicker) == 1);
    sim::Observation kicked = at_mark;
    kicked.ball.position = {0.60, 0.05};  // the ball has left the mark
    coach->update(kicked);
    CHECK(describe(coach->roles()) == describe({R::Goalkeeper, R::Striker, R::Assistant}));
  }
  for (auto& coach : bothCoaches()) {
    INFO(coach->name());
    sim::Observation at_mark =
        observation({-0.375, 0.0}, {{{-0.71, 0.0}, {0.10, 0.25}, {0.10, -0.4}}});
    restart(*coach, command(Foul::PenaltyKick, Whose::Them), at_mark);
    CHECK(robotWith(coach->roles(), R::PenaltyDefender) == 0);
    sim::Observation later = at_mark;
    later.time += 1.1;  // past the mode's 1.0 s
    coach->update(later);
    CHECK(coach->roles()[0] == R::Goalkeeper);
  }
}

TEST_CASE("attack turns to defense and back as the ball crosses the hysteresis band") {
  for (auto& coach : bothCoaches()) {
    INFO(coach->name());
    // Placed so that no Striker/Assistant or Fullback/Wingback swap is called for on the way.
    sim::Observation o = observation({0.3, 0.0}, {{{-0.70, 0.0}, {-0.1, 0.0}, {-0.4, 0.3}}});
    restart(*coach, command(Foul::GoalKick, Whose::Them), o);
    REQUIRE(coach->teamState() == "attacking");
    o.ball.position.x = -0.10;  // inside the band: keep attacking
    coach->update(o);
    CHECK(coach->teamState() == "attacking");
    o.ball.position.x = -0.20;  // behind -0.15: defend
    coach->update(o);
    CHECK(coach->teamState() == "defending");
    CHECK(describe(coach->roles()) == describe({R::Goalkeeper, R::Wingback, R::Fullback}));
    o.time += 0.2;
    o.ball.position.x = 0.15;  // struck back beyond 0.10 within the 0.3 s dwell: keep defending
    coach->update(o);
    CHECK(coach->teamState() == "defending");
    o.time += 0.2;
    o.ball.position.x = 0.05;  // after the dwell, inside the band: keep defending
    coach->update(o);
    CHECK(coach->teamState() == "defending");
    o.ball.position.x = 0.15;  // beyond 0.10: attack, the Wingback becomes the Striker
    coach->update(o);
    CHECK(coach->teamState() == "attacking");
    CHECK(describe(coach->roles()) == describe({R::Goalkeeper, R::Striker, R::Assistant}));
  }
}

TEST_CASE("each swap fires in its situation, not in its negation, and not again within its dwell") {
  struct Case {
    const char* name;
    sim::RefereeView start;
    sim::Observation before;   // the roles are set from here
    sim::Observation swap;     // the situation that calls for the swap
    sim::Observation no_swap;  // its negation
    RoleAssignment expect;
  };
  // Attack: robot 1 starts as Striker (nearest the ball), robot 2 as Assistant.
  const sim::Observation attack_start =
      observation({0.30, 0.0}, {{{-0.70, 0.0}, {0.20, 0.0}, {0.0, 0.30}}});
  sim::Observation sa_swap = attack_start;
  sa_swap.ball.position = {0.30, 0.45};  // the assistant is far better placed now
  sim::Observation sa_keep = attack_start;
  sa_keep.ball.position = {0.30, 0.05};
  // Defense: robot 1 starts as Wingback (nearest the ball), robot 2 as Fullback.
  const sim::Observation defense_start =
      observation({-0.30, 0.0}, {{{-0.70, 0.0}, {-0.20, 0.0}, {-0.45, -0.30}}});
  sim::Observation fw_swap = defense_start;
  fw_swap.ball.position = {-0.35, -0.35};
  sim::Observation fw_keep = defense_start;
  fw_keep.ball.position = {-0.25, 0.0};
  sim::Observation gw_swap = defense_start;
  gw_swap.own[0].pose.position = {-0.20, 0.40};  // the keeper was pulled out of its goal
  gw_swap.own[1].pose.position = {-0.60, 0.05};  // the wingback is by the goal
  gw_swap.ball.position = {-0.05, 0.45};
  sim::Observation gw_keep = gw_swap;
  gw_keep.own[0].pose.position = {-0.62, 0.10};

  const std::vector<Case> cases = {
      {"Striker/Assistant",
       command(Foul::GoalKick, Whose::Them),
       attack_start,
       sa_swap,
       sa_keep,
       {R::Goalkeeper, R::Assistant, R::Striker}},
      {"Fullback/Wingback",
       command(Foul::GoalKick, Whose::Us),
       defense_start,
       fw_swap,
       fw_keep,
       {R::Goalkeeper, R::Fullback, R::Wingback}},
      {"Goalkeeper/Wingback",
       command(Foul::GoalKick, Whose::Us),
       defense_start,
       gw_swap,
       gw_keep,
       {R::Wingback, R::Goalkeeper, R::Fullback}},
  };
  for (const Case& k : cases) {
    for (auto& coach : bothCoaches()) {
      INFO(coach->name() << ": " << k.name);
      restart(*coach, k.start, k.before);
      const RoleAssignment start = coach->roles();
      coach->update(k.no_swap);
      CHECK(describe(coach->roles()) == describe(start));
      coach->update(k.swap);
      CHECK(describe(coach->roles()) == describe(k.expect));
      CHECK_FALSE(RolesSpec::builtin().checkChange(start, coach->roles()));
      // The two robots trade places at once: the swap is called for again, but not inside its
      // 0.5 s dwell; after it, it fires.
      std::vector<int> swapped;
      for (int i = 0; i < 3; ++i) {
        if (start[i] != k.expect[i]) swapped.push_back(i);
      }
      REQUIRE(swapped.size() == 2);
      sim::Observation back = k.swap;
      std::swap(back.own[swapped[0]].pose, back.own[swapped[1]].pose);
      for (double t = 1.0 / 60; t < 0.49; t += 1.0 / 60) {
        back.time = k.swap.time + t;
        coach->update(back);
        REQUIRE(describe(coach->roles()) == describe(k.expect));
      }
      back.time = k.swap.time + 0.51;
      coach->update(back);
      CHECK(describe(coach->roles()) == describe(start));
    }
  }
}

TEST_CASE("the BT coach records its tree's transitions as notes when asked") {
  BtCoach coach;
  coach.keepNotes(true);
  restart(coach, command(Foul::Kickoff, Whose::Us), kLineup);
  std::vector<std::string> notes;
  coach.takeNotes(notes);
  REQUIRE_FALSE(notes.empty());
  bool saw_kickoff = false;
  for (const auto& n : notes)
    saw_kickoff = saw_kickoff || n.find("OurKickoff") != std::string::npos;
  CHECK(saw_kickoff);
  CHECK(coach.activePath().find("Coach") == 0);
}

TEST_CASE("the coach tree loads in a plain factory with the coach's node models") {
  bt::Factory factory;
  BtCoach::registerNodes(factory, nullptr);
  factory.registerBehaviorTreeFromFile(std::string(VSSS_SOURCE_DIR) + "/strategy/trees/coach.xml");
  const bt::Tree tree = factory.createMainTree();
  CHECK(tree.id() == "Coach");
  CHECK(factory.registeredBehaviorTrees().size() == 5);
  CHECK(tree.findNode("SwapGoalkeeperAndWingback") != nullptr);
}

TEST_CASE("a BT coach loads another tree file, and a bad one is refused with its file and line") {
  const std::string good = std::string(VSSS_SOURCE_DIR) + "/strategy/trees/coach.xml";
  BtCoach coach(PredicateParams{}, good);
  CHECK(coach.tree().id() == "Coach");
  const std::string bad = std::string(VSSS_BINARY_DIR) + "/bad_coach.xml";
  {
    std::ofstream out(bad);
    out << "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Coach\">\n    <Dribble/>\n"
           "  </BehaviorTree>\n</root>\n";
  }
  try {
    BtCoach broken(PredicateParams{}, bad);
    FAIL("no error");
  } catch (const bt::TreeError& e) {
    const std::string what = e.what();
    CHECK(what.find("bad_coach.xml:3") != std::string::npos);
    CHECK(what.find("unknown node ID 'Dribble'") != std::string::npos);
  }
}
