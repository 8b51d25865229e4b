// vsss: the command-line front end. Dispatches on the first word to a subcommand.
#include <cstring>
#include <iostream>
#include <string_view>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/version.h"

namespace {

struct Subcommand {
  std::string_view name;
  std::string_view summary;
  int (*run)(int argc, char** argv);
};

constexpr Subcommand kSubcommands[] = {
    {"sim", "run the physics world alone with a built-in wheel policy", vsss::app::runSim},
    {"match", "play one game between two policies with the automatic referee", vsss::app::runMatch},
    {"tournament", "play many games between two policies in parallel, with statistics",
     vsss::app::runTournament},
    {"merge", "combine tournament shard directories into one", vsss::app::runMerge},
    {"scenario", "run scenario files and check their expectations", vsss::app::runScenarioCommand},
    {"replay", "rerun a scenario and render the frames of a time window", vsss::app::runReplay},
    {"render", "draw frames of a recording as PNG files and a contact sheet", vsss::app::runRender},
    {"bt", "validate and run behavior trees (BehaviorTree.CPP v4 XML)", vsss::app::runBt},
    {"serve", "serve a game over the league's protocols (FIRASim, VSSReferee)",
     vsss::app::runServe},
    {"play", "play one team as a FIRASim/VSSReferee client", vsss::app::runPlay},
    {"referee", "referee a FIRASim game with our automatic referee (as VSSReferee)",
     vsss::app::runReferee},
    {"calibrate", "replay FIRASim traces in our world; compare figures, fit the physics",
     vsss::app::runCalibrate},
    {"stats", "game statistics of recordings or FIRASim frames logs", vsss::app::runStats},
    {"fairness", "play policies against themselves: does a colour or a side win?",
     vsss::app::runFairness},
};

void printUsage(std::ostream& out) {
  out << "vsss: deterministic VSSS simulator, behavior-tree coach and regression runner\n\n"
         "usage: vsss <command> [options]   (vsss <command> --help for its options)\n"
         "       vsss --version                 (version, commit, build type)\n\n"
         "commands:\n";
  for (const auto& c : kSubcommands) {
    out << "  " << c.name << std::string(12 - c.name.size(), ' ') << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(std::cerr);
    return vsss::app::kExitBadInput;
  }
  const std::string_view word = argv[1];
  if (word == "-h" || word == "--help" || word == "help") {
    printUsage(std::cout);
    return vsss::app::kExitOk;
  }
  if (word == "--version" || word == "version") {
    std::cout << "vsss " << vsss::app::buildVersion() << "\n";
    return vsss::app::kExitOk;
  }
  for (const auto& c : kSubcommands) {
    if (c.name == word) return c.run(argc - 1, argv + 1);
  }
  std::cerr << "vsss: error: unknown command '" << word << "'\n\n";
  printUsage(std::cerr);
  return vsss::app::kExitBadInput;
}
