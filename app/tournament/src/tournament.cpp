// Planning and playing a tournament's games; one game's record as a line of games.jsonl.
#include "vsss/app/tournament.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/physics.h"
#include "vsss/app/policies.h"
#include "vsss/sim/physics_profiles.h"

namespace vsss::app {

namespace {

using Json = nlohmann::ordered_json;

sim::Team teamFromString(const std::string& s) {
  if (s == "blue") return sim::Team::Blue;
  if (s == "yellow") return sim::Team::Yellow;
  throw std::invalid_argument("unknown team '" + s + "'");
}

std::string colour(sim::Team t) {
  return std::string(sim::toString(t));
}

// Full-width hex, as `vsss match` prints the state hash.
std::string hex64(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, v);
  return text;
}

std::uint64_t parseHex64(const std::string& s) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 16);
  if (ec != std::errc() || end != s.data() + s.size() || s.size() != 16) {
    throw std::invalid_argument("bad hash '" + s + "'");
  }
  return v;
}

FoulCounts countFouls(const std::vector<sim::CommandRecord>& commands) {
  FoulCounts f;
  for (const auto& c : commands) {
    switch (c.command.foul) {
      case sim::Foul::PenaltyKick:
        if (c.command.team) ++f.penalty_kicks[sim::index(*c.command.team)];
        break;
      case sim::Foul::GoalKick:
        if (c.command.team) ++f.goal_kicks[sim::index(*c.command.team)];
        break;
      case sim::Foul::FreeBall:
        ++f.free_balls;
        break;
      default:
        break;
    }
  }
  return f;
}

Json byColour(const std::array<int, sim::kTeams>& v) {
  return {{"blue", v[0]}, {"yellow", v[1]}};
}

std::array<int, sim::kTeams> byColourFrom(const Json& j) {
  return {j.at("blue").get<int>(), j.at("yellow").get<int>()};
}

Json countersJson(const sim::PolicyCounters& c) {
  return {{"moves_while_stopped", c.moves_while_stopped},
          {"placements_proposed", c.placements_proposed},
          {"placements_rejected", c.placements_rejected},
          {"fouls_conceded", c.fouls_conceded}};
}

sim::PolicyCounters countersFrom(const Json& j) {
  return {j.at("moves_while_stopped").get<int>(), j.at("placements_proposed").get<int>(),
          j.at("placements_rejected").get<int>(), j.at("fouls_conceded").get<int>()};
}

Json teamStatsJson(const sim::TeamStatistics& t) {
  return {{"shots_on_target", t.shots_on_target},
          {"saves", t.saves},
          {"possession", t.possession},
          {"robot_speed_sum", t.robot_speed_sum},
          {"own_third", t.own_third}};
}

sim::TeamStatistics teamStatsFrom(const Json& j) {
  return {j.at("shots_on_target").get<int>(), j.at("saves").get<int>(),
          j.at("possession").get<double>(), j.at("robot_speed_sum").get<double>(),
          j.at("own_third").get<double>()};
}

Json statsJson(const sim::MatchStatistics& m) {
  return {{"ticks", m.ticks},
          {"play_ticks", m.play_ticks},
          {"dt", m.dt},
          {"ball_speed_sum", m.ball_speed_sum},
          {"middle_third", m.middle_third},
          {"blue", teamStatsJson(m.team[0])},
          {"yellow", teamStatsJson(m.team[1])}};
}

sim::MatchStatistics statsFrom(const Json& j) {
  sim::MatchStatistics m;
  m.ticks = j.at("ticks").get<std::int64_t>();
  m.play_ticks = j.at("play_ticks").get<std::int64_t>();
  m.dt = j.at("dt").get<double>();
  m.ball_speed_sum = j.at("ball_speed_sum").get<double>();
  m.middle_third = j.at("middle_third").get<double>();
  m.team = {teamStatsFrom(j.at("blue")), teamStatsFrom(j.at("yellow"))};
  return m;
}

}  // namespace

