// vsss tournament: many games between two policies in parallel, with statistics and a report.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/policies.h"
#include "vsss/app/stats.h"
#include "vsss/app/tournament.h"

namespace vsss::app {

namespace {

using Clock = std::chrono::steady_clock;  // progress and timing only, never results

std::string duration(double seconds) {
  if (!(seconds >= 0.0)) return "--";
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

// Games done, ETA and the running score. On a terminal one line is redrawn after every game;
// elsewhere (CI, pipes) a line is printed every tenth of the games.
class Progress {
 public:
  Progress(const TournamentSettings& s, std::size_t total)
      : s_(s), total_(total), tty_(isatty(STDERR_FILENO) != 0), start_(Clock::now()) {}

  // More games to come (a pilot's rest).
  void expect(std::size_t more) { total_ += more; }

  void operator()(const GameRecord& g) {
    ++done_;
    const int d = g.difference();
    wins_ += d > 0;
    ties_ += d == 0;
    losses_ += d < 0;
    const std::size_t every = std::max<std::size_t>(1, total_ / 10);
    if (tty_) {
      std::fprintf(stderr, "\r%s", line(true).c_str());
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else if (done_ % every == 0 || done_ == total_) {
      std::fprintf(stderr, "vsss tournament: %s\n", line(false).c_str());
    }
    std::fflush(stderr);
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  std::string line(bool bar) const {
    const double t = elapsed();
    const double eta =
        done_ ? t / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
    std::string out;
    if (bar) {
      constexpr std::size_t kWidth = 24;
      const std::size_t filled = kWidth * done_ / total_;
      out = "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] ";
    }
    char text[200];
    std::snprintf(text, sizeof text, "%zu/%zu games  %s %d - %d tie - %d %s  elapsed %s  ETA %s",
                  done_, total_, s_.first.c_str(), wins_, ties_, losses_, s_.second.c_str(),
                  duration(t).c_str(), duration(eta).c_str());
    return out + text + (bar ? "  " : "");
  }

  const TournamentSettings& s_;
  std::size_t total_;
  bool tty_;
  Clock::time_point start_;
  std::size_t done_ = 0;
  int wins_ = 0, ties_ = 0, losses_ = 0;
};

// Fails before any game is played if the results could not be saved.
void prepareOutput(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw UsageError("--out " + dir + ": cannot create the directory" +
                     (ec ? " (" + ec.message() + ")" : ""));
  }
  const auto probe = std::filesystem::path(dir) / "games.jsonl";
  if (!std::ofstream(probe, std::ios::binary)) {
    throw UsageError("--out " + dir + ": cannot write " + probe.string());
  }
}

// `--games N` or `--games auto`: how many games each pairing plays.
struct GameCount {
  int games = 250;  // when fixed
  bool automatic = false;
  double effect = 0.0;       // goals per game to detect (auto)
  std::optional<double> sd;  // the goal difference's sd to plan with; else from a pilot
  int pilot = 40;            // games played first to estimate the sd
  int max_games = 20000;
};

GameCount parseGameCount(const cxxopts::ParseResult& args) {
  GameCount c;
  const std::string text = args["games"].as<std::string>();
  c.pilot = args["pilot"].as<int>();
  c.max_games = args["max-games"].as<int>();
  if (text == "auto") {
    c.automatic = true;
    if (!args.count("effect")) throw UsageError("--games auto needs --effect GOALS");
    c.effect = args["effect"].as<double>();
    if (!(c.effect > 0.0)) throw UsageError("--effect must be > 0 (goals per game)");
    if (args.count("sd")) {
      c.sd = args["sd"].as<double>();
      if (!(*c.sd >= 0.0)) throw UsageError("--sd must be >= 0");
    }
    if (c.pilot < 2) throw UsageError("--pilot must be >= 2");
    if (c.max_games < c.pilot) throw UsageError("--max-games must be >= --pilot");
    return c;
  }
  if (args.count("effect") || args.count("sd")) {
    throw UsageError("--effect and --sd go with --games auto");
  }
  int n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || n < 1) {
    throw UsageError("--games must be a whole number >= 1 or 'auto', not '" + text + "'");
  }
  c.games = n;
  return c;
}

// The games needed for `c.effect` with sd `sd`, within --max-games.
int plannedGames(const GameCount& c, double sd) {
  const auto n = valuesNeeded(c.effect, sd);
  if (!n || *n > c.max_games) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "--games auto: detecting %.3f goals with an sd of %.3f needs %s games, more "
                  "than --max-games %d",
                  c.effect, sd, n ? std::to_string(*n).c_str() : "over 10^8", c.max_games);
    throw UsageError(text);
  }
  return static_cast<int>(*n);
}

struct Played {
  TournamentSettings settings;
  std::vector<GameRecord> games;
  double wall = 0.0;
};

// Plays one pairing; with --games auto, the pilot first and then the rest.
Played playPairing(TournamentSettings s, const GameCount& count, const Shard& shard, int jobs) {
  Played out;
  Progress progress(s, 0);
  auto play = [&](const std::vector<int>& indices) {
    progress.expect(indices.size());
    auto games = playGames(s, indices, jobs, [&](const GameRecord& g) { progress(g); });
    out.games.insert(out.games.end(), games.begin(), games.end());
  };
  if (count.automatic) {
    double sd = 0.0;
    if (count.sd) {
      sd = *count.sd;
      s.games = std::max(2, plannedGames(count, sd));
      play(shardGames(s.games, shard));
    } else {
      s.games = count.pilot;
      play(shardGames(s.games, shard));
      std::vector<double> d;
      for (const auto& g : out.games) d.push_back(g.difference());
      sd = sampleSd(d);
      const int n = std::max(count.pilot, plannedGames(count, sd));
      std::vector<int> rest;
      for (int i = count.pilot; i < n; ++i) rest.push_back(i);
      s.games = n;
      play(rest);
    }
    std::fprintf(stderr,
                 "vsss tournament: --games auto: sd %.3f%s -> %d games to detect %.3f goals "
                 "(5 %% two-sided, 80 %% power)\n",
                 sd,
                 count.sd ? " (--sd)"
                          : (" from a pilot of " + std::to_string(count.pilot) + " games").c_str(),
                 s.games, count.effect);
  } else {
    s.games = count.games;
    const std::vector<int> indices = shardGames(s.games, shard);
    if (indices.empty()) {
      std::cerr << "vsss tournament: shard " << shard.index << "/" << shard.count << " of "
                << s.games << " games is empty\n";
    }
    play(indices);
  }
  out.settings = s;
  out.wall = progress.elapsed();
  return out;
}

std::string commandText(int argc, char** argv) {
  std::string c = "vsss";
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (i == 0) {
      c += " tournament";
      continue;
    }
    c += " " + a;
  }
  return c;
}

}  // namespace

