// bench_soak [GAMES=20] [SECONDS=600] [JOBS=2] [SEED=1]: plays GAMES bt-vs-fsm games as a
// tournament plans them (SECONDS of play each, colours and sides alternating) and checks
// invariants after every tick: the world state is possible (finite, every body inside the field,
// speeds within the world's limits: sim/include/vsss/sim/state_limits.h), ticks advance by one
// with time = tick / 60 s, and the world's score only grows; after each game the score equals its
// counted goals. Prints the games and ticks checked; exits 1 on the first broken invariant.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "vsss/app/policies.h"
#include "vsss/app/tournament.h"
#include "vsss/sim/match.h"
#include "vsss/sim/state_limits.h"

namespace {

long number(const char* text, const char* what, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) {
    std::fprintf(stderr, "bench_soak: %s must be a whole number in %ld..%ld, got '%s'\n", what, lo,
                 hi, text);
    std::exit(2);
  }
  return v;
}

// Plays game `index` and returns the ticks checked, or the first broken invariant.
std::optional<std::string> soak(const vsss::app::TournamentSettings& s, int index,
                                std::int64_t& ticks) {
  using namespace vsss;
  const app::GamePlan plan = app::planGame(s, index);
  const sim::MatchConfig config = app::matchConfig(s, plan);
  const bool first_blue = plan.first_colour == sim::Team::Blue;
  sim::Match match(config, app::makePolicy(first_blue ? s.first : s.second),
                   app::makePolicy(first_blue ? s.second : s.first));
  const auto fail = [&](const std::string& what) {
    return "game " + std::to_string(index) + ", tick " +
           std::to_string(match.world().state().tick) + ": " + what;
  };
  std::int64_t tick = match.world().state().tick;
  sim::Score score = match.world().state().score;
  while (!match.finished()) {
    match.step();
    const sim::WorldState& w = match.world().state();
    ++ticks;
    if (auto why = sim::checkWorldState(w, config.field, config.sim)) return fail(*why);
    if (w.tick != tick + 1) return fail("the tick did not advance by one");
    tick = w.tick;
    if (std::fabs(w.time - static_cast<double>(w.tick) * config.sim.dt) > 1e-9 * (1.0 + w.time)) {
      return fail("time is not tick x dt");
    }
    if (w.score.blue < score.blue || w.score.yellow < score.yellow) {
      return fail("the world's score went down");
    }
    score = w.score;
  }
  const sim::MatchResult r = match.result();
  sim::Score counted;
  for (const auto& g : r.goals) {
    if (!g.annulled) ++counted.of(g.scorer);
  }
  if (!(counted == r.score)) return fail("the score does not equal the goals counted");
  if (!r.finished) return fail("the game did not finish");
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 5) {
    std::fprintf(stderr, "usage: bench_soak [GAMES=20] [SECONDS=600] [JOBS=2] [SEED=1]\n");
    return 2;
  }
  vsss::app::TournamentSettings s;
  s.first = "bt";
  s.second = "fsm";
  s.games = static_cast<int>(argc > 1 ? number(argv[1], "GAMES", 1, 100000) : 20);
  s.duration = static_cast<double>(argc > 2 ? number(argv[2], "SECONDS", 1, 1200) : 600);
  const int jobs = static_cast<int>(argc > 3 ? number(argv[3], "JOBS", 1, 64) : 2);
  s.seed = static_cast<std::uint64_t>(argc > 4 ? number(argv[4], "SEED", 0, 1L << 40) : 1);

  const auto start = std::chrono::steady_clock::now();  // reporting only
  std::atomic<int> next{0};
  std::atomic<std::int64_t> ticks{0};
  std::atomic<int> games{0};
  std::mutex mutex;
  std::optional<std::string> broken;
  auto worker = [&] {
    for (int i = next++; i < s.games; i = next++) {
      std::int64_t t = 0;
      auto why = soak(s, i, t);
      ticks += t;
      if (++games % 100 == 0) {  // progress for long soaks
        std::fprintf(stderr, "soak: %d games, %lld ticks checked\n", games.load(),
                     static_cast<long long>(ticks.load()));
      }
      if (why) {
        const std::lock_guard lock(mutex);
        if (!broken) broken = why;
        next = s.games;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "soak: %d games of %.0f s of play, %lld ticks checked (%.0f per game), %s; %.1f s "
      "wall on %d job(s)\n",
      games.load(), s.duration, static_cast<long long>(ticks.load()),
      static_cast<double>(ticks.load()) / std::max(1, games.load()),
      broken ? "an invariant broke" : "every invariant held", wall, jobs);
  if (broken) {
    std::printf("soak: %s\n", broken->c_str());
    return 1;
  }
  return 0;
}