void validate(TournamentSettings& s) {
  s.first_info = describePolicy(s.first);  // throws UsageError naming the known policies
  s.second_info = describePolicy(s.second);
  if (s.games < 1) throw UsageError("--games must be >= 1");
  if (!(s.duration > 0.0)) throw UsageError("--duration must be > 0");
  if (!(s.vision_noise >= 0.0)) throw UsageError("--vision-noise must be >= 0");
  if (!(s.heading_noise >= 0.0)) throw UsageError("--heading-noise must be >= 0");
  s.loaded_physics = loadPhysicsOnce(s.physics);  // PhysicsError: the profile or file:line
  if (!sim::namedProfile(s.physics)) smokeRunPhysics(s.loaded_physics.config);
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](std::string_view part) {
    int v = -1;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) {
      throw UsageError("--shard must be K/N with 0 <= K < N <= 100000, got '" + text + "'");
    }
    return v;
  };
  if (slash == std::string::npos) {
    throw UsageError("--shard must be K/N with 0 <= K < N <= 100000, got '" + text + "'");
  }
  const std::string_view all(text);
  const Shard shard{number(all.substr(0, slash)), number(all.substr(slash + 1))};
  if (shard.count < 1 || shard.count > limits::kMaxGames || shard.index < 0 ||
      shard.index >= shard.count) {
    throw UsageError("--shard must be K/N with 0 <= K < N <= 100000, got '" + text + "'");
  }
  return shard;
}

std::vector<int> shardGames(int games, const Shard& shard) {
  std::vector<int> out;
  for (int i = shard.index; i < games; i += shard.count) out.push_back(i);
  return out;
}

