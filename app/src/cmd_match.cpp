// vsss match: one game between two named policies with the automatic referee.
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/match_report.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/physics.h"
#include "vsss/app/policies.h"
#include "vsss/sim/match.h"
#include "vsss/sim/physics_profiles.h"

namespace vsss::app {

int runMatch(int argc, char** argv) {
  return guarded("match", [&] {
    cxxopts::Options options("vsss match", "Play one game between two policies");
    options.add_options()("blue",
                          "Blue team's policy: bt, bt:TREE.xml, fsm, fsm:transitions=N, idle, "
                          "chaser",
                          cxxopts::value<std::string>())("yellow", "Yellow team's policy",
                                                         cxxopts::value<std::string>())(
        "seed", "Match seed", cxxopts::value<std::string>()->default_value("1"))(
        "duration", "Seconds of play in the game (two halves), in (0, 1200]",
        cxxopts::value<std::string>()->default_value("600"))(
        "overtime", "Play two overtime halves when level")("record", "Save the recording to FILE",
                                                           cxxopts::value<std::string>())(
        "vision-noise", "Gaussian vision noise on positions, m, in [0, 0.1]",
        cxxopts::value<std::string>()->default_value("0.002"))(
        "heading-noise", "Gaussian vision noise on headings, rad, in [0, pi]",
        cxxopts::value<std::string>()->default_value("0.01"))(
        "latency", "Vision latency in ticks, 0..60",
        cxxopts::value<std::string>()->default_value("0"))(
        "physics", kPhysicsHelp, cxxopts::value<std::string>()->default_value("firasim"));
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    if (!args.count("blue") || !args.count("yellow")) {
      throw UsageError("--blue and --yellow are required");
    }
    const std::string blue = args["blue"].as<std::string>();
    const std::string yellow = args["yellow"].as<std::string>();
    const double duration = flagNumber(args, "duration", limits::kGameSeconds);

    sim::MatchConfig config;
    config.seed = flagSeed(args, "seed");
    config.referee.half_duration = duration / 2;
    config.referee.overtime = args.count("overtime") > 0;
    config.vision.position_sd = flagNumber(args, "vision-noise", limits::kVisionNoise);
    config.vision.heading_sd = flagNumber(args, "heading-noise", limits::kHeadingNoise);
    config.vision.latency_ticks =
        static_cast<int>(flagWhole(args, "latency", 0, limits::kMaxLatencyTicks, "ticks"));
    config.record = args.count("record") > 0;
    // Before the game: a path that cannot be written fails now, not after ten minutes of play.
    std::optional<OutputFile> record;
    if (config.record) record.emplace(args["record"].as<std::string>(), "--record");
    config.sim = loadPhysics(args["physics"].as<std::string>());
    config.description = "vsss match --blue " + blue + " --yellow " + yellow + " --seed " +
                         std::to_string(config.seed);
    // Checked (and a tree file hashed) before the game; printed so a result names its tree.
    const PolicyInfo blue_info = describePolicy(blue), yellow_info = describePolicy(yellow);
    sim::Match match(config, makePolicy(blue), makePolicy(yellow));

    const auto start = std::chrono::steady_clock::now();  // reporting only
    const sim::MatchResult result = match.run();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    printMatchSummary(std::cout, result, blue, yellow);
    for (const auto* info : {&blue_info, &yellow_info}) {
      if (!info->tree.empty()) {
        std::printf("%s tree: %s (FNV-1a %s)\n", info == &blue_info ? "blue" : "yellow",
                    info->tree.c_str(), info->tree_hash.c_str());
      }
    }
    std::cout << "physics: " << sim::describePhysics(config.sim) << "\n";
    std::printf("state hash: %016" PRIx64 "\nreal-time factor: %.0fx (%.2f s wall)\n",
                result.final_hash, result.time / wall, wall);
    if (config.record) {
      const std::string path = args["record"].as<std::string>();
      match.recording()->save(record->temporary());
      record->commit();
      std::printf("recording: %s (%zu ticks)\n", path.c_str(), match.recording()->snapshots.size());
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
