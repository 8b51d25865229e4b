// vsss fairness: each policy against itself; how much the world favours a colour or a side.
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/fairness.h"
#include "vsss/app/input.h"
#include "vsss/app/physics.h"
#include "vsss/app/plugin.h"
#include "vsss/app/policies.h"
#include "vsss/app/tournament.h"

namespace vsss::app {

int runFairness(int argc, char** argv) {
  return guarded("fairness", [&] {
    cxxopts::Options options("vsss fairness",
                             "Play each policy against itself and print, per colour and per "
                             "side, the mean difference between the teams with its 95 % "
                             "interval (docs/TOURNAMENT.md, Fairness)");
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const auto text = [] { return cxxopts::value<std::string>(); };
    options.add_options()("policies", "Comma-separated policies, each playing itself",
                          text()->default_value("bt,fsm,chaser"))(
        "games", "Games per policy, 2..100000", text()->default_value("200"))(
        "seed", "Seed; every policy plays the same game seeds", text()->default_value("1"))(
        "jobs", "Games played at once, 1..256", text()->default_value(std::to_string(cores)))(
        "duration", "Seconds of play per game (two halves), in (0, 1200]",
        text()->default_value("600"))("physics", kPhysicsHelp, text()->default_value("firasim"))(
        "from",
        "Instead of playing: comma-separated directories of `vsss tournament` runs of a policy "
        "against itself (an interrupted run counts the games it finished)",
        text());
    addPluginOption(options);
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    loadPlugins(args);

    std::vector<FairnessTable> tables;
    if (args.count("from")) {
      for (const char* other : {"policies", "games", "seed", "duration", "physics"}) {
        if (args.count(other)) {
          throw UsageError(std::string("--from reads finished games: --") + other +
                           " cannot be given with it");
        }
      }
      for (const std::string& dir : splitPolicyList(args["from"].as<std::string>(), "--from")) {
        const TournamentDir t = readTournament(dir, true);
        if (t.settings.first != t.settings.second) {
          throw UsageError("--from " + dir + ": a tournament of " + t.settings.first + " vs " +
                           t.settings.second + ", not a policy against itself");
        }
        tables.push_back(fairnessTable(t.settings.first, t.games));
      }
    } else {
      TournamentSettings base;
      base.games = static_cast<int>(flagWhole(args, "games", 2, limits::kMaxGames, "games"));
      base.seed = flagSeed(args, "seed");
      base.duration = flagNumber(args, "duration", limits::kGameSeconds);
      base.physics = args["physics"].as<std::string>();
      const int jobs = static_cast<int>(flagWhole(args, "jobs", 1, limits::kMaxJobs, "threads"));
      std::vector<TournamentSettings> runs;
      for (const std::string& policy :
           splitPolicyList(args["policies"].as<std::string>(), "--policies")) {
        TournamentSettings s = base;
        s.first = s.second = policy;
        validate(s);  // every policy before any game
        runs.push_back(s);
      }
      for (const TournamentSettings& s : runs) {
        std::fprintf(stderr, "vsss fairness: %s against itself, %d games\n", s.first.c_str(),
                     s.games);
        const auto games = playGames(s, shardGames(s.games, Shard{}), jobs);
        tables.push_back(fairnessTable(s.first, games));
      }
    }
    std::cout << fairnessMarkdown(tables);
    return kExitOk;
  });
}

}  // namespace vsss::app
