// Box2D's step profiler reads no clock in binaries that link vsss_sim (sim/src/box2d_profiler.cpp),
// and games do not depend on whether it does.
#include <box2d/box2d.h>
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>
#include <vector>

#include "vsss/sim/box2d_profiler.h"
#include "vsss/sim/random.h"
#include "vsss/sim/world.h"

using namespace vsss::sim;

namespace {

// A pile of boxes falling onto the ground and into each other: every solver phase has work.
struct Pile {
  b2World world{b2Vec2(0.0f, -10.0f)};
  Pile() {
    b2BodyDef ground_def;
    b2PolygonShape ground;
    ground.SetAsBox(10.0f, 0.5f);
    world.CreateBody(&ground_def)->CreateFixture(&ground, 0.0f);
    for (int i = 0; i < 30; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.bullet = i % 5 == 0;  // some continuous collision, so the TOI solver runs too
      def.position.Set(0.3f * static_cast<float>(i % 6) - 0.75f,
                       1.0f + 0.6f * static_cast<float>(i / 6));
      b2PolygonShape box;
      box.SetAsBox(0.25f, 0.25f);
      world.CreateBody(&def)->CreateFixture(&box, 1.0f);
    }
  }
  // The largest step time the profiler reported over `steps` steps, ms.
  float slowestStep(int steps) {
    float slowest = 0.0f;
    for (int k = 0; k < steps; ++k) {
      world.Step(1.0f / 120.0f, 8, 3);
      const b2Profile& p = world.GetProfile();
      for (float t : {p.step, p.collide, p.solve, p.solveInit, p.solveVelocity, p.solvePosition,
                      p.broadphase, p.solveTOI}) {
        slowest = std::max(slowest, t);
      }
    }
    return slowest;
  }
};

std::vector<std::uint64_t> worldHashes(int ticks) {
  World w;
  Rng rng(3);
  Commands c{};
  const double top = w.config().robot.max_wheel_speed;
  std::vector<std::uint64_t> out;
  for (int k = 0; k < ticks; ++k) {
    if (k % 30 == 0) {
      for (auto& team : c) {
        for (auto& wheel : team) wheel = {rng.uniform(-top, top), rng.uniform(-top, top)};
      }
    }
    w.step(c);
    out.push_back(hashState(w.state()));
  }
  return out;
}

}  // namespace

TEST_CASE("Box2D's step profiler reads no clock: every profile time stays zero") {
  REQUIRE_FALSE(box2dProfilerOn());
  Pile pile;
  CHECK(pile.slowestStep(240) == 0.0f);

  b2Timer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  CHECK(timer.GetMilliseconds() == 0.0f);
}

TEST_CASE("switched back on, Box2D's own profiler times the steps again") {
  setBox2dProfiler(true);
  Pile pile;
  const float slowest = pile.slowestStep(240);
  b2Timer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  const float slept = timer.GetMilliseconds();
  setBox2dProfiler(false);
  CHECK(slowest > 0.0f);
  CHECK(slept >= 2.9f);
}

TEST_CASE("the world's states are bit-identical with Box2D's profiler on and off") {
  const auto off = worldHashes(3000);
  setBox2dProfiler(true);
  const auto on = worldHashes(3000);
  setBox2dProfiler(false);
  CHECK(on == off);
}
