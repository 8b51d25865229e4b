// A tournament directory: the manifest and games.jsonl, read back and merged from shards.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/policies.h"
#include "vsss/app/text_file.h"
#include "vsss/app/tournament.h"
#include "vsss/app/version.h"

namespace vsss::app {

namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kManifestFormat = "vsss-tournament/1";

// What a spec stood for; only the BT coaches have a tree.
Json infoJson(const PolicyInfo& p) {
  Json j = {{"spec", p.spec}, {"name", p.name}, {"variant", p.variant}, {"coached", p.coached}};
  if (!p.tree.empty()) {
    j["tree"] = p.tree;
    j["tree_hash"] = p.tree_hash;
  }
  return j;
}

PolicyInfo infoFrom(const Json& j) {
  PolicyInfo p;
  p.spec = j.at("spec").get<std::string>();
  p.name = j.at("name").get<std::string>();
  p.variant = j.at("variant").get<std::string>();
  p.coached = j.at("coached").get<bool>();
  if (j.contains("tree")) {
    p.tree = j.at("tree").get<std::string>();
    p.tree_hash = j.at("tree_hash").get<std::string>();
  }
  return p;
}

Json settingsJson(const TournamentSettings& s) {
  return {{"first", s.first},
          {"second", s.second},
          {"games", s.games},
          {"seed", s.seed},
          {"duration", s.duration},
          {"vision_noise", s.vision_noise},
          {"heading_noise", s.heading_noise},
          {"first_policy", infoJson(s.first_info)},
          {"second_policy", infoJson(s.second_info)},
          {"physics", s.physics},
          {"physics_id", s.loaded_physics.id}};
}

// Strict fields: nlohmann's get<int>() narrows 4294967300 to 4 and 4.7 to 4; these do not.
std::int64_t wholeAt(const Json& j, const char* key, std::int64_t lo, std::int64_t hi) {
  const Json& v = j.at(key);
  const bool whole =
      v.is_number_integer() &&
      (!v.is_number_unsigned() || v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi));
  if (!whole || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi) {
    throw std::invalid_argument("'" + std::string(key) + "' is " + v.dump() +
                                ", not a whole number in " + std::to_string(lo) + ".." +
                                std::to_string(hi));
  }
  return v.get<std::int64_t>();
}

double numberAt(const Json& j, const char* key, const NumberRange& range) {
  const Json& v = j.at(key);
  const double x = v.is_number() ? v.get<double>() : std::nan("");
  const bool inside = (range.above ? x > range.lo : x >= range.lo) && x <= range.hi;
  if (!v.is_number() || !inside) {
    throw std::invalid_argument("'" + std::string(key) + "' is " + v.dump() + ", not a number " +
                                describe(range));
  }
  return x;
}

std::string policyAt(const Json& j, const char* key) {
  const std::string spec = j.at(key).get<std::string>();
  const std::string name = spec.substr(0, spec.find(':'));  // a variant follows a colon
  const auto names = policyNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw std::invalid_argument("'" + std::string(key) + "' names an unknown policy '" + spec +
                                "'");
  }
  return spec;
}

TournamentSettings settingsFrom(const Json& j) {
  TournamentSettings s;
  s.first = policyAt(j, "first");
  s.second = policyAt(j, "second");
  s.games = static_cast<int>(wholeAt(j, "games", 1, limits::kMaxGames));
  if (!j.at("seed").is_number_unsigned()) {
    throw std::invalid_argument("'seed' is " + j.at("seed").dump() +
                                ", not a whole number in 0..18446744073709551615");
  }
  s.seed = j.at("seed").get<std::uint64_t>();
  s.duration = numberAt(j, "duration", limits::kGameSeconds);
  s.vision_noise = numberAt(j, "vision_noise", limits::kVisionNoise);
  s.heading_noise = numberAt(j, "heading_noise", limits::kHeadingNoise);
  if (j.contains("first_policy")) s.first_info = infoFrom(j.at("first_policy"));
  if (j.contains("second_policy")) s.second_info = infoFrom(j.at("second_policy"));
  s.physics = j.value("physics", std::string("firasim"));
  s.loaded_physics.id = j.value("physics_id", std::string());
  return s;
}

