// The order in which Box2D solves the teams' bodies (docs/SIM.md#solver-order): it alternates at
// every restart, and recreating the bodies leaves the state untouched.
#include <catch2/catch.hpp>

#include <memory>

#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/hash.h"
#include "vsss/sim/match.h"
#include "vsss/sim/random.h"
#include "vsss/sim/world.h"
#include "world_fixtures.h"

using namespace vsss::sim;
using namespace vsss::sim::testing;

namespace {

// Random wheel speeds for every robot, redrawn every 20 ticks: pushing contests in a crowd.
void scramble(World& w, Rng& rng, int ticks) {
  Commands c{};
  for (int k = 0; k < ticks; ++k) {
    if (k % 20 == 0) {
      for (auto& team : c) {
        for (auto& wheel : team) wheel = {rng.uniform(-50.0, 50.0), rng.uniform(-50.0, 50.0)};
      }
    }
    w.step(c);
  }
}

Placement ballOnly() {
  Placement p;
  p.ball = BallState{{0.1, 0.1}, {0.0, 0.0}};
  return p;
}

SimConfig withOrder(int order) {
  SimConfig c;
  c.body_order = order;
  return c;
}

}  // namespace

TEST_CASE(
    "every placement of all six robots hands the first place in the solver to the other team") {
  World w;
  CHECK(w.solvedFirst() == Team::Blue);
  w.place(kickoffLineup(w.field()));
  CHECK(w.solvedFirst() == Team::Yellow);
  w.place(ballOnly());  // not a restart: the order stays
  CHECK(w.solvedFirst() == Team::Yellow);
  Placement five = kickoffLineup(w.field());
  five.robot(Team::Blue, 2).reset();
  w.place(five);
  CHECK(w.solvedFirst() == Team::Yellow);
  w.place(kickoffLineup(w.field(), Team::Yellow));
  CHECK(w.solvedFirst() == Team::Blue);
}

TEST_CASE("body_order 1 and 2 keep one team first whatever is placed") {
  for (const auto& [order, team] : {std::pair{1, Team::Blue}, std::pair{2, Team::Yellow}}) {
    World w(withOrder(order));
    for (int k = 0; k < 3; ++k) {
      w.place(kickoffLineup(w.field()));
      CHECK(w.solvedFirst() == team);
    }
  }
}

TEST_CASE("recreating the bodies in the other order keeps every body's state bit for bit") {
  World w;
  Rng rng(3);
  w.place(kickoffLineup(w.field()));
  scramble(w, rng, 200);  // robots moving, turning and touching
  const WorldState before = w.state();
  bool moving = false;
  for (const auto& team : before.robots) {
    for (const auto& r : team) moving = moving || r.velocity.x != 0.0 || r.angular_velocity != 0.0;
  }
  REQUIRE(moving);
  w.solveFirst(other(w.solvedFirst()));
  CHECK(w.state() == before);
  CHECK(hashState(w.state()) == hashState(before));
  w.solveFirst(other(w.solvedFirst()));
  CHECK(w.state() == before);
}

TEST_CASE("the solver order decides pushing contests, so alternating it changes the game") {
  // Two robots driven into each other, slightly off centre, from the same state: with either
  // team first the contest ends elsewhere, and each order is repeatable.
  auto push = [](Team first) {
    World w(withOrder(first == Team::Blue ? 1 : 2));
    Placement p = parkedLineup();
    p.robot(Team::Blue, 1) = Pose{{-0.06, 0.01}, 0.0};
    p.robot(Team::Yellow, 1) = Pose{{0.06, -0.01}, kPi};
    w.place(p);
    Commands c{};
    c[index(Team::Blue)][1] = {50.0, 45.0};
    c[index(Team::Yellow)][1] = {50.0, 45.0};
    run(w, c, 2.0);
    return w.state();
  };
  const WorldState blue_first = push(Team::Blue), yellow_first = push(Team::Yellow);
  CHECK(hashState(blue_first) != hashState(yellow_first));
  CHECK(hashState(push(Team::Blue)) == hashState(blue_first));
}

TEST_CASE("in a game each team is solved first for part of the play, the same in every run") {
  auto firstTicks = [] {
    MatchConfig config;
    config.seed = 5;
    config.referee.half_duration = 60.0;
    Match m(config, std::make_unique<ChaserPolicy>(), std::make_unique<ChaserPolicy>());
    std::array<int, kTeams> ticks{};
    while (!m.finished()) {
      m.step();
      ++ticks[index(m.world().solvedFirst())];
    }
    return ticks;
  };
  const auto a = firstTicks();
  CHECK(a[0] > 0);
  CHECK(a[1] > 0);
  CHECK(firstTicks() == a);
}
