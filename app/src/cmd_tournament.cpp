// vsss tournament: many games between two policies in parallel, with statistics and a report.
#include <unistd.h>

#include <csignal>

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
#include "vsss/app/input.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/physics.h"
#include "vsss/app/plugin.h"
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

// SIGINT/SIGTERM: no new game starts; the games in hand finish and are saved. A second signal
// has the default effect (the handler resets itself), and the directory keeps its old files.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);  // safe to store from a signal handler

extern "C" void onInterrupt(int) {
  g_interrupted.store(true);
  constexpr char kNote[] =
      "\nvsss tournament: interrupted: finishing the games in hand, then saving them "
      "(again to abort)\n";
  [[maybe_unused]] const auto n = write(STDERR_FILENO, kNote, sizeof kNote - 1);
}

class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted.store(false);
    struct sigaction a {};
    a.sa_handler = onInterrupt;
    a.sa_flags = SA_RESETHAND;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, &old_int_);
    sigaction(SIGTERM, &a, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// The games already in `dir` from an interrupted run of the same tournament and shard (a rerun
// resumes it), or none. Another run's files are refused unless --force removes them.
std::vector<GameRecord> resumable(const std::string& dir, const TournamentSettings& s,
                                  const Shard& shard, bool force) {
  if (ownFilesIn(dir, kTournamentFiles).empty()) return {};
  try {
    TournamentDir there = readTournament(dir, true);
    if (there.settings == s && there.shard == shard) return std::move(there.games);
  } catch (const std::invalid_argument&) {
    // Not a readable run of this tournament: another run's files.
  }
  refuseOtherRun(dir, "--out", kTournamentFiles, force);
  return {};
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
  c.pilot = static_cast<int>(flagWhole(args, "pilot", 2, limits::kMaxGames, "games"));
  c.max_games = static_cast<int>(flagWhole(args, "max-games", 2, limits::kMaxGames, "games"));
  if (text == "auto") {
    c.automatic = true;
    if (!args.count("effect")) throw UsageError("--games auto needs --effect GOALS");
    c.effect = flagNumber(args, "effect", {0.0, 10.0, "goals", true});
    if (args.count("sd")) c.sd = flagNumber(args, "sd", {0.0, 20.0, "goals", true});
    if (c.max_games < c.pilot) throw UsageError("--max-games must be >= --pilot");
    return c;
  }
  if (args.count("effect") || args.count("sd")) {
    throw UsageError("--effect and --sd go with --games auto");
  }
  c.games = static_cast<int>(flagWhole(args, "games", 1, limits::kMaxGames, "games"));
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
  std::size_t planned = 0;   // games of this shard the pairing was to play
  bool interrupted = false;  // SIGINT/SIGTERM: `games` is the finished prefix
};

// Plays one pairing after the `resumed` games of an interrupted run (a prefix of its games);
// with --games auto, the pilot first and then the rest. Stops starting games once interrupted.
Played playPairing(TournamentSettings s, const GameCount& count, const Shard& shard, int jobs,
                   std::vector<GameRecord> resumed) {
  Played out;
  out.games = std::move(resumed);
  Progress progress(s, 0);
  auto play = [&](const std::vector<int>& indices) {
    if (out.interrupted) return;
    progress.expect(indices.size());
    auto games = playGames(
        s, indices, jobs, [&](const GameRecord& g) { progress(g); }, &g_interrupted);
    out.interrupted = games.size() < indices.size();
    out.games.insert(out.games.end(), games.begin(), games.end());
  };
  if (count.automatic) {
    double sd = 0.0;
    if (count.sd) {
      sd = *count.sd;
      s.games = std::max(2, plannedGames(count, sd));
      out.planned = shardGames(s.games, shard).size();
      play(shardGames(s.games, shard));
    } else {
      s.games = count.pilot;
      out.planned = shardGames(s.games, shard).size();
      play(shardGames(s.games, shard));
      if (!out.interrupted) {
        std::vector<double> d;
        for (const auto& g : out.games) d.push_back(g.difference());
        sd = sampleSd(d);
        const int n = std::max(count.pilot, plannedGames(count, sd));
        std::vector<int> rest;
        for (int i = count.pilot; i < n; ++i) rest.push_back(i);
        s.games = n;
        out.planned = static_cast<std::size_t>(n);
        play(rest);
      }
    }
    if (!out.interrupted) {
      std::fprintf(stderr,
                   "vsss tournament: --games auto: sd %.3f%s -> %d games to detect %.3f goals "
                   "(5 %% two-sided, 80 %% power)\n",
                   sd,
                   count.sd
                       ? " (--sd)"
                       : (" from a pilot of " + std::to_string(count.pilot) + " games").c_str(),
                   s.games, count.effect);
    }
  } else {
    s.games = count.games;
    const std::vector<int> all = shardGames(s.games, shard);
    out.planned = all.size();
    if (all.empty()) {
      std::cerr << "vsss tournament: shard " << shard.index << "/" << shard.count << " of "
                << s.games << " games is empty\n";
    }
    const auto done = static_cast<std::ptrdiff_t>(std::min(out.games.size(), all.size()));
    play(std::vector<int>(all.begin() + done, all.end()));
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
        "games", "Number of games per pairing, 1..100000, or 'auto' (with --effect)",
        cxxopts::value<std::string>()->default_value("250"))(
        "effect", "--games auto: the mean goal difference to detect, goals per game, in (0, 10]",
        cxxopts::value<std::string>())(
        "sd", "--games auto: the goal difference's sd to plan with, in (0, 20] (else from a pilot)",
        cxxopts::value<std::string>())("pilot",
                                       "--games auto: games played first to estimate the sd, "
                                       "2..100000",
                                       cxxopts::value<std::string>()->default_value("40"))(
        "max-games", "--games auto: refuse to plan more games than this, 2..100000",
        cxxopts::value<std::string>()->default_value("20000"))(
        "jobs", "Games played at once, 1..256",
        cxxopts::value<std::string>()->default_value(std::to_string(cores)))(
        "seed", "Tournament seed", cxxopts::value<std::string>()->default_value("1"))(
        "out", "Output directory (a rerun into it resumes an interrupted run)",
        cxxopts::value<std::string>())("force", "Replace another tournament's files in --out")(
        "shard", "Play only games i with i % N == K (K/N)", cxxopts::value<std::string>())(
        "duration", "Seconds of play per game (two halves), in (0, 1200]",
        cxxopts::value<std::string>()->default_value("600"))(
        "vision-noise", "Gaussian vision noise on positions, m, in [0, 0.1]",
        cxxopts::value<std::string>()->default_value("0.002"))(
        "heading-noise", "Gaussian vision noise on headings, rad, in [0, pi]",
        cxxopts::value<std::string>()->default_value("0.01"))(
        "physics", kPhysicsHelp, cxxopts::value<std::string>()->default_value("firasim"));
    addPluginOption(options);
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    loadPlugins(args);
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
    base.seed = flagSeed(args, "seed");
    base.duration = flagNumber(args, "duration", limits::kGameSeconds);
    base.vision_noise = flagNumber(args, "vision-noise", limits::kVisionNoise);
    base.heading_noise = flagNumber(args, "heading-noise", limits::kHeadingNoise);
    base.physics = args["physics"].as<std::string>();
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
    const int jobs = static_cast<int>(flagWhole(args, "jobs", 1, limits::kMaxJobs, "threads"));
    const Shard shard = args.count("shard") ? parseShard(args["shard"].as<std::string>()) : Shard{};
    if (count.automatic && !count.sd && shard.count > 1) {
      throw UsageError(
          "--games auto with --shard needs --sd: every shard must plan the same games");
    }
    const std::string out = args["out"].as<std::string>();
    const bool force = args.count("force") > 0;
    const bool several = pairings.size() > 1;
    // Before any game: each pairing's directory is writable, and holds either nothing of ours or
    // an interrupted run of the same pairing (resumed; --games auto plans anew and never resumes).
    std::vector<std::string> dirs;
    std::vector<std::vector<GameRecord>> resumed;
    for (std::size_t k = 0; k < pairings.size(); ++k) {
      dirs.push_back(
          several ? pairingDirName(static_cast<int>(k), pairings[k].first, pairings[k].second)
                  : "");
      const std::string dir = several ? (std::filesystem::path(out) / dirs.back()).string() : out;
      if (count.automatic) {
        refuseOtherRun(dir, "--out", kTournamentFiles, force);
        resumed.emplace_back();
      } else {
        resumed.push_back(resumable(dir, pairings[k], shard, force));
      }
      const OutputDir probe(dir, "--out", {}, false);  // creates it; fails now if it cannot
    }

    std::vector<PairingResult> results;
    const InterruptGuard guard;
    for (std::size_t k = 0; k < pairings.size(); ++k) {
      const std::string path = several ? (std::filesystem::path(out) / dirs[k]).string() : out;
      if (several) {
        std::fprintf(stderr, "vsss tournament: pairing %zu/%zu: %s vs %s\n", k + 1, pairings.size(),
                     pairings[k].first.c_str(), pairings[k].second.c_str());
      }
      if (!resumed[k].empty()) {
        std::cerr << "vsss tournament: resuming " << path << ": " << resumed[k].size() << " of "
                  << shardGames(pairings[k].games, shard).size() << " games already played\n";
      }
      const Played p = playPairing(pairings[k], count, shard, jobs, std::move(resumed[k]));
      OutputDir dir(path, "--out", {}, false);
      writeTournament(dir.staging().string(), p.settings, shard, p.games, RunInfo{jobs, p.wall});
      dir.commit();
      if (p.interrupted) {
        std::cerr << "vsss tournament: interrupted: saved " << p.games.size() << " of " << p.planned
                  << " games in " << path
                  << "; run the same command again to play the rest (it resumes)\n";
        return kExitInterrupted;
      }
      double simulated = 0.0;  // s
      for (const auto& g : p.games) simulated += g.time;
      const TournamentSummary summary = summarize(p.games);
      std::cout << summaryLine(p.settings, summary) << "\n";
      std::printf("%.1f s wall on %d job(s): %.1f games/min, %.0f simulated s per wall s -> %s\n",
                  p.wall, jobs, p.wall > 0 ? 60.0 * p.games.size() / p.wall : 0.0,
                  p.wall > 0 ? simulated / p.wall : 0.0,
                  (std::filesystem::path(path) / "report.md").string().c_str());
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
