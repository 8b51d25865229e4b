// vsss tournament: many games between two policies in parallel, with statistics and a report.
#include <unistd.h>

#include <csignal>
#include <ctime>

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

// Games done, ETA and the running score, counting the games a resumed run already has. On a
// terminal one line is redrawn after every game; elsewhere (CI, pipes) a line is printed every
// tenth of the games. Rates and the ETA come from this run's games only.
class Progress {
 public:
  Progress(const TournamentSettings& s, const std::vector<GameRecord>& resumed)
      : s_(s),
        total_(resumed.size()),
        tty_(isatty(STDERR_FILENO) != 0),
        start_(Clock::now()),
        before_(resumed.size()) {
    for (const auto& g : resumed) count(g);
  }

  // More games to come (a pilot's rest, or the games a resumed run still has to play).
  void expect(std::size_t more) { total_ += more; }

  void operator()(const GameRecord& g) {
    count(g);
    const std::size_t every = std::max<std::size_t>(1, (total_ - before_) / 10);
    if (tty_) {
      std::fprintf(stderr, "\r%s", line(true).c_str());
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else if ((done_ - before_) % every == 0 || done_ == total_) {
      std::fprintf(stderr, "vsss tournament: %s\n", line(false).c_str());
    }
    std::fflush(stderr);
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  std::size_t playedNow() const { return done_ - before_; }  // games this run played

 private:
  void count(const GameRecord& g) {
    ++done_;
    const int d = g.difference();
    wins_ += d > 0;
    ties_ += d == 0;
    losses_ += d < 0;
  }

  std::string line(bool bar) const {
    const double t = elapsed();
    const std::size_t now = done_ - before_;
    const double eta =
        now ? t / static_cast<double>(now) * static_cast<double>(total_ - done_) : 0.0;
    std::string out;
    if (bar) {
      constexpr std::size_t kWidth = 24;
      const std::size_t filled = total_ ? kWidth * done_ / total_ : kWidth;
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
  std::size_t before_;  // games resumed, not played by this run
  std::size_t done_ = 0;
  int wins_ = 0, ties_ = 0, losses_ = 0;
};

// SIGINT/SIGTERM: no new game starts; the games in hand finish and are saved. Another signal
// within kRepeatSeconds of the first is its copy (`timeout` signals the child and then its
// process group) and is ignored; a later one aborts at once with exit 130: the games already
// appended to games.jsonl stay, and a rerun resumes after them.
std::atomic<bool> g_interrupted{false};
std::atomic<long long> g_first_signal_ns{0};            // CLOCK_MONOTONIC of the first signal
static_assert(std::atomic<bool>::is_always_lock_free);  // safe to store from a signal handler
static_assert(std::atomic<long long>::is_always_lock_free);
constexpr long long kRepeatSeconds = 1;

long long monotonicNs() {  // async-signal-safe (clock_gettime is)
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

extern "C" void onInterrupt(int) {
  const long long now = monotonicNs();
  if (!g_interrupted.exchange(true)) {
    g_first_signal_ns.store(now);
    constexpr char kNote[] =
        "\nvsss tournament: interrupted: finishing the games in hand, then saving them "
        "(again to abort)\n";
    [[maybe_unused]] const auto n = write(STDERR_FILENO, kNote, sizeof kNote - 1);
    return;
  }
  if (now - g_first_signal_ns.load() < kRepeatSeconds * 1000000000LL) return;  // a copy
  constexpr char kAbort[] =
      "\nvsss tournament: aborted: the finished games are in games.jsonl; rerun to resume\n";
  [[maybe_unused]] const auto n = write(STDERR_FILENO, kAbort, sizeof kAbort - 1);
  _exit(kExitInterrupted);
}

class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted.store(false);
    struct sigaction a {};
    a.sa_handler = onInterrupt;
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

// Two settings of one tournament, apart from how many games it has (each game depends only on
// the seed and its index, so a run of more games extends one of fewer).
bool sameTournament(TournamentSettings a, TournamentSettings b) {
  a.games = b.games = 0;
  return a == b;
}

// The games already in `dir` from an earlier run of the same tournament and shard with at most
// as many games (a rerun resumes an interrupted run, or extends a finished one), or none.
// Another run's files are refused unless --force removes them; a run of this tournament played
// with another tree or physics is refused naming both hashes; a damaged one names the file:line
// and --force resumes from the games before it.
std::vector<GameRecord> resumable(const std::string& dir, const TournamentSettings& s,
                                  const Shard& shard, bool force) {
  if (ownFilesIn(dir, kTournamentFiles).empty()) return {};
  TournamentDir there;
  std::string unreadable;
  try {
    there = readTournament(dir, true);
  } catch (const std::invalid_argument& e) {
    unreadable = e.what();  // not a readable run: another run's files
  }
  std::string why = "it cannot be resumed: " + unreadable;
  if (unreadable.empty() && there.shard == shard && sameTournament(there.settings, s)) {
    if (there.settings.games <= s.games && (there.damage.empty() || force)) {
      return std::move(there.games);  // resume, extend, or (--force) resume a damaged run
    }
    if (there.settings.games <= s.games) {
      throw UsageError("--out " + dir +
                       " holds a damaged interrupted run of this tournament: " + there.damage +
                       "; give --force to resume from the " + std::to_string(there.games.size()) +
                       " games before it (that line and any after it are played again)");
    }
    why = "that run has " + std::to_string(there.settings.games) + " games, and --games " +
          std::to_string(s.games) + " cannot shrink it";
  } else if (unreadable.empty()) {
    TournamentSettings a = there.settings, b = s;
    a.games = b.games = 0;
    why = there.shard == shard ? "that run differs: " + settingsDifference(a, b)
                               : "that run is shard " + std::to_string(there.shard.index) + "/" +
                                     std::to_string(there.shard.count);
  }
  refuseOtherRun(dir, "--out", kTournamentFiles, force, why);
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
  std::size_t planned = 0;     // games of this shard the pairing was to play
  bool interrupted = false;    // SIGINT/SIGTERM: `games` is the finished prefix
  std::size_t played_now = 0;  // games this run played (the rest were resumed)
};

// Plays one pairing after the `resumed` games of an interrupted run (a prefix of its games);
// with --games auto, the pilot first and then the rest. Stops starting games once interrupted.
Played playPairing(TournamentSettings s, const GameCount& count, const Shard& shard, int jobs,
                   std::vector<GameRecord> resumed, const std::string& dir) {
  Played out;
  out.games = std::move(resumed);
  Progress progress(s, out.games);
  bool logging = false;  // fixed game counts: games.jsonl grows game by game
  std::optional<GameLog> log;
  auto play = [&](const std::vector<int>& indices) {
    if (out.interrupted) return;
    progress.expect(indices.size());
    if (logging) log.emplace(dir, indices);
    auto games = playGames(
        s, indices, jobs,
        [&](const GameRecord& g) {
          progress(g);
          if (log) log->add(g);
        },
        &g_interrupted);
    log.reset();  // closed (and synced) before the final files replace it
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
        if (!(sd > 0.0)) {
          throw UsageError("--games auto: the " + std::to_string(count.pilot) +
                           " pilot games all ended with the same goal difference (sd 0), so "
                           "no game count follows from them; give --sd, or a larger --pilot");
        }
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
    // Before the first game: the manifest and the games so far, then each game as it finishes.
    OutputDir start(dir, "--out", {}, false);
    writeTournamentGames(start.staging().string(), s, shard, out.games);
    start.commit();
    logging = true;
    play(std::vector<int>(all.begin() + done, all.end()));
  }
  out.settings = s;
  out.wall = progress.elapsed();
  out.played_now = progress.playedNow();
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
    const OutputLock lock(out, "--out");  // a second run into --out is refused until this ends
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
      const Played p = playPairing(pairings[k], count, shard, jobs, std::move(resumed[k]), path);
      OutputDir dir(path, "--out", {}, false);
      writeTournament(dir.staging().string(), p.settings, shard, p.games, RunInfo{jobs, p.wall});
      dir.commit();
      if (p.interrupted) {
        std::cerr << "vsss tournament: interrupted: saved " << p.games.size() << " of " << p.planned
                  << " games in " << path
                  << "; run the same command again to play the rest (it resumes)\n";
        return kExitInterrupted;
      }
      const TournamentSummary summary = summarize(p.games);
      std::cout << summaryLine(p.settings, summary) << "\n";
      const std::string report = (std::filesystem::path(path) / "report.md").string();
      if (p.played_now == 0) {
        std::printf("nothing to play: all %zu games were already in %s -> %s\n", p.games.size(),
                    path.c_str(), report.c_str());
      } else {
        // Rates of this run's games only: resumed games cost it no time.
        double simulated = 0.0;  // s
        for (std::size_t g = p.games.size() - p.played_now; g < p.games.size(); ++g) {
          simulated += p.games[g].time;
        }
        std::printf(
            "%.1f s wall on %d job(s): %zu games played%s, %.1f games/min, %.0f simulated s per "
            "wall s -> %s\n",
            p.wall, jobs, p.played_now,
            p.played_now < p.games.size()
                ? (" (" + std::to_string(p.games.size() - p.played_now) + " resumed)").c_str()
                : "",
            p.wall > 0 ? 60.0 * static_cast<double>(p.played_now) / p.wall : 0.0,
            p.wall > 0 ? simulated / p.wall : 0.0, report.c_str());
      }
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
