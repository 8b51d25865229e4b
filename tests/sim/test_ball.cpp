#include <catch2/catch.hpp>

#include <cmath>

#include "vsss/sim/world.h"
#include "world_fixtures.h"

using namespace vsss::sim;
using namespace vsss::sim::testing;

namespace {

World worldWithBall(Vec2 position, Vec2 velocity) {
  World w;
  Placement p = parkedLineup();
  p.ball = BallState{position, velocity};
  w.place(p);
  return w;
}

}  // namespace

TEST_CASE("a ball placed without spin loses 2/7 of its speed spinning up, then rolls on") {
  World w = worldWithBall({-0.7, 0.0}, {1.0, 0.0});
  const BallModel& b = w.config().ball;
  run(w, Commands{}, 0.1);
  // FIRASim: 0.707 m/s at 0.1 s (5/7 of 1.0 less the rolling loss).
  CHECK(w.state().ball.velocity.x == Approx(0.707).epsilon(0.02));
  const double v1 = w.state().ball.velocity.x;
  run(w, Commands{}, 1.0);
  CHECK(v1 - w.state().ball.velocity.x == Approx(b.rolling_deceleration).epsilon(0.02));
}

TEST_CASE("a rolling ball stops after the distance and time its constant deceleration gives") {
  World w = worldWithBall({-0.7, 0.0}, {0.5, 0.0});
  const BallModel& b = w.config().ball;
  double stopped_at = -1;
  for (int k = 0; k < 600 && stopped_at < 0; ++k) {
    w.step({});
    if (w.state().ball.velocity == Vec2{}) stopped_at = w.state().time;
  }
  const double v = 0.5 * 5 / 7;  // rolling after spinning up
  CHECK(w.state().ball.position.x + 0.7 ==
        Approx(v * v / (2 * b.rolling_deceleration)).epsilon(0.03));
  CHECK(stopped_at == Approx(v / b.rolling_deceleration).epsilon(0.03));
  CHECK(stopped_at == Approx(4.61).epsilon(0.03));  // FIRASim
}

TEST_CASE("a ball pushed along by a robot rolls on at the robot's speed, not 5/7 of it") {
  World w;
  Placement p = parkedLineup();
  p.robot(Team::Blue, 0) = Pose{{-0.68, 0.0}, 0.0};
  p.ball = BallState{{-0.1, 0.0}, {0.0, 0.0}};
  w.place(p);
  run(w, only(Team::Blue, 0, {50, 50}), 1.2);
  run(w, Commands{}, 0.3);
  CHECK(w.state().ball.velocity.x == Approx(0.98).epsilon(0.03));  // FIRASim 0.978
}

TEST_CASE("the ball's spin flattens its angle off a wall") {
  // 45 degrees into the bottom wall; FIRASim leaves at 21 degrees from the wall.
  World w;
  Placement p = parkedLineup();
  for (int i = 0; i < kRobotsPerTeam; ++i)
    p.robot(Team::Blue, i) = Pose{{-0.45 + 0.3 * i, 0.3}, 0.0};
  p.ball = BallState{{-0.35, -0.25}, {0.70710678, -0.70710678}};
  w.place(p);
  run(w, Commands{}, 1.0);
  const Vec2 v = w.state().ball.velocity;
  REQUIRE(v.y > 0.0);
  CHECK(std::atan2(v.y, v.x) * 180 / kPi == Approx(21.2).margin(2.0));
}

TEST_CASE("the ball bounces off a wall with restitution about 0.5") {
  World w = worldWithBall({0.0, 0.3}, {0.0, 1.5});  // straight at the top wall
  double max_back = 0.0, before = 0.0;
  for (int k = 0; k < 60; ++k) {
    const double vy = w.state().ball.velocity.y;
    if (vy > 0 && max_back == 0.0) before = vy;  // speed just before the bounce
    w.step({});
    max_back = std::max(max_back, -w.state().ball.velocity.y);
  }
  REQUIRE(max_back > 0);
  CHECK(max_back / before == Approx(0.5).margin(0.08));
}

TEST_CASE("a fast ball never tunnels through a wall or a robot") {
  SECTION("wall") {
    World w = worldWithBall({0.0, 0.0}, {0.0, 10.0});  // 10 m/s (the limit), 17 cm per tick
    for (int k = 0; k < 120; ++k) {
      w.step({});
      REQUIRE(w.field().contains(w.state().ball.position, 0.0));
    }
  }
  SECTION("robot") {
    World w;
    Placement p = parkedLineup();
    p.robot(Team::Blue, 1) = Pose{{0.3, 0.0}, 0.0};
    p.ball = BallState{{-0.3, 0.0}, {10.0, 0.0}};
    w.place(p);
    for (int k = 0; k < 12; ++k) w.step({});
    CHECK(w.state().ball.position.x < 0.3);
    CHECK(w.state().ball.velocity.x < 0.0);
  }
}

TEST_CASE("a goal counts when the whole ball crosses the line between the posts") {
  SECTION("into the right goal") {
    World w = worldWithBall({0.5, 0.05}, {1.5, 0.0});
    bool scored = false;
    for (int k = 0; k < 120; ++k) scored = scored || w.step({}).goal == Side::Right;
    CHECK(scored);
    CHECK(w.state().score.blue == 1);  // blue defends the left goal, so it attacks the right one
    CHECK(w.state().score.yellow == 0);
  }
  SECTION("into the left goal") {
    World w = worldWithBall({-0.5, -0.1}, {-1.5, 0.0});
    bool scored = false;
    for (int k = 0; k < 120; ++k) scored = scored || w.step({}).goal == Side::Left;
    CHECK(scored);
    CHECK(w.state().score.yellow == 1);
  }
  SECTION("once per goal, however long the ball stays in") {
    World w = worldWithBall({0.5, 0.0}, {1.5, 0.0});
    int goals = 0;
    for (int k = 0; k < 300; ++k) goals += w.step({}).goal ? 1 : 0;
    CHECK(goals == 1);
  }
  SECTION("not when the ball hits a post") {
    World w = worldWithBall({0.5, 0.2}, {1.5, 0.0});  // straight at the upper right post
    bool scored = false;
    for (int k = 0; k < 180; ++k) scored = scored || w.step({}).goal.has_value();
    CHECK_FALSE(scored);
    CHECK(w.state().ball.position.x < 0.75);
  }
}
