#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "vsss/sim/physics_profiles.h"
#include "vsss/sim/world.h"
#include "world_fixtures.h"

using namespace vsss::sim;
using namespace vsss::sim::testing;

namespace {

World worldWithRobotAt(Pose pose, const SimConfig& config = {}) {
  World w(config);
  Placement p = parkedLineup();
  p.robot(Team::Blue, 0) = pose;
  w.place(p);
  return w;
}

// The straight-line acceleration the torque-limited motors give against the casters' drag.
double motorAcceleration(const RobotModel& m, double g) {
  const double wheels = 2 * m.motor_torque / m.wheel_radius;
  const double drag = m.caster_friction * m.mass * g;
  return (wheels - drag) / (m.mass + 2 * m.wheel_inertia / (m.wheel_radius * m.wheel_radius));
}

}  // namespace

TEST_CASE("a robot reaches the speed its wheel command asks for, driving straight") {
  World w = worldWithRobotAt({{-0.6, 0.0}, 0.0});
  const RobotModel& m = w.config().robot;
  run(w, only(Team::Blue, 0, {m.max_wheel_speed, m.max_wheel_speed}), 1.2);
  const RobotState& r = w.state().robot(Team::Blue, 0);
  CHECK(r.velocity.x == Approx(m.max_wheel_speed * m.wheel_radius).epsilon(0.01));  // 1.0 m/s
  CHECK(std::abs(r.velocity.y) < 1e-3);
  CHECK(r.wheel_left == Approx(m.max_wheel_speed).epsilon(0.01));
}

TEST_CASE("a robot accelerates at what its motor torque leaves after the casters' drag") {
  World w = worldWithRobotAt({{-0.6, 0.0}, 0.0});
  const RobotModel& m = w.config().robot;
  const double a = motorAcceleration(m, w.config().gravity);  // about 1.26 m/s^2 (FIRASim)
  run(w, only(Team::Blue, 0, {50, 50}), 0.5);
  // One tick of command latency, then constant acceleration.
  const double driven = 0.5 - w.config().dt;
  CHECK(w.state().robot(Team::Blue, 0).velocity.x == Approx(a * driven).epsilon(0.03));
  CHECK(a == Approx(1.26).epsilon(0.05));
}

TEST_CASE("a command moves the robot one tick later (FIRASim's latency)") {
  World w = worldWithRobotAt({{-0.6, 0.0}, 0.0});
  w.step(only(Team::Blue, 0, {50, 50}));
  CHECK(w.state().robot(Team::Blue, 0).velocity.x == 0.0);
  w.step(only(Team::Blue, 0, {50, 50}));
  CHECK(w.state().robot(Team::Blue, 0).velocity.x > 0.0);
}

TEST_CASE("a robot brakes much harder than it accelerates: motors and casters both stop it") {
  World w = worldWithRobotAt({{-0.6, 0.0}, 0.0});
  run(w, only(Team::Blue, 0, {50, 50}), 1.2);
  const double x0 = w.state().robot(Team::Blue, 0).pose.position.x;
  run(w, Commands{}, 0.5);
  const RobotState& r = w.state().robot(Team::Blue, 0);
  CHECK(norm(r.velocity) < 1e-3);
  // FIRASim: 8.6 cm from 1.0 m/s including one tick of latency (at 1.26 m/s^2 it would be 40 cm).
  CHECK(r.pose.position.x - x0 == Approx(0.086).epsilon(0.1));
}

TEST_CASE("a robot turns in place at the rate its wheels give") {
  World w = worldWithRobotAt({{0.0, 0.0}, 0.0});
  const RobotModel& m = w.config().robot;
  const double rate = 2 * m.max_wheel_speed * m.wheel_radius / m.wheel_track;  // 26.3 rad/s
  run(w, only(Team::Blue, 0, {-m.max_wheel_speed, m.max_wheel_speed}), 1.0);
  const RobotState& r = w.state().robot(Team::Blue, 0);
  CHECK(r.angular_velocity == Approx(rate).epsilon(0.02));
  CHECK(distance(r.pose.position, {0.0, 0.0}) < 0.002);
}

TEST_CASE("the FIRASim motor has no speed clamp; the real-robot motor stops at its free speed") {
  SECTION("firasim") {
    World w = worldWithRobotAt({{-0.7, 0.0}, 0.0});
    run(w, only(Team::Blue, 0, {100, 100}), 1.2);
    CHECK(w.state().robot(Team::Blue, 0).velocity.x > 1.3);  // beyond 50 rad/s, still speeding up
  }
  SECTION("real-robot") {
    const SimConfig c = realRobotProfile();
    World w = worldWithRobotAt({{-0.7, 0.0}, 0.0}, c);
    run(w, only(Team::Blue, 0, {1000, 1000}), 0.6);
    const double top = c.robot.motor_free_speed * c.robot.wheel_radius;  // 1.70 m/s
    CHECK(w.state().robot(Team::Blue, 0).velocity.x == Approx(top).epsilon(0.01));
  }
}

TEST_CASE("wheels grip sideways: a robot cannot shove another side-on, and it does not glide") {
  World w;
  Placement p = parkedLineup();
  p.robot(Team::Blue, 0) = Pose{{-0.5, 0.0}, 0.0};         // the pusher, facing +x
  p.robot(Team::Yellow, 0) = Pose{{-0.15, 0.0}, kPi / 2};  // side-on to the pusher
  w.place(p);
  run(w, only(Team::Blue, 0, {50, 50}), 0.6);  // meets it at about 0.6 m/s
  const RobotState& pushed = w.state().robot(Team::Yellow, 0);
  const double x_at_contact = pushed.pose.position.x;
  run(w, only(Team::Blue, 0, {50, 50}), 0.5);
  // The pusher's 11 N of wheel force is less than the sideways grip of the pushed robot's
  // wheels (0.8 m g = 19 N), so the pair barely moves.
  CHECK(pushed.pose.position.x - x_at_contact < 0.05);
  run(w, Commands{}, 0.5);
  CHECK(norm(pushed.velocity) < 1e-3);
}

TEST_CASE("a switched-off robot ignores its commands") {
  World w = worldWithRobotAt({{0.0, 0.0}, 0.0});
  w.setRobotEnabled(Team::Blue, 0, false);
  run(w, only(Team::Blue, 0, {30, 30}), 0.5);
  CHECK(distance(w.state().robot(Team::Blue, 0).pose.position, {0.0, 0.0}) < 1e-6);
}
