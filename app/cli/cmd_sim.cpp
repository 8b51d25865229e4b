// vsss sim: the physics world alone, driven by a built-in wheel policy; prints the final state hash
// and the real-time factor. A quick check that a build is deterministic and fast.
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/physics.h"
#include "vsss/sim/physics_profiles.h"
#include "vsss/sim/random.h"
#include "vsss/sim/world.h"

namespace vsss::app {
namespace {

using sim::Commands;

// Wheel policies for a world without a referee: `random` draws new wheel speeds for every robot
// every half second, `idle` sends nothing, `spin` turns every robot in place.
Commands wheelPolicy(const std::string& name, sim::Rng& rng, std::int64_t tick,
                     const Commands& previous, double top) {
  Commands c = previous;
  if (name == "idle") return Commands{};
  if (name == "spin") {
    for (auto& team : c) team.fill({-top, top});
    return c;
  }
  if (tick % 30 == 0) {
    for (auto& team : c) {
      for (auto& w : team) w = {rng.uniform(-top, top), rng.uniform(-top, top)};
    }
  }
  return c;
}

}  // namespace

int runSim(int argc, char** argv) {
  return guarded("sim", [&] {
    cxxopts::Options options("vsss sim",
                             "Run the physics world alone with a built-in wheel policy");
    options.add_options()("seconds", "Simulated seconds, in (0, 3600]",
                          cxxopts::value<std::string>()->default_value("600"))(
        "seed", "Seed of the policy's random numbers",
        cxxopts::value<std::string>()->default_value("1"))(
        "policy", "Wheel policy: random, idle or spin",
        cxxopts::value<std::string>()->default_value("random"))(
        "physics", kPhysicsHelp, cxxopts::value<std::string>()->default_value("firasim"));
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;

    const double seconds = flagNumber(args, "seconds", limits::kSimSeconds);
    const std::uint64_t seed = flagSeed(args, "seed");
    const std::string policy = args["policy"].as<std::string>();
    if (policy != "random" && policy != "idle" && policy != "spin") {
      throw UsageError("unknown policy '" + policy + "' (random, idle, spin)");
    }

    sim::World world(loadPhysics(args["physics"].as<std::string>()));
    sim::Rng rng(seed);
    const auto ticks = static_cast<std::int64_t>(seconds / world.config().dt + 0.5);
    const double top = world.config().robot.max_wheel_speed;
    Commands commands{};
    int goals = 0;
    const auto start = std::chrono::steady_clock::now();  // reporting only, never fed to the sim
    for (std::int64_t k = 0; k < ticks; ++k) {
      commands = wheelPolicy(policy, rng, k, commands, top);
      if (world.step(commands).goal) {
        ++goals;
        sim::Placement centre;  // back to the centre mark, unless a robot stands there
        centre.ball = sim::BallState{};
        if (!world.checkPlacement(centre)) world.place(centre);
      }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& s = world.state();
    std::printf("simulated %.1f s (%" PRId64 " ticks), policy %s, seed %" PRIu64 "\n", s.time,
                s.tick, policy.c_str(), seed);
    std::printf("goals: %d (blue %d, yellow %d)\n", goals, s.score.blue, s.score.yellow);
    std::printf("physics: %s\n", sim::describePhysics(world.config()).c_str());
    std::printf("state hash: %016" PRIx64 "\n", sim::hashState(s));
    std::printf("real-time factor: %.0fx (%.2f us per tick)\n", s.time / wall,
                wall / static_cast<double>(s.tick) * 1e6);
    return kExitOk;
  });
}

}  // namespace vsss::app
