// vsss match: one game between two named policies with the automatic referee.
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/match_report.h"
#include "vsss/app/physics.h"
#include "vsss/app/policies.h"
#include "vsss/sim/match.h"

namespace vsss::app {

int runMatch(int argc, char** argv) {
  return guarded("match", [&] {
    cxxopts::Options options("vsss match", "Play one game between two policies");
    options.add_options()("blue", "Blue team's policy", cxxopts::value<std::string>())(
        "yellow", "Yellow team's policy", cxxopts::value<std::string>())(
        "seed", "Match seed", cxxopts::value<std::uint64_t>()->default_value("1"))(
        "duration", "Seconds of play in the game (two halves), > 0",
        cxxopts::value<double>()->default_value("600"))(
        "overtime", "Play two overtime halves when level")("record", "Save the recording to FILE",
                                                           cxxopts::value<std::string>())(
        "vision-noise", "Gaussian vision noise on positions, m (>= 0)",
        cxxopts::value<double>()->default_value("0.002"))(
        "heading-noise", "Gaussian vision noise on headings, rad (>= 0)",
        cxxopts::value<double>()->default_value("0.01"))(
        "latency", "Vision latency in ticks (>= 0)", cxxopts::value<int>()->default_value("0"))(
        "physics", kPhysicsHelp, cxxopts::value<std::string>()->default_value("firasim"));
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    if (!args.count("blue") || !args.count("yellow")) {
      throw UsageError("--blue and --yellow are required");
    }
    const std::string blue = args["blue"].as<std::string>();
    const std::string yellow = args["yellow"].as<std::string>();
    const double duration = args["duration"].as<double>();
    if (!(duration > 0.0)) throw UsageError("--duration must be > 0");
    if (args["vision-noise"].as<double>() < 0) throw UsageError("--vision-noise must be >= 0");
    if (args["heading-noise"].as<double>() < 0) throw UsageError("--heading-noise must be >= 0");
    if (args["latency"].as<int>() < 0) throw UsageError("--latency must be >= 0");

    sim::MatchConfig config;
    config.seed = args["seed"].as<std::uint64_t>();
    config.referee.half_duration = duration / 2;
    config.referee.overtime = args.count("overtime") > 0;
    config.vision.position_sd = args["vision-noise"].as<double>();
    config.vision.heading_sd = args["heading-noise"].as<double>();
    config.vision.latency_ticks = args["latency"].as<int>();
    config.record = args.count("record") > 0;
    config.sim = loadPhysics(args["physics"].as<std::string>());
    config.description = "vsss match --blue " + blue + " --yellow " + yellow + " --seed " +
                         std::to_string(config.seed);
    sim::Match match(config, makePolicy(blue), makePolicy(yellow));

    const auto start = std::chrono::steady_clock::now();  // reporting only
    const sim::MatchResult result = match.run();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    printMatchSummary(std::cout, result, blue, yellow);
    std::printf("state hash: %016" PRIx64 "\nreal-time factor: %.0fx (%.2f s wall)\n",
                result.final_hash, result.time / wall, wall);
    if (config.record) {
      const std::string path = args["record"].as<std::string>();
      match.recording()->save(path);
      std::printf("recording: %s (%zu ticks)\n", path.c_str(), match.recording()->snapshots.size());
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
