// bench_sim: cost of one control tick of the 6-robot world, next to a bare Box2D world with the
// same bodies, shapes, sub-steps and solver iterations driven without any project code, each
// with Box2D's step profiler off (as every vsss_sim binary runs, sim/src/box2d_profiler.cpp) and
// switched back on (Debian's Box2D as shipped: it reads the clock several times per step).
// The four runs are interleaved in rounds and each reports its fastest round, so that a load
// spike on a shared machine does not land on one of them only.
// Usage: bench_sim [simulated seconds per run, default 600] [rounds, default 3]
#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "vsss/sim/box2d_profiler.h"
#include "vsss/sim/random.h"
#include "vsss/sim/world.h"

namespace {

using Clock = std::chrono::steady_clock;
using vsss::sim::Rng;

struct Result {
  double us_per_tick;
  double realtime_factor;
};

Result timeTicks(int ticks, double dt, auto&& step) {
  const auto start = Clock::now();
  for (int k = 0; k < ticks; ++k) step(k);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  return {wall / ticks * 1e6, ticks * dt / wall};
}

Result benchProject(int ticks) {
  vsss::sim::World world;
  Rng rng(1);
  vsss::sim::Commands c{};
  const double top = world.config().robot.max_wheel_speed;
  return timeTicks(ticks, world.config().dt, [&](int k) {
    if (k % 30 == 0) {
      for (auto& team : c) {
        for (auto& w : team) w = {rng.uniform(-top, top), rng.uniform(-top, top)};
      }
    }
    world.step(c);
  });
}

// The same scene in raw Box2D (1 unit = 1 dm), robots driven by setting their velocities.
Result benchBareBox2d(int ticks, const vsss::sim::SimConfig& cfg) {
  b2World world(b2Vec2(0, 0));
  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);
  const b2Vec2 loop[16] = {{-7.5f, -5.8f}, {-7.5f, -2},   {-8.5f, -2},   {-8.5f, 2},
                           {-7.5f, 2},     {-7.5f, 5.8f}, {-6.8f, 6.5f}, {6.8f, 6.5f},
                           {7.5f, 5.8f},   {7.5f, 2},     {8.5f, 2},     {8.5f, -2},
                           {7.5f, -2},     {7.5f, -5.8f}, {6.8f, -6.5f}, {-6.8f, -6.5f}};
  b2ChainShape chain;
  chain.CreateLoop(loop, 16);
  ground->CreateFixture(&chain, 0.0f);

  b2Body* robots[6];
  for (int i = 0; i < 6; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(
        i < 3 ? -2.0f - 2.0f * static_cast<float>(i) : 2.0f + 2.0f * static_cast<float>(i - 3),
        0.0f);
    robots[i] = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(0.365f, 0.365f);
    robots[i]->CreateFixture(&box, 0.18f / 0.5625f);
  }
  b2BodyDef ball_def;
  ball_def.type = b2_dynamicBody;
  ball_def.bullet = true;
  ball_def.fixedRotation = true;
  b2Body* ball = world.CreateBody(&ball_def);
  b2CircleShape circle;
  circle.m_radius = 0.2135f;
  ball->CreateFixture(&circle, 0.046f / (3.14159f * 0.2135f * 0.2135f));

  Rng rng(1);
  float wheels[6][2] = {};
  const float h = static_cast<float>(cfg.dt / cfg.substeps);
  const float top = static_cast<float>(cfg.robot.max_wheel_speed);
  return timeTicks(ticks, cfg.dt, [&](int k) {
    if (k % 30 == 0) {
      for (auto& w : wheels) {
        w[0] = static_cast<float>(rng.uniform(-top, top));
        w[1] = static_cast<float>(rng.uniform(-top, top));
      }
    }
    for (int s = 0; s < cfg.substeps; ++s) {
      for (int i = 0; i < 6; ++i) {
        const float a = robots[i]->GetAngle();
        const float v = 0.26f * (wheels[i][0] + wheels[i][1]) / 2;  // units/s
        robots[i]->SetLinearVelocity(b2Vec2(v * std::cos(a), v * std::sin(a)));
        robots[i]->SetAngularVelocity(0.026f * (wheels[i][1] - wheels[i][0]) / 0.065f);
      }
      world.Step(h, cfg.velocity_iterations, cfg.position_iterations);
    }
  });
}

Result fastest(Result a, Result b) {
  return a.us_per_tick <= b.us_per_tick ? a : b;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 600.0;
  const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const vsss::sim::SimConfig cfg;
  const int ticks = static_cast<int>(seconds / cfg.dt);
  std::printf(
      "bench_sim: %d control ticks (%.0f simulated s) per run, %d sub-steps, 6 robots + "
      "ball, best of %d rounds\n",
      ticks, seconds, cfg.substeps, rounds);
  const Result none{1e300, 0.0};
  Result bare_off = none, bare_on = none, world_off = none, world_on = none;
  for (int r = 0; r < rounds; ++r) {
    vsss::sim::setBox2dProfiler(false);
    bare_off = fastest(bare_off, benchBareBox2d(ticks, cfg));
    world_off = fastest(world_off, benchProject(ticks));
    vsss::sim::setBox2dProfiler(true);
    bare_on = fastest(bare_on, benchBareBox2d(ticks, cfg));
    world_on = fastest(world_on, benchProject(ticks));
  }
  vsss::sim::setBox2dProfiler(false);
  auto line = [](const char* what, Result r) {
    std::printf("  %-38s: %6.2f us/tick  %7.0fx real time\n", what, r.us_per_tick,
                r.realtime_factor);
  };
  line("bare Box2D world, profiler off", bare_off);
  line("vsss::sim::World, profiler off (ours)", world_off);
  line("bare Box2D world, Box2D's profiler on", bare_on);
  line("vsss::sim::World, Box2D's profiler on", world_on);
  std::printf(
      "  our world / bare Box2D with its profiler (Debian's floor): %.2fx (target <= 0.8x)\n",
      world_off.us_per_tick / bare_on.us_per_tick);
  std::printf("  our world / bare Box2D, both profiler off: %.2fx; both on: %.2fx\n",
              world_off.us_per_tick / bare_off.us_per_tick,
              world_on.us_per_tick / bare_on.us_per_tick);
  std::printf("  the profiler's share of the bare world: %.0f %%, of ours: %.0f %%\n",
              100.0 * (1.0 - bare_off.us_per_tick / bare_on.us_per_tick),
              100.0 * (1.0 - world_off.us_per_tick / world_on.us_per_tick));
  return 0;
}