// Parses JSON refusing a key given twice in one object (nlohmann keeps the last silently).
Json parseStrict(const std::string& text) {
  std::vector<std::set<std::string>> open;  // the keys seen in each enclosing object
  return Json::parse(text, [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) open.emplace_back();
    if (event == Json::parse_event_t::object_end && !open.empty()) open.pop_back();
    if (event == Json::parse_event_t::key && !open.empty() &&
        !open.back().insert(parsed.get<std::string>()).second) {
      throw std::invalid_argument("duplicate key '" + parsed.get<std::string>() + "'");
    }
    return true;
  });
}

std::string shardText(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace

void writeTournamentGames(const std::string& dir, const TournamentSettings& s, const Shard& shard,
                          const std::vector<GameRecord>& games) {
  const std::filesystem::path out(dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw EnvironmentError("cannot create " + dir + ": " + ec.message());
  const Json manifest = {{"format", kManifestFormat},
                         {"vsss", std::string(buildVersion())},  // not checked on resume
                         {"settings", settingsJson(s)},
                         {"shard", {{"index", shard.index}, {"count", shard.count}}},
                         {"games_here", games.size()}};
  std::string lines;
  for (const auto& g : games) lines += gameToJson(g) + "\n";
  writeTextFile(out / "games.jsonl", lines);
  writeTextFile(out / "tournament.json", manifest.dump(2) + "\n");
}

void writeTournament(const std::string& dir, const TournamentSettings& s, const Shard& shard,
                     const std::vector<GameRecord>& games, const std::optional<RunInfo>& run) {
  writeTournamentGames(dir, s, shard, games);
  writeTournamentReport(dir, s, shard, games, run);
}

namespace {

// One line of games.jsonl that must be the next game of `t`'s shard, planned from its settings
// and played with its trees and physics.
GameRecord checkedGame(const std::string& line, const TournamentDir& t,
                       const std::vector<int>& expected) {
  GameRecord g = gameFromJson(line);
  const std::size_t k = t.games.size();
  const std::string game = "game " + std::to_string(g.plan.index);
  if (k >= expected.size() || g.plan.index != expected[k]) {
    throw std::invalid_argument(game + " does not belong here (shard " + shardText(t.shard) + ")");
  }
  if (!(g.plan == planGame(t.settings, g.plan.index))) {
    throw std::invalid_argument(game + " was not planned from this manifest's settings");
  }
  const bool first_blue = g.plan.first_colour == sim::Team::Blue;
  for (int c = 0; c < sim::kTeams; ++c) {
    const PolicyInfo& info =
        (c == 0) == first_blue ? t.settings.first_info : t.settings.second_info;
    if (g.tree_hash[c] != info.tree_hash) {
      throw std::invalid_argument(game + " was played with tree hash " + g.tree_hash[c] +
                                  ", not the manifest's " + info.tree + " (hash " + info.tree_hash +
                                  ")");
    }
  }
  const std::string& physics = t.settings.loaded_physics.id;
  if (!physics.empty() && g.physics != physics) {
    throw std::invalid_argument(game + " was played with physics " + g.physics +
                                ", not the manifest's " + physics);
  }
  return g;
}

}  // namespace

TournamentDir readTournament(const std::string& dir, bool allow_partial) {
  const std::filesystem::path in(dir);
  const std::string manifest_path = (in / "tournament.json").string();
  TournamentDir t;
  t.path = dir;
  std::size_t games_here = 0;
  {
    std::string text;
    try {
      text = readInputFile(manifest_path, kMaxManifestBytes);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(e.what()) + " (not a tournament directory?)");
    }
    try {
      const Json j = parseStrict(text);
      if (j.at("format").get<std::string>() != kManifestFormat) {
        throw std::invalid_argument("unknown format '" + j.at("format").get<std::string>() + "'");
      }
      t.settings = settingsFrom(j.at("settings"));
      const Json& shard = j.at("shard");
      t.shard = {static_cast<int>(wholeAt(shard, "index", 0, limits::kMaxGames - 1)),
                 static_cast<int>(wholeAt(shard, "count", 1, limits::kMaxGames))};
      games_here = static_cast<std::size_t>(wholeAt(j, "games_here", 0, limits::kMaxGames));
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

  const std::vector<int> expected = shardGames(t.settings.games, t.shard);
  if (games_here > expected.size()) {
    throw std::invalid_argument(manifest_path + ": games_here " + std::to_string(games_here) +
                                " is more than the " + std::to_string(expected.size()) +
                                " games of shard " + shardText(t.shard));
  }
  const std::string games_path = (in / "games.jsonl").string();
  const std::string text = readInputFile(games_path, kMaxGamesBytes);
  std::istringstream file(text);
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    const std::string where = games_path + ":" + std::to_string(number);
    // A last line without its newline is a write that a kill cut short: not a game yet.
    if (allow_partial && file.eof() && !text.ends_with('\n')) break;
    try {
      t.games.push_back(checkedGame(line, t, expected));
    } catch (const std::invalid_argument& e) {
      if (!allow_partial) throw std::invalid_argument(where + ": " + e.what());
      t.damage = where + ": " + e.what();  // the games before it are the valid prefix
      break;
    }
  }
  // A running tournament appends each finished game after the manifest's games_here.
  if (allow_partial && t.damage.empty() && t.games.size() > games_here) games_here = t.games.size();
  if (allow_partial && t.damage.empty() && t.games.size() < games_here) {
    t.damage = games_path + ": " + std::to_string(t.games.size()) + " of " +
               std::to_string(games_here) + " games the manifest says are here";
  }
  if (t.games.size() != games_here && t.damage.empty()) {
    throw std::invalid_argument(games_path + ": " + std::to_string(t.games.size()) + " of " +
                                std::to_string(games_here) + " games the manifest says are here");
  }
  if (t.games.size() != expected.size() && !allow_partial) {
    throw std::invalid_argument(
        dir + ": an interrupted run, " + std::to_string(t.games.size()) + " of " +
        std::to_string(expected.size()) +
        " games; rerun its vsss tournament command with the same --out to finish it");
  }
  return t;
}

std::string settingsDifference(const TournamentSettings& a, const TournamentSettings& b) {
  if (a.loaded_physics.id != b.loaded_physics.id) {
    return "physics " + (a.loaded_physics.id.empty() ? "unknown" : a.loaded_physics.id) +
           " against " + (b.loaded_physics.id.empty() ? "unknown" : b.loaded_physics.id);
  }
  const std::pair<const PolicyInfo*, const PolicyInfo*> infos[] = {
      {&a.first_info, &b.first_info}, {&a.second_info, &b.second_info}};
  for (const auto& [x, y] : infos) {
    if (x->spec == y->spec && x->tree_hash != y->tree_hash) {
      return "tree " + x->tree + " hash " + x->tree_hash + " against " + y->tree + " hash " +
             y->tree_hash + ": the file changed";
    }
  }
  if (a.games != b.games) {
    return std::to_string(a.games) + " games against " + std::to_string(b.games);
  }
  return "different policies, seed or settings";
}

TournamentDir mergeShards(const std::vector<TournamentDir>& shards) {
  if (shards.empty()) throw std::invalid_argument("nothing to merge");
  const TournamentDir& head = shards.front();
  std::set<int> seen;
  for (const auto& s : shards) {
    if (!(s.settings == head.settings)) {
      throw std::invalid_argument(s.path + " is from another tournament than " + head.path + " (" +
                                  settingsDifference(head.settings, s.settings) + ")");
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
