// A tournament directory: the manifest and games.jsonl, read back and merged from shards.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "vsss/app/text_file.h"
#include "vsss/app/tournament.h"

namespace vsss::app {

namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kManifestFormat = "vsss-tournament/1";

Json settingsJson(const TournamentSettings& s) {
  return {{"first", s.first},
          {"second", s.second},
          {"games", s.games},
          {"seed", s.seed},
          {"duration", s.duration},
          {"vision_noise", s.vision_noise},
          {"heading_noise", s.heading_noise},
          {"physics", s.physics}};
}

TournamentSettings settingsFrom(const Json& j) {
  TournamentSettings s;
  s.first = j.at("first").get<std::string>();
  s.second = j.at("second").get<std::string>();
  s.games = j.at("games").get<int>();
  s.seed = j.at("seed").get<std::uint64_t>();
  s.duration = j.at("duration").get<double>();
  s.vision_noise = j.at("vision_noise").get<double>();
  s.heading_noise = j.at("heading_noise").get<double>();
  s.physics = j.value("physics", std::string("firasim"));
  return s;
}

std::string shardText(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace

void writeTournament(const std::string& dir, const TournamentSettings& s, const Shard& shard,
                     const std::vector<GameRecord>& games, const std::optional<RunInfo>& run) {
  const std::filesystem::path out(dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  const Json manifest = {{"format", kManifestFormat},
                         {"settings", settingsJson(s)},
                         {"shard", {{"index", shard.index}, {"count", shard.count}}},
                         {"games_here", games.size()}};
  writeTextFile(out / "tournament.json", manifest.dump(2) + "\n");
  std::string lines;
  for (const auto& g : games) lines += gameToJson(g) + "\n";
  writeTextFile(out / "games.jsonl", lines);
  writeTournamentReport(dir, s, shard, games, run);
}

TournamentDir readTournament(const std::string& dir) {
  const std::filesystem::path in(dir);
  const std::string manifest_path = (in / "tournament.json").string();
  TournamentDir t;
  t.path = dir;
  {
    std::ifstream file(manifest_path);
    if (!file) throw std::invalid_argument(manifest_path + ": cannot read (not a tournament?)");
    try {
      const Json j = Json::parse(file);
      if (j.at("format").get<std::string>() != kManifestFormat) {
        throw std::invalid_argument("unknown format '" + j.at("format").get<std::string>() + "'");
      }
      t.settings = settingsFrom(j.at("settings"));
      t.shard = {j.at("shard").at("index").get<int>(), j.at("shard").at("count").get<int>()};
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(manifest_path + ": " + e.what());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(manifest_path + ": " + e.what());
    }
    if (t.shard.count < 1 || t.shard.index < 0 || t.shard.index >= t.shard.count ||
        t.settings.games < 1) {
      throw std::invalid_argument(manifest_path + ": bad shard or game count");
    }
  }

  const std::string games_path = (in / "games.jsonl").string();
  std::ifstream file(games_path);
  if (!file) throw std::invalid_argument(games_path + ": cannot read");
  const std::vector<int> expected = shardGames(t.settings.games, t.shard);
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    const std::string where = games_path + ":" + std::to_string(number);
    GameRecord g;
    try {
      g = gameFromJson(line);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
    const std::size_t k = t.games.size();
    if (k >= expected.size() || g.plan.index != expected[k]) {
      throw std::invalid_argument(where + ": game " + std::to_string(g.plan.index) +
                                  " does not belong here (shard " + shardText(t.shard) + ")");
    }
    if (!(g.plan == planGame(t.settings, g.plan.index))) {
      throw std::invalid_argument(where + ": game " + std::to_string(g.plan.index) +
                                  " was not planned from this manifest's settings");
    }
    t.games.push_back(std::move(g));
  }
  if (t.games.size() != expected.size()) {
    throw std::invalid_argument(games_path + ": " + std::to_string(t.games.size()) + " of " +
                                std::to_string(expected.size()) + " games (an unfinished shard?)");
  }
  return t;
}

TournamentDir mergeShards(const std::vector<TournamentDir>& shards) {
  if (shards.empty()) throw std::invalid_argument("nothing to merge");
  const TournamentDir& head = shards.front();
  std::set<int> seen;
  for (const auto& s : shards) {
    if (!(s.settings == head.settings)) {
      throw std::invalid_argument(s.path + " is from another tournament than " + head.path +
                                  " (different policies, seed or settings)");
    }
    if (s.shard.count != head.shard.count) {
      throw std::invalid_argument(s.path + " is shard " + shardText(s.shard) + " but " + head.path +
                                  " is shard " + shardText(head.shard) +
                                  ": the shards split the tournament differently");
    }
    if (!seen.insert(s.shard.index).second) {
      throw std::invalid_argument(s.path + ": shard " + shardText(s.shard) +
                                  " is given twice (overlapping shards)");
    }
  }
  std::string missing;
  for (int k = 0; k < head.shard.count; ++k) {
    if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing.empty()) {
    throw std::invalid_argument("missing shard(s) " + missing + " of " +
                                std::to_string(head.shard.count));
  }
  TournamentDir merged{"", head.settings, Shard{0, 1}, {}};
  for (const auto& s : shards)
    merged.games.insert(merged.games.end(), s.games.begin(), s.games.end());
  std::sort(merged.games.begin(), merged.games.end(),
            [](const GameRecord& x, const GameRecord& y) { return x.plan.index < y.plan.index; });
  return merged;
}

}  // namespace vsss::app
