// vsss match: one game between two named policies with the automatic referee.
#include <cerrno>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include "commands.h"
#include "game_flags.h"
#include "vsss/app/cli.h"
#include "vsss/app/match_report.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/policies.h"
#include "vsss/sim/match.h"
#include "vsss/sim/physics_profiles.h"

namespace vsss::app {

int runMatch(int argc, char** argv) {
  return guarded("match", [&] {
    cxxopts::Options options("vsss match", "Play one game between two policies");
    addGameOptions(options,
                   "Blue team's policy: bt, bt:TREE.xml, fsm, fsm:transitions=N, idle, chaser",
                   "Yellow team's policy");
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    const GameFlags flags = readGameFlags(args, "match");
    const std::string& blue = flags.blue;
    const std::string& yellow = flags.yellow;
    const sim::MatchConfig& config = flags.config;
    // Before the game: a path that cannot be written fails now, not after ten minutes of play.
    std::optional<OutputFile> record;
    if (flags.record_path) record.emplace(*flags.record_path, "--record");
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
    if (record) {
      try {
        errno = 0;
        match.recording()->save(record->temporary());
      } catch (const std::runtime_error& e) {  // disk full, read-only: the path and the reason
        throw EnvironmentError(std::string(e.what()) + " (" +
                               (errno ? std::strerror(errno) : "write failed") + ")");
      }
      record->commit();
      std::printf("recording: %s (%zu ticks)\n", flags.record_path->c_str(),
                  match.recording()->snapshots.size());
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
