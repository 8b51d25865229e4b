#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "strategy_fixtures.h"
#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/match.h"
#include "vsss/strategy/behaviours.h"

using namespace vsss;
using namespace vsss::strategy;
using R = Role;

namespace {

// The role behaviours with roles that never change.
class FixedRoles : public sim::TeamPolicy {
 public:
  explicit FixedRoles(RoleAssignment roles) : roles_(roles) {}
  std::string name() const override { return "fixed"; }
  sim::TeamCommands tick(const sim::Observation& obs) override { return b_.act(obs, roles_); }

 private:
  RoleAssignment roles_;
  Behaviours b_;
};

// Blue plays `roles` from `start` against an idle yellow team, no fouls called.
std::unique_ptr<sim::Match> scrimmage(RoleAssignment roles, const sim::Placement& start) {
  sim::MatchConfig config;
  config.referee.automatic = false;
  config.start = start;
  auto m = std::make_unique<sim::Match>(config, std::make_unique<FixedRoles>(roles),
                                        std::make_unique<sim::IdlePolicy>());
  return m;
}

sim::Placement parked() {
  sim::Placement p;
  for (int i = 0; i < 3; ++i) {
    p.robot(sim::Team::Yellow, i) = sim::Pose{{0.3 * i - 0.3, 0.60}, 0.0};
  }
  return p;
}

}  // namespace

TEST_CASE("behaviours send nothing outside GAME_ON") {
  Behaviours b;
  sim::Observation o = testing::observation({0.0, 0.0}, {{{-0.7, 0.0}, {0.0, 0.1}, {-0.3, 0.0}}});
  o.playing = false;
  const auto c = b.act(o, {R::Goalkeeper, R::Striker, R::Assistant});
  for (const auto& w : c) CHECK(w == sim::WheelCommand{});
}

TEST_CASE("the goalkeeper meets a shot where it crosses its line") {
  sim::Placement p = parked();
  p.robot(sim::Team::Blue, 0) = sim::Pose{{-0.70, -0.12}, sim::kPi / 2};
  p.robot(sim::Team::Blue, 1) = sim::Pose{{0.0, -0.45}, 0.0};
  p.robot(sim::Team::Blue, 2) = sim::Pose{{0.2, -0.45}, 0.0};
  p.ball = sim::BallState{{0.1, 0.0}, {-1.2, 0.18}};  // crosses x = -0.70 near y = +0.12
  auto m = scrimmage({R::Goalkeeper, R::Fullback, R::Wingback}, p);
  bool conceded = false;
  for (int k = 0; k < 120; ++k) {
    m->step();
    conceded = conceded || m->world().state().score.yellow > 0;
  }
  CHECK_FALSE(conceded);
  CHECK(m->world().state().ball.velocity.x > -0.2);  // stopped or sent back
}

TEST_CASE("a striker alone with the ball scores") {
  sim::Placement p = parked();
  p.robot(sim::Team::Blue, 0) = sim::Pose{{-0.70, 0.0}, 0.0};
  p.robot(sim::Team::Blue, 1) = sim::Pose{{-0.10, -0.20}, 0.0};
  p.robot(sim::Team::Blue, 2) = sim::Pose{{-0.40, 0.30}, 0.0};
  p.ball = sim::BallState{{0.25, 0.15}, {0.0, 0.0}};
  auto m = scrimmage({R::Goalkeeper, R::Striker, R::Assistant}, p);
  for (int k = 0; k < 10 * 60 && m->world().state().score.blue == 0; ++k) m->step();
  CHECK(m->world().state().score.blue == 1);
}

TEST_CASE("field robots keep out of their own goal area while the keeper clears the ball") {
  sim::Placement p = parked();
  p.robot(sim::Team::Blue, 0) = sim::Pose{{-0.70, 0.15}, sim::kPi / 2};
  p.robot(sim::Team::Blue, 1) = sim::Pose{{-0.30, -0.10}, 0.0};
  p.robot(sim::Team::Blue, 2) = sim::Pose{{-0.45, 0.30}, 0.0};
  p.ball = sim::BallState{{-0.66, -0.25}, {0.0, 0.0}};  // resting in our area
  auto m = scrimmage({R::Goalkeeper, R::Wingback, R::Fullback}, p);
  const sim::FieldModel& f = m->world().field();
  bool cleared = false;
  for (int k = 0; k < 5 * 60; ++k) {
    m->step();
    const auto& s = m->world().state();
    for (int i = 1; i < 3; ++i)
      REQUIRE_FALSE(f.inGoalArea(sim::Side::Left, s.robot(sim::Team::Blue, i).pose.position));
    cleared = cleared || !f.inGoalArea(sim::Side::Left, s.ball.position);
  }
  CHECK(cleared);
}

