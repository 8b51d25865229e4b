// The world's boundary: impossible placements are refused naming the body, never given to Box2D.
#include <catch2/catch.hpp>

#include <limits>

#include "vsss/sim/state_limits.h"
#include "vsss/sim/world.h"

using namespace vsss::sim;

namespace {

std::string placementError(World& w, const Placement& p) {
  try {
    w.place(p);
  } catch (const PlacementError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the world refuses impossible placements, naming the body") {
  World w;
  const WorldState before = w.state();
  Placement kick;  // a timeline `kick: [1e38, 0]` hung in Box2D's time-of-impact solver
  kick.ball = BallState{{0.0, 0.0}, {1e38, 0.0}};
  CHECK(placementError(w, kick) ==
        "impossible placement: the ball moves at 1e+38 m/s, more than the 10 m/s possible");
  kick.ball->velocity = {1e300, 1e300};
  CHECK(placementError(w, kick).find("the ball moves at 1.41e+300 m/s") != std::string::npos);
  kick.ball->velocity = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  CHECK(placementError(w, kick) == "impossible placement: the ball has a non-finite velocity");
  Placement spin;  // a heading of 1e300 degrees made NaN physics
  spin.robot(Team::Blue, 0) = Pose{{-0.5, 0.0}, 1e300};
  CHECK(placementError(w, spin) ==
        "impossible placement: blue robot 0 has heading 1e+300 rad; a placed heading must be "
        "within +-12.6 rad (two turns)");
  Placement far;
  far.robot(Team::Yellow, 2) = Pose{{1e9, 0.0}, 0.0};
  CHECK(placementError(w, far).find("yellow robot 2 at (1e+09, 0) m is outside the field") !=
        std::string::npos);
  CHECK(w.state() == before);  // nothing was applied

  // The possible still goes through: a real shot and an unwrapped heading of 1.5 turns.
  Placement fine;
  fine.ball = BallState{{0.0, 0.0}, {3.0, 1.0}};
  fine.robot(Team::Blue, 0) = Pose{{-0.5, 0.0}, 3 * kPi};
  w.place(fine);
  CHECK(w.state().ball.velocity.x == Approx(3.0));
  for (int k = 0; k < 120; ++k) w.step({});
  CHECK_FALSE(checkWorldState(w.state(), w.field(), w.config()).has_value());
}

TEST_CASE("a world state is checked body by body") {
  WorldState s;
  CHECK_FALSE(checkWorldState(s, FieldModel{}).has_value());
  s.robot(Team::Blue, 1).angular_velocity = 1e6;
  CHECK(checkWorldState(s, FieldModel{}) ==
        "blue robot 1 turns at 1e+06 rad/s, more than the 200 rad/s possible");
  s = {};
  // The encoders read the floor under a wheel: a pushed robot reads more than its motor gives.
  s.robot(Team::Yellow, 0).wheel_left = 80.0;
  CHECK_FALSE(checkWorldState(s, FieldModel{}).has_value());
  s.robot(Team::Yellow, 0).wheel_left = 800.0;
  CHECK(checkWorldState(s, FieldModel{}) ==
        "yellow robot 0 has a wheel reading 800 rad/s, beyond the 630 rad/s a body within the "
        "speed limits can show");
  s = {};
  s.ball.position = {0.80, 0.0};  // inside the goal (0.75 .. 0.85 m): possible
  CHECK_FALSE(checkWorldState(s, FieldModel{}).has_value());
  s.ball.position = {0.80, 0.60};  // behind the goal line, beside the goal: not
  CHECK(checkWorldState(s, FieldModel{}) == "the ball at (0.8, 0.6) m is outside the field");
}
