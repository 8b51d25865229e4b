// vsss tournament: many games between two policies in parallel, with statistics and a report.
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/output_dir.h"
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
    const double eta = t / static_cast<double>(done_) * static_cast<double>(total_ - done_);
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

}  // namespace

int runTournament(int argc, char** argv) {
  return guarded("tournament", [&] {
    cxxopts::Options options("vsss tournament",
                             "Play many games between two policies in parallel; statistics are "
                             "from --blue's point of view (docs/TOURNAMENT.md)");
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    options.add_options()("blue", "The first policy (it wears blue in even games)",
                          cxxopts::value<std::string>())("yellow", "The second policy",
                                                         cxxopts::value<std::string>())(
        "games", "Number of games, 1..100000", cxxopts::value<std::string>()->default_value("250"))(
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
        cxxopts::value<std::string>()->default_value("0.01"));
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    for (const char* required : {"blue", "yellow", "out"}) {
      if (!args.count(required)) throw UsageError(std::string("--") + required + " is required");
    }
    TournamentSettings s;
    s.first = args["blue"].as<std::string>();
    s.second = args["yellow"].as<std::string>();
    s.games = static_cast<int>(flagWhole(args, "games", 1, limits::kMaxGames, "games"));
    s.seed = flagSeed(args, "seed");
    s.duration = flagNumber(args, "duration", limits::kGameSeconds);
    s.vision_noise = flagNumber(args, "vision-noise", limits::kVisionNoise);
    s.heading_noise = flagNumber(args, "heading-noise", limits::kHeadingNoise);
    validate(s);
    const int jobs = static_cast<int>(flagWhole(args, "jobs", 1, limits::kMaxJobs, "threads"));
    const Shard shard = args.count("shard") ? parseShard(args["shard"].as<std::string>()) : Shard{};
    const std::string out = args["out"].as<std::string>();
    // Fails before any game is played if the results could not be saved.
    std::vector<GameRecord> games = resumable(out, s, shard, args.count("force") > 0);
    OutputDir dir(out, "--out", {}, false);

    const std::vector<int> all = shardGames(s.games, shard);
    if (all.empty()) {
      std::cerr << "vsss tournament: shard " << shard.index << "/" << shard.count << " of "
                << s.games << " games is empty\n";
    }
    if (!games.empty()) {
      std::cerr << "vsss tournament: resuming " << out << ": " << games.size() << " of "
                << all.size() << " games already played\n";
    }
    const std::vector<int> indices(all.begin() + static_cast<std::ptrdiff_t>(games.size()),
                                   all.end());
    Progress progress(s, indices.size());
    std::vector<GameRecord> played;
    {
      const InterruptGuard guard;
      played = playGames(
          s, indices, jobs, [&](const GameRecord& g) { progress(g); }, &g_interrupted);
    }
    games.insert(games.end(), played.begin(), played.end());
    const double wall = progress.elapsed();
    writeTournament(dir.staging().string(), s, shard, games, RunInfo{jobs, wall});
    dir.commit();
    if (games.size() < all.size()) {
      std::cerr << "vsss tournament: interrupted: saved " << games.size() << " of " << all.size()
                << " games in " << out
                << "; run the same command again to play the rest (it resumes)\n";
      return kExitInterrupted;
    }

    double simulated = 0.0;  // s
    for (const auto& g : games) simulated += g.time;
    std::cout << summaryLine(s, summarize(games)) << "\n";
    std::printf("%.1f s wall on %d job(s): %.1f games/min, %.0f simulated s per wall s -> %s\n",
                wall, jobs, wall > 0 ? 60.0 * games.size() / wall : 0.0,
                wall > 0 ? simulated / wall : 0.0,
                (std::filesystem::path(out) / "report.md").string().c_str());
    return kExitOk;
  });
}

}  // namespace vsss::app