namespace {

// Angle (rad) at `from` between the directions to a and b.
double angleBetween(sim::Vec2 from, sim::Vec2 a, sim::Vec2 b) {
  return std::abs(sim::wrapAngle(sim::angleOf(a - from) - sim::angleOf(b - from)));
}

}  // namespace

TEST_CASE("the goalkeeper leaves equal gaps to both posts for a ball at an angle") {
  const sim::Vec2 ball{-0.40, 0.25};
  Behaviours b;
  b.act(testing::observation(ball, {{{-0.70, -0.10}, {0.0, -0.45}, {0.2, -0.45}}}),
        {R::Goalkeeper, R::Assistant, R::Assistant});
  REQUIRE(b.targets()[0]);
  const sim::Vec2 keeper = *b.targets()[0];
  const double half = testing::robotModel().size / 2;
  const sim::Vec2 near_post{-0.75, 0.20}, far_post{-0.75, -0.20};
  const double near_gap = angleBetween(ball, near_post, keeper + sim::Vec2{0.0, half});
  const double far_gap = angleBetween(ball, keeper - sim::Vec2{0.0, half}, far_post);
  CHECK(keeper.x == Approx(-0.70));
  CHECK(near_gap == Approx(far_gap).margin(0.03));
  CHECK(near_gap > 0.2);  // it does not hug the near post and open the far side
}

TEST_CASE("the goalkeeper blocks a slow ball an attacker holds in its area") {
  const sim::Vec2 ball{-0.62, 0.33};
  sim::Observation o = testing::observation(ball, {{{-0.70, 0.10}, {0.0, -0.45}, {0.2, -0.45}}});
  o.opponents[0].pose = {{-0.55, 0.36}, sim::kPi};
  Behaviours b;
  b.act(o, {R::Goalkeeper, R::Assistant, R::Assistant});
  REQUIRE(b.targets()[0]);
  const sim::Vec2 keeper = *b.targets()[0];
  const sim::Vec2 goal{-0.75, 0.0};
  // Near enough that the referee sees both teams at a stuck ball (a goal kick, not a penalty),
  // and between the ball and our goal.
  CHECK(sim::distance(keeper, ball) < 0.1125);
  CHECK(sim::distance(keeper, goal) < sim::distance(ball, goal));
}

TEST_CASE("the goalkeeper sweeps a still ball just outside its area unless an attacker is near") {
  const sim::Vec2 ball{-0.555, 0.12};  // 4.5 cm in front of the area
  sim::Observation o = testing::observation(ball, {{{-0.70, 0.0}, {-0.35, 0.30}, {-0.30, -0.25}}});
  Behaviours b;
  b.act(o, {R::Goalkeeper, R::Wingback, R::Fullback});
  REQUIRE(b.targets()[0]);
  const sim::Vec2 keeper = *b.targets()[0];
  // It goes for the ball from the goal side, its centre inside the area.
  CHECK(sim::distance(keeper, ball) < 0.09);
  CHECK(testing::field().inGoalArea(sim::Side::Left, keeper));
  // The field robots stand out of the lane along which it sweeps the ball.
  const sim::Vec2 out = (ball - sim::Vec2{-0.75, 0.0}) / sim::distance(ball, {-0.75, 0.0});
  for (int i = 1; i < 3; ++i) {
    REQUIRE(b.targets()[i]);
    const sim::Vec2 d = *b.targets()[i] - ball;
    const double aside = std::abs(d.x * out.y - d.y * out.x);
    CHECK((aside >= 0.149 || sim::dot(d, out) < -0.05));
  }

  o.opponents[0].pose = {{-0.40, 0.20}, sim::kPi};  // an attacker 0.18 m from the ball
  Behaviours contested;
  contested.act(o, {R::Goalkeeper, R::Wingback, R::Fullback});
  REQUIRE(contested.targets()[0]);
  CHECK(contested.targets()[0]->x == Approx(-0.70));  // it keeps its line
}
