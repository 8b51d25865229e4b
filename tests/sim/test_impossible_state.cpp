// The world refuses what it cannot simulate: a profile outside the models' ranges at
// construction, and a state no world can be in after any step, naming tick, body and field.
#include <catch2/catch.hpp>

#include <string>

#include "vsss/sim/physics_profiles.h"
#include "vsss/sim/state_limits.h"
#include "vsss/sim/world.h"

using namespace vsss::sim;

namespace {

std::string errorOf(const auto& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a World refuses a profile outside the models' ranges, naming the field") {
  SimConfig c;
  c.ball.stop_speed = 0.0;  // divided by in rollBall: the ball's velocity became NaN
  CHECK(errorOf([&] { World w(c); }).find("ball.stop_speed = 0") != std::string::npos);
  c = SimConfig{};
  c.robot.max_wheel_speed = 120.0;  // 120 rad/s x 0.02 m = 2.4 m/s: in range
  CHECK(errorOf([&] { World w(c); }).empty());
  c.robot.max_wheel_speed = 130.0;  // 2.6 m/s: faster than recordings allow (with pushes)
  CHECK(errorOf([&] { World w(c); }).find("robots would drive faster") != std::string::npos);
}

TEST_CASE("an impossible state stops the world with the tick, the body and the likely field") {
  // Every field in range, but together: a ball that never slides (no floor friction) bouncing
  // perfectly elastically off the wall and then off a robot charging at it at 2.4 m/s leaves at
  // about 9.9 + 2 x 2.4 m/s, faster than any ball can move (10 m/s). The tick that gets there
  // throws instead of handing Box2D a ball it cannot follow.
  SimConfig c;
  c.ball.floor_friction = 0.0;
  c.restitution.ball_wall = 1.0;
  c.restitution.ball_robot = 1.0;
  c.robot.max_wheel_speed = 120.0;  // rad/s: 2.4 m/s at the rim
  c.robot.motor_torque = 1.0;       // N m: full speed within a tenth of a second
  c.robot.traction_coefficient = 2.0;
  World w(c);
  Placement p;
  for (int i = 0; i < 5; ++i) {  // the others out of the way, along y = 0.45
    p.robot(i < 2 ? Team::Blue : Team::Yellow, i < 2 ? i + 1 : i - 2) =
        Pose{{-0.5 + 0.25 * i, 0.45}, 0.0};
  }
  p.robot(Team::Blue, 0) = Pose{{-0.6, -0.3}, 0.0};
  p.ball = BallState{{-0.2, -0.3}, {9.9, 0.0}};  // to the wall at x = 0.75 and back
  w.place(p);
  Commands full{};
  full[index(Team::Blue)][0] = {c.robot.max_wheel_speed, c.robot.max_wheel_speed};
  std::string error;
  for (int k = 0; k < 120 && error.empty(); ++k) error = errorOf([&] { w.step(full); });
  INFO(error);
  CHECK(error.starts_with("impossible world state at tick "));
  CHECK(error.find("the ball moves at") != std::string::npos);
  CHECK(error.find("likely cause: ball.floor_friction, restitution.ball_wall, "
                   "restitution.ball_robot (differing from profile 'firasim')") !=
        std::string::npos);
}

TEST_CASE("the default world never trips the per-step check in a hard game") {
  World w;
  Placement p;
  p.ball = BallState{{0.0, 0.0}, {-6.0, 1.0}};
  w.place(p);
  Commands full{};
  for (auto& team : full) {
    for (auto& wheel : team) wheel = {50.0, 50.0};  // everyone charges
  }
  CHECK_NOTHROW([&] {
    for (int k = 0; k < 600; ++k) w.step(full);
  }());
}
