// vsss merge: combines the shard directories of one tournament into what a single run writes.
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/tournament.h"

namespace vsss::app {

int runMerge(int argc, char** argv) {
  return guarded("merge", [&] {
    cxxopts::Options options("vsss merge",
                             "Merge tournament shards (vsss tournament --shard K/N) into one "
                             "directory");
    options.positional_help("DIR...");
    options.add_options()("out", "Output directory",
                          cxxopts::value<std::string>()->default_value("merged"))(
        "force", "Replace another tournament's files in --out")(
        "dirs", "Shard directories", cxxopts::value<std::vector<std::string>>());
    options.parse_positional({"dirs"});
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    if (!args.count("dirs")) throw UsageError("give the shard directories to merge");
    const auto dirs = args["dirs"].as<std::vector<std::string>>();
    const std::string out = args["out"].as<std::string>();

    std::vector<TournamentDir> shards;
    for (const auto& dir : dirs) {
      std::error_code ec;
      if (std::filesystem::exists(out) && std::filesystem::equivalent(dir, out, ec)) {
        throw UsageError("--out " + out + " is one of the shards; choose another directory");
      }
      shards.push_back(readTournament(dir));
    }
    const TournamentDir merged = mergeShards(shards);
    const OutputLock lock(out, "--out");  // a second merge or tournament into --out waits
    OutputDir dir(out, "--out", kTournamentFiles, args.count("force") > 0);
    writeTournament(dir.staging().string(), merged.settings, merged.shard, merged.games,
                    std::nullopt);
    dir.commit();
    std::cout << "merged " << shards.size() << " shard(s) into " << out << ": "
              << summaryLine(merged.settings, summarize(merged.games)) << "\n";
    return kExitOk;
  });
}

}  // namespace vsss::app