std::uint64_t gameSeed(std::uint64_t tournament_seed, int index) {
  std::uint64_t z =
      tournament_seed + (static_cast<std::uint64_t>(index) + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

GamePlan planGame(const TournamentSettings& s, int index) {
  GamePlan p;
  p.index = index;
  p.seed = gameSeed(s.seed, index);
  p.first_colour = index % 2 == 0 ? sim::Team::Blue : sim::Team::Yellow;
  p.first_left = (index / 2) % 2 == 0 ? sim::Team::Blue : sim::Team::Yellow;
  p.first_kickoff = sim::drawFirstKickoff(p.seed);
  return p;
}

sim::MatchConfig matchConfig(const TournamentSettings& s, const GamePlan& plan) {
  sim::MatchConfig c;
  c.seed = plan.seed;
  c.first_left = plan.first_left;
  c.first_kickoff = plan.first_kickoff;
  c.referee.half_duration = s.duration / 2.0;
  c.vision.position_sd = s.vision_noise;
  c.vision.heading_sd = s.heading_noise;
  c.sim = s.loaded_physics.id.empty() ? loadPhysics(s.physics) : s.loaded_physics.config;
  return c;
}

GameRecord playGame(const TournamentSettings& s, const GamePlan& plan) {
  GameRecord g;
  g.plan = plan;
  const bool first_blue = plan.first_colour == sim::Team::Blue;
  g.blue = first_blue ? s.first : s.second;
  g.yellow = first_blue ? s.second : s.first;
  const PolicyInfo& blue = first_blue ? s.first_info : s.second_info;
  const PolicyInfo& yellow = first_blue ? s.second_info : s.first_info;
  g.tree = {blue.tree, yellow.tree};
  g.tree_hash = {blue.tree_hash, yellow.tree_hash};
  const sim::MatchConfig config = matchConfig(s, plan);
  sim::Match match(config, makePolicy(g.blue), makePolicy(g.yellow));
  const sim::MatchResult r = match.run();
  g.score = r.score;
  g.goals = r.goals;
  g.fouls = countFouls(r.commands);
  g.counters = r.counters;
  g.ticks = r.ticks;
  g.time = r.time;
  g.finished = r.finished;
  g.final_hash = r.final_hash;
  g.stats = r.statistics;
  g.physics = sim::describePhysics(config.sim);
  return g;
}

std::vector<GameRecord> playGames(const TournamentSettings& s, const std::vector<int>& indices,
                                  int jobs, const GameDone& done, const std::atomic<bool>* stop) {
  if (jobs < 1) throw std::invalid_argument("jobs must be >= 1");
  std::vector<GameRecord> out(indices.size());
  const std::size_t n = indices.size();
  // Workers take the next unplayed position; each writes only its own slot, so the result is the
  // same for any number of threads.
  std::size_t next = 0;  // the next position to play, taken under `mutex`
  bool stopped = false;  // `*stop` was seen: no position is taken after that
  std::mutex mutex;      // guards `next`, `stopped`, `failure` and serialises `done`
  std::exception_ptr failure;
  auto take = [&] {
    const std::lock_guard lock(mutex);
    if (stop != nullptr && stop->load()) stopped = true;
    return stopped || next >= n ? n : next++;
  };
  auto worker = [&] {
    for (std::size_t k = take(); k < n; k = take()) {
      try {
        GameRecord g = playGame(s, planGame(s, indices[k]));
        const std::lock_guard lock(mutex);
        out[k] = std::move(g);
        if (done) done(out[k]);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = n;  // the others stop after their current game
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(jobs), n);
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  }
  if (failure) std::rethrow_exception(failure);
  out.resize(next);  // every position taken was played: all of them, or the prefix before a stop
  return out;
}

std::string gameToJson(const GameRecord& g) {
  Json goals = Json::array();
  for (const auto& goal : g.goals) {
    goals.push_back({{"team", colour(goal.scorer)},
                     {"half", static_cast<int>(goal.half)},
                     {"time", goal.half_time},
                     {"tick", goal.tick},
                     {"annulled", goal.annulled}});
  }
  const Json j = {
      {"game", g.plan.index},
      {"seed", g.plan.seed},
      {"blue", g.blue},
      {"yellow", g.yellow},
      {"first_colour", colour(g.plan.first_colour)},
      {"first_left", colour(g.plan.first_left)},
      {"first_kickoff", colour(g.plan.first_kickoff)},
      {"score", {{"blue", g.score.blue}, {"yellow", g.score.yellow}}},
      {"difference", g.difference()},
      {"goals", goals},
      {"fouls",
       {{"penalty_kick", byColour(g.fouls.penalty_kicks)},
        {"goal_kick", byColour(g.fouls.goal_kicks)},
        {"free_ball", g.fouls.free_balls}}},
      {"counters",
       {{"blue", countersJson(g.counters[0])}, {"yellow", countersJson(g.counters[1])}}},
      {"ticks", g.ticks},
      {"time", g.time},
      {"finished", g.finished},
      {"hash", hex64(g.final_hash)},
      {"stats", statsJson(g.stats)},
      {"physics", g.physics},
  };
  Json out = j;
  Json trees = Json::object();
  for (int c = 0; c < sim::kTeams; ++c) {
    if (g.tree[c].empty()) continue;
    trees[c == 0 ? "blue" : "yellow"] = {{"file", g.tree[c]}, {"hash", g.tree_hash[c]}};
  }
  if (!trees.empty()) out["trees"] = trees;
  return out.dump();
}

GameRecord gameFromJson(const std::string& line) {
  try {
    const Json j = Json::parse(line);
    GameRecord g;
    g.plan.index = j.at("game").get<int>();
    g.plan.seed = j.at("seed").get<std::uint64_t>();
    g.plan.first_colour = teamFromString(j.at("first_colour").get<std::string>());
    g.plan.first_left = teamFromString(j.at("first_left").get<std::string>());
    g.plan.first_kickoff = teamFromString(j.at("first_kickoff").get<std::string>());
    g.blue = j.at("blue").get<std::string>();
    g.yellow = j.at("yellow").get<std::string>();
    g.score = {j.at("score").at("blue").get<int>(), j.at("score").at("yellow").get<int>()};
    for (const auto& goal : j.at("goals")) {
      const int half = goal.at("half").get<int>();
      if (half < 0 || half > static_cast<int>(sim::Half::PenaltyShootouts)) {
        throw std::invalid_argument("bad half " + std::to_string(half));
      }
      g.goals.push_back({teamFromString(goal.at("team").get<std::string>()),
                         static_cast<sim::Half>(half), goal.at("time").get<double>(),
                         goal.at("tick").get<std::int64_t>(), goal.at("annulled").get<bool>()});
    }
    const Json& fouls = j.at("fouls");
    g.fouls.penalty_kicks = byColourFrom(fouls.at("penalty_kick"));
    g.fouls.goal_kicks = byColourFrom(fouls.at("goal_kick"));
    g.fouls.free_balls = fouls.at("free_ball").get<int>();
    g.counters = {countersFrom(j.at("counters").at("blue")),
                  countersFrom(j.at("counters").at("yellow"))};
    g.ticks = j.at("ticks").get<std::int64_t>();
    g.time = j.at("time").get<double>();
    g.finished = j.at("finished").get<bool>();
    g.final_hash = parseHex64(j.at("hash").get<std::string>());
    if (j.contains("stats")) g.stats = statsFrom(j.at("stats"));
    if (j.contains("trees")) {
      for (const auto& [key, tree] : j.at("trees").items()) {
        const int c = sim::index(teamFromString(key));
        g.tree[c] = tree.at("file").get<std::string>();
        g.tree_hash[c] = tree.at("hash").get<std::string>();
      }
    }
    g.physics = j.value("physics", std::string());
    if (j.at("difference").get<int>() != g.difference()) {
      throw std::invalid_argument("'difference' disagrees with the score");
    }
    return g;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace vsss::app
