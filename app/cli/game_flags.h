#pragma once
// The flags `vsss match` and `vsss serve` share: the two teams and one game's settings, declared
// and read in one place so that both commands take the same values with the same checks.
#include <optional>
#include <string>

#include <cxxopts.hpp>

#include "vsss/sim/match.h"

namespace vsss::app {

// Declares --blue and --yellow (with the given help texts), --seed, --duration, --overtime,
// --record, --vision-noise, --heading-noise, --latency, --physics and --plugin.
void addGameOptions(cxxopts::Options& options, const std::string& blue_help,
                    const std::string& yellow_help);

struct GameFlags {
  std::string blue, yellow;                // the teams as given (policy specs, or "remote")
  sim::MatchConfig config;                 // seed, halves, vision, physics, recording
  std::optional<std::string> record_path;  // --record
};

// Reads what addGameOptions declared (input contract: docs/INPUT.md); `command` ("match",
// "serve") begins the game's description. Throws UsageError without --blue or --yellow.
GameFlags readGameFlags(const cxxopts::ParseResult& args, const std::string& command);

}  // namespace vsss::app