int runTournament(int argc, char** argv) {
  return guarded("tournament", [&] {
    cxxopts::Options options("vsss tournament",
                             "Play many games between two policies in parallel; statistics are "
                             "from --blue's point of view (docs/TOURNAMENT.md)");
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    options.add_options()("blue",
                          "The first policy, or a comma-separated list of them (bt, bt:TREE.xml, "
                          "fsm, fsm:transitions=N, idle, chaser); it wears blue in even games",
                          cxxopts::value<std::string>())("yellow", "The second policy, or a list",
                                                         cxxopts::value<std::string>())(
        "games", "Number of games per pairing, >= 1, or 'auto' (with --effect)",
        cxxopts::value<std::string>()->default_value("250"))(
        "effect", "--games auto: the mean goal difference to detect (goals per game)",
        cxxopts::value<double>())(
        "sd", "--games auto: the goal difference's sd to plan with (else from a pilot)",
        cxxopts::value<double>())("pilot",
                                  "--games auto: games played first to estimate the sd, >= 2",
                                  cxxopts::value<int>()->default_value("40"))(
        "max-games", "--games auto: refuse to plan more games than this",
        cxxopts::value<int>()->default_value("20000"))(
        "jobs", "Games played at once, >= 1",
        cxxopts::value<int>()->default_value(std::to_string(cores)))(
        "seed", "Tournament seed", cxxopts::value<std::uint64_t>()->default_value("1"))(
        "out", "Output directory", cxxopts::value<std::string>())(
        "shard", "Play only games i with i % N == K (K/N)", cxxopts::value<std::string>())(
        "duration", "Seconds of play per game (two halves), > 0",
        cxxopts::value<double>()->default_value("600"))(
        "vision-noise", "Gaussian vision noise on positions, m (>= 0)",
        cxxopts::value<double>()->default_value("0.002"))(
        "heading-noise", "Gaussian vision noise on headings, rad (>= 0)",
        cxxopts::value<double>()->default_value("0.01"));
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    for (const char* required : {"blue", "yellow", "out"}) {
      if (!args.count(required)) throw UsageError(std::string("--") + required + " is required");
    }
    const std::vector<std::string> firsts =
        splitPolicyList(args["blue"].as<std::string>(), "--blue");
    const std::vector<std::string> seconds =
        splitPolicyList(args["yellow"].as<std::string>(), "--yellow");
    const GameCount count = parseGameCount(args);
    TournamentSettings base;
    base.games = count.automatic ? count.pilot : count.games;
    base.seed = args["seed"].as<std::uint64_t>();
    base.duration = args["duration"].as<double>();
    base.vision_noise = args["vision-noise"].as<double>();
    base.heading_noise = args["heading-noise"].as<double>();
    // Every pairing of a --blue spec with a --yellow spec, except a spec against itself.
    std::vector<TournamentSettings> pairings;
    for (const auto& a : firsts) {
      for (const auto& b : seconds) {
        if (a == b && (firsts.size() > 1 || seconds.size() > 1)) continue;
        TournamentSettings s = base;
        s.first = a;
        s.second = b;
        validate(s);
        pairings.push_back(s);
      }
    }
    if (pairings.empty()) throw UsageError("no pairing: every --blue spec is its --yellow spec");
    const int jobs = args["jobs"].as<int>();
    if (jobs < 1) throw UsageError("--jobs must be >= 1");
    const Shard shard = args.count("shard") ? parseShard(args["shard"].as<std::string>()) : Shard{};
    if (count.automatic && !count.sd && shard.count > 1) {
      throw UsageError(
          "--games auto with --shard needs --sd: every shard must plan the same games");
    }
    const std::string out = args["out"].as<std::string>();
    const bool several = pairings.size() > 1;
    std::vector<std::string> dirs;
    for (std::size_t k = 0; k < pairings.size(); ++k) {
      dirs.push_back(
          several ? pairingDirName(static_cast<int>(k), pairings[k].first, pairings[k].second)
                  : "");
      prepareOutput(several ? (std::filesystem::path(out) / dirs.back()).string() : out);
    }

    std::vector<PairingResult> results;
    for (std::size_t k = 0; k < pairings.size(); ++k) {
      const std::string dir = several ? (std::filesystem::path(out) / dirs[k]).string() : out;
      if (several) {
        std::fprintf(stderr, "vsss tournament: pairing %zu/%zu: %s vs %s\n", k + 1, pairings.size(),
                     pairings[k].first.c_str(), pairings[k].second.c_str());
      }
      const Played p = playPairing(pairings[k], count, shard, jobs);
      writeTournament(dir, p.settings, shard, p.games, RunInfo{jobs, p.wall});
      double simulated = 0.0;  // s
      for (const auto& g : p.games) simulated += g.time;
      const TournamentSummary summary = summarize(p.games);
      std::cout << summaryLine(p.settings, summary) << "\n";
      std::printf("%.1f s wall on %d job(s): %.1f games/min, %.0f simulated s per wall s -> %s\n",
                  p.wall, jobs, p.wall > 0 ? 60.0 * p.games.size() / p.wall : 0.0,
                  p.wall > 0 ? simulated / p.wall : 0.0,
                  (std::filesystem::path(dir) / "report.md").string().c_str());
      std::vector<std::uint64_t> hashes;
      for (const auto& g : p.games) hashes.push_back(g.final_hash);
      results.push_back({dirs[k], p.settings, summary, hashes});
    }
    if (several) {
      writePairingsReport(out, results, commandText(argc, argv));
      std::printf("%zu pairings -> %s\n", results.size(),
                  (std::filesystem::path(out) / "report.md").string().c_str());
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
