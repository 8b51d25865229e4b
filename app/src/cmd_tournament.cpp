// vsss tournament: many games between two policies in parallel, with statistics and a report.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/physics.h"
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
        "games", "Number of games, >= 1", cxxopts::value<int>()->default_value("250"))(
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
        cxxopts::value<double>()->default_value("0.01"))(
        "physics", kPhysicsHelp, cxxopts::value<std::string>()->default_value("firasim"));
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    for (const char* required : {"blue", "yellow", "out"}) {
      if (!args.count(required)) throw UsageError(std::string("--") + required + " is required");
    }
    TournamentSettings s;
    s.first = args["blue"].as<std::string>();
    s.second = args["yellow"].as<std::string>();
    s.games = args["games"].as<int>();
    s.seed = args["seed"].as<std::uint64_t>();
    s.duration = args["duration"].as<double>();
    s.vision_noise = args["vision-noise"].as<double>();
    s.heading_noise = args["heading-noise"].as<double>();
    s.physics = args["physics"].as<std::string>();
    validate(s);
    const int jobs = args["jobs"].as<int>();
    if (jobs < 1) throw UsageError("--jobs must be >= 1");
    const Shard shard = args.count("shard") ? parseShard(args["shard"].as<std::string>()) : Shard{};
    const std::string out = args["out"].as<std::string>();
    prepareOutput(out);

    const std::vector<int> indices = shardGames(s.games, shard);
    if (indices.empty()) {
      std::cerr << "vsss tournament: shard " << shard.index << "/" << shard.count << " of "
                << s.games << " games is empty\n";
    }
    Progress progress(s, indices.size());
    const std::vector<GameRecord> games =
        playGames(s, indices, jobs, [&](const GameRecord& g) { progress(g); });
    const double wall = progress.elapsed();
    writeTournament(out, s, shard, games, RunInfo{jobs, wall});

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
