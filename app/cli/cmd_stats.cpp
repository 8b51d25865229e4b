// vsss stats: the game statistics of played games, from our recordings or FIRASim frames logs.
#include <cstdio>
#include <string>
#include <vector>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/game_stats.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/physics.h"
#include "vsss/app/text_file.h"

namespace vsss::app {

int runStats(int argc, char** argv) {
  return guarded("stats", [&] {
    cxxopts::Options options(
        "vsss stats",
        "Game statistics (goals, shots, saves, restarts, speeds, where the ball was) of recordings "
        "(.rec) or FIRASim frames logs (frames.csv or .csv.xz with referee.txt beside it)");
    options.positional_help("GAME...");
    options.add_options()("games", "Recordings or frames logs",
                          cxxopts::value<std::vector<std::string>>())(
        "physics", "Sizes of robots and ball: a profile (firasim, real-robot) or a YAML file",
        cxxopts::value<std::string>()->default_value("firasim"))(
        "json", "Also write the statistics as JSON to this file", cxxopts::value<std::string>())(
        "quiet", "Print only the whole set, not a line per game");
    options.parse_positional({"games"});
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    if (!args.count("games")) throw UsageError("no game given (a .rec or a frames .csv/.csv.xz)");
    const sim::SimConfig config = loadPhysics(args["physics"].as<std::string>());
    std::optional<OutputFile> json;
    if (args.count("json")) json.emplace(args["json"].as<std::string>(), "--json");
    std::vector<GameStats> games;
    for (const std::string& path : args["games"].as<std::vector<std::string>>()) {
      games.push_back(gameStats(readGameLog(path), config));
    }
    const GameStats all = combine(games);
    std::string text = statsText(games, all);
    if (args.count("quiet")) text = text.substr(text.find("\n\n") + 1);
    std::fputs(text.c_str(), stdout);
    if (json) {
      writeTextFile(json->temporary(), statsJson(games, all));
      json->commit();
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
