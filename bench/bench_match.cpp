// bench_match: real-time factor of full 10-minute games (chaser vs chaser, BT vs FSM), where a
// BT-vs-FSM game's ticks go (per-phase profile) and the cost of one coach tick for the BT and the
// FSM coach, next to the world-only figure of bench_sim; the cost of alternating the solver order.
// Usage: bench_match [games per pairing, default 3]
//
// The profile times 1 tick in kSampleStride of a real game through Match's TickProbe; the other
// ticks read no clock, so the profiled game runs at the speed of an unprofiled one (both are
// played, interleaved, and their CPU time per tick printed side by side), and it is the same
// game: its final hash is checked against the unprofiled one's. A sampled tick longer than half
// a millisecond was preempted (a busy machine) and is left out; one clock read's own cost is
// measured and taken off every timed interval.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <vector>

#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/match.h"
#include "vsss/strategy/bt_coach.h"
#include "vsss/strategy/coached_team.h"
#include "vsss/strategy/diff_drive.h"
#include "vsss/strategy/formation.h"
#include "vsss/strategy/fsm_coach.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace vsss;

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

double wallSeconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

// CPU time of this thread (s), for whole games.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::unique_ptr<strategy::Coach> coach(const std::string& name) {
  if (name == "bt") return std::make_unique<strategy::BtCoach>();
  return std::make_unique<strategy::FsmCoach>();
}

std::unique_ptr<sim::TeamPolicy> team(const char* name) {
  if (std::string(name) == "bt") {
    return std::make_unique<strategy::CoachedTeam>(std::make_unique<strategy::BtCoach>());
  }
  if (std::string(name) == "fsm") {
    return std::make_unique<strategy::CoachedTeam>(std::make_unique<strategy::FsmCoach>());
  }
  return std::make_unique<sim::ChaserPolicy>();
}

sim::MatchConfig gameConfig(std::uint64_t seed) {
  sim::MatchConfig c;
  c.seed = seed;
  c.vision = {0.002, 0.01, 0};  // as vsss match and vsss tournament play
  return c;
}

void benchGames(const char* blue, const char* yellow, int games) {
  double sim_s = 0.0, wall = 0.0;
  std::int64_t ticks = 0;
  for (int g = 0; g < games; ++g) {
    sim::Match m(gameConfig(100 + g), team(blue), team(yellow));
    const auto start = Clock::now();
    const sim::MatchResult r = m.run();
    wall += seconds(start);
    sim_s += r.time;
    ticks += r.ticks;
  }
  std::printf("  %-6s vs %-6s: %7.0fx real time, %5.2f us/tick, %.2f s per game (%d games)\n", blue,
              yellow, sim_s / wall, wall / static_cast<double>(ticks) * 1e6, wall / games, games);
}

// The cost of alternating the solver order (docs/SIM.md#solver-order): BT-vs-FSM games with
// one team always first (body_order 1, the world before the change) and alternating (0, the
// default), interleaved game by game, CPU time per tick. The games differ, so this compares
// their mean cost per tick.
void benchSolverOrder(int games) {
  std::array<double, 2> cpu{};
  std::array<std::int64_t, 2> ticks{};
  for (int g = 0; g < games; ++g) {
    for (int k = 0; k < 2; ++k) {
      sim::MatchConfig c = gameConfig(100 + g);
      c.sim.body_order = k == 0 ? 1 : 0;
      sim::Match m(c, team("bt"), team("fsm"));
      const double start = cpuSeconds();
      const sim::MatchResult r = m.run();
      cpu[k] += cpuSeconds() - start;
      ticks[k] += r.ticks;
    }
  }
  const double before = cpu[0] / static_cast<double>(ticks[0]) * 1e6;
  const double after = cpu[1] / static_cast<double>(ticks[1]) * 1e6;
  std::printf(
      "solver order, bt vs fsm (%d games each, CPU us/tick): blue always first %.2f, "
      "alternating %.2f (%+.1f %%)\n",
      games, before, after, (after / before - 1.0) * 100.0);
}

// One coach's decide() cost on the observations of a real game (its roles evolve as in play).
void benchCoach(strategy::Coach& coach, const std::vector<sim::Observation>& observations,
                const std::vector<std::pair<std::size_t, sim::RefereeView>>& commands) {
  std::size_t next = 0;
  double wall = 0.0;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    while (next < commands.size() && commands[next].first == k) {
      coach.onReferee(commands[next++].second, observations[k]);
    }
    const auto start = Clock::now();
    coach.update(observations[k]);
    wall += seconds(start);
  }
  std::printf("  %-3s coach: %6.0f ns per tick (mean over %zu ticks of a game)\n",
              coach.name().c_str(), wall / static_cast<double>(observations.size()) * 1e9,
              observations.size());
}

// Records what the blue team observed in a BT-vs-FSM game, and the referee's commands.
class Recorder : public sim::TeamPolicy {
 public:
  explicit Recorder(std::unique_ptr<sim::TeamPolicy> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  void onReferee(const sim::RefereeView& c, const sim::Observation& o) override {
    commands.push_back({observations.size(), c});
    inner_->onReferee(c, o);
  }
  std::optional<sim::TeamPlacement> proposePlacement(const sim::RestartView& r,
                                                     const sim::Observation& o) override {
    return inner_->proposePlacement(r, o);
  }
  sim::TeamCommands tick(const sim::Observation& o) override {
    observations.push_back(o);
    return inner_->tick(o);
  }
  std::vector<sim::Observation> observations;
  std::vector<std::pair<std::size_t, sim::RefereeView>> commands;

 private:
  std::unique_ptr<sim::TeamPolicy> inner_;
};

// --- the per-tick profile -------------------------------------------------------------------

constexpr int kSampleStride = 32;  // 1 tick in 32 is timed

// Where a tick's time goes. Match's phases, with its Policy phase split by ProfiledTeam.
enum Bucket {
  kObservation,
  kPolicyCall,
  kCoach,
  kBehaviours,
  kPhysics,
  kReferee,
  kRecording,
  kBuckets
};
constexpr const char* kBucketNames[kBuckets] = {"observation (vision noise, own frame)",
                                                "policy call",
                                                "coaches (decide)",
                                                "behaviours + controller",
                                                "physics (World::step)",
                                                "referee (rules, restarts, placements)",
                                                "recording"};

// Times the sampled ticks; on the others it only counts. Also the clock ProfiledTeam reads.
class PhaseClock : public sim::TickProbe {
 public:
  PhaseClock() {
    // One clock read's cost: the least of many back-to-back pairs.
    double least = 1e9;
    for (int k = 0; k < 2000; ++k) {
      const double a = wallSeconds();
      least = std::min(least, wallSeconds() - a);
    }
    read_cost_ = least;
  }
  void enter(sim::TickPhase phase) override {
    switch (phase) {
      case sim::TickPhase::Observation:
        to(kObservation);
        break;
      case sim::TickPhase::Policy:
        to(kPolicyCall);
        break;
      case sim::TickPhase::Physics:
        to(kPhysics);
        break;
      case sim::TickPhase::Referee:
        to(kReferee);
        break;
      case sim::TickPhase::Recording:
        to(kRecording);
        break;
      case sim::TickPhase::Done:
        if (sampling_) finishTick();
        sampling_ = ++ticks_ % kSampleStride == 0;
        break;
    }
  }
  // Starts bucket b now (sampled ticks only).
  void to(int b) {
    if (!sampling_) return;
    if (current_ == kBuckets) {  // the tick's first interval
      tick_ = {};
      last_ = first_ = wallSeconds();
    } else {
      const double now = wallSeconds();
      tick_[current_] += std::max(0.0, now - last_ - read_cost_);
      last_ = now;
    }
    current_ = b;
  }
  double secondsPerTick(int b) const { return samples_ ? seconds_[b] / samples_ : 0.0; }
  std::int64_t samples() const { return samples_; }
  std::int64_t dropped() const { return dropped_; }
  double readCost() const { return read_cost_; }

 private:
  // Keeps the tick unless it was preempted. A tick costs tens of microseconds; a time slice
  // lost to another process costs a millisecond or more. (Reading the thread's CPU-time clock
  // instead is a system call, which itself slows the ticks it brackets.)
  void finishTick() {
    const double now = wallSeconds();
    tick_[current_] += std::max(0.0, now - last_ - read_cost_);
    current_ = kBuckets;
    if (now - first_ > kPreempted) {
      ++dropped_;
      return;
    }
    for (int b = 0; b < kBuckets; ++b) seconds_[b] += tick_[b];
    ++samples_;
  }
  std::array<double, kBuckets> seconds_{};
  std::array<double, kBuckets> tick_{};
  static constexpr double kPreempted = 500e-6;  // s
  double first_ = 0.0, last_ = 0.0;
  int current_ = kBuckets;
  bool sampling_ = false;
  std::int64_t ticks_ = 0;
  std::int64_t samples_ = 0;
  std::int64_t dropped_ = 0;
  double read_cost_ = 0.0;
};

// CoachedTeam's tick with a clock between the coach and the behaviours (same coach, same
// behaviours, same calls in the same order: the game's hash proves it).
class ProfiledTeam : public sim::TeamPolicy {
 public:
  ProfiledTeam(const std::string& coach_name, PhaseClock& clock)
      : coach_(coach(coach_name)), clock_(clock) {}
  std::string name() const override { return coach_->name(); }
  void onReferee(const sim::RefereeView& c, const sim::Observation& o) override {
    coach_->onReferee(c, o);
  }
  std::optional<sim::TeamPlacement> proposePlacement(const sim::RestartView& r,
                                                     const sim::Observation& o) override {
    return strategy::placementForRoles(r, coach_->roles(), *o.field);
  }
  sim::TeamCommands tick(const sim::Observation& o) override {
    clock_.to(kCoach);
    coach_->update(o);
    clock_.to(kBehaviours);
    const sim::TeamCommands c = behaviours_.act(o, coach_->roles());
    // Inputs for timing the controller apart: the robots of a sampled tick and their targets.
    if (robots.size() < 20000 && o.tick % kSampleStride == 0) {
      ++sampled_ticks;
      for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
        const auto& target = behaviours_.targets()[i];
        if (target) robots.push_back({o.own[i], sim::angleOf(*target - o.own[i].pose.position)});
      }
    }
    return c;
  }
  std::vector<std::pair<sim::RobotState, double>> robots;  // state, heading to its target
  std::int64_t sampled_ticks = 0;

 private:
  std::unique_ptr<strategy::Coach> coach_;
  strategy::Behaviours behaviours_;
  PhaseClock& clock_;
};

// The controller's cost per call (followHeading), on robots and headings of a real game.
double controllerSecondsPerCall(const std::vector<std::pair<sim::RobotState, double>>& robots) {
  if (robots.empty()) return 0.0;
  const sim::RobotModel model;
  strategy::DiffDriveController drive{strategy::DriveGains{}};
  double sink = 0.0;
  const int repeats = 20;
  const double start = cpuSeconds();
  for (int r = 0; r < repeats; ++r) {
    for (const auto& [robot, heading] : robots) {
      const sim::WheelCommand w = drive.followHeading(robot, heading, 1.0, model);
      sink += w.left - w.right;
    }
  }
  const double wall = cpuSeconds() - start;
  if (sink == 12345.678) std::printf(" ");  // keeps the loop from being optimised away
  return wall / (repeats * static_cast<double>(robots.size()));
}

void profileGames(int games) {
  PhaseClock clock;
  double plain_wall = 0.0, profiled_wall = 0.0;  // CPU s
  std::int64_t ticks = 0;
  bool same = true;
  std::vector<std::pair<sim::RobotState, double>> robots;
  std::int64_t robot_ticks = 0;
  for (int g = 0; g < games; ++g) {
    sim::Match plain(gameConfig(100 + g), team("bt"), team("fsm"));
    double start = cpuSeconds();
    const sim::MatchResult a = plain.run();
    plain_wall += cpuSeconds() - start;

    auto blue = std::make_unique<ProfiledTeam>("bt", clock);
    auto yellow = std::make_unique<ProfiledTeam>("fsm", clock);
    ProfiledTeam& b = *blue;
    sim::Match profiled(gameConfig(100 + g), std::move(blue), std::move(yellow));
    profiled.setProbe(&clock);
    start = cpuSeconds();
    const sim::MatchResult p = profiled.run();
    profiled_wall += cpuSeconds() - start;
    same = same && p.final_hash == a.final_hash && p.ticks == a.ticks;
    ticks += a.ticks;
    robots.insert(robots.end(), b.robots.begin(), b.robots.end());
    robot_ticks += b.sampled_ticks;
  }
  const double tick_plain = plain_wall / static_cast<double>(ticks);
  const double tick_profiled = profiled_wall / static_cast<double>(ticks);
  // Robots driving to a target per tick (both teams, counted on the blue team's sampled ticks).
  const double calls_per_tick = 2.0 * static_cast<double>(robots.size()) /
                                std::max<double>(1.0, static_cast<double>(robot_ticks));
  const double controller = controllerSecondsPerCall(robots) * calls_per_tick;
  std::printf(
      "per-tick profile of bt vs fsm (%d games, %lld of %lld ticks timed, 1 in %d, %lld more "
      "left out as preempted; clock read %.0f ns, taken off):\n",
      games, static_cast<long long>(clock.samples()), static_cast<long long>(ticks), kSampleStride,
      static_cast<long long>(clock.dropped()), clock.readCost() * 1e9);
  std::printf(
      "  CPU time: unprofiled %.2f us/tick, profiled %.2f us/tick (%+.1f %%), same games: %s\n",
      tick_plain * 1e6, tick_profiled * 1e6, 100.0 * (tick_profiled / tick_plain - 1.0),
      same ? "yes" : "NO");
  double total = 0.0;
  for (int b = 0; b < kBuckets; ++b) total += clock.secondsPerTick(b);
  for (int b = 0; b < kBuckets; ++b) {
    double t = clock.secondsPerTick(b);
    if (b == kBehaviours) t -= controller;
    std::printf("  %-40s %7.0f ns/tick %5.1f %%\n",
                b == kBehaviours ? "behaviours (navigation, roles)" : kBucketNames[b], t * 1e9,
                100.0 * t / total);
    if (b == kBehaviours) {
      std::printf("  %-40s %7.0f ns/tick %5.1f %%\n", "controller (est., timed apart)",
                  controller * 1e9, 100.0 * controller / total);
    }
  }
  std::printf("  %-40s %7.0f ns/tick (sampled ticks; whole games %.0f ns/tick)\n", "sum",
              total * 1e9, tick_profiled * 1e9);
}

}  // namespace

int main(int argc, char** argv) {
  const int games = argc > 1 ? std::atoi(argv[1]) : 3;
  std::printf("bench_match: full 10-minute games with the automatic referee\n");
  benchGames("chaser", "chaser", games);
  benchGames("bt", "fsm", games);
  profileGames(games);
  benchSolverOrder(games);

  auto recorder = std::make_unique<Recorder>(team("bt"));
  Recorder& seen = *recorder;
  sim::Match m(gameConfig(7), std::move(recorder), team("fsm"));
  m.run();
  std::printf("coach tick cost (decide only; the behaviours are shared):\n");
  strategy::BtCoach bt;
  strategy::FsmCoach fsm;
  benchCoach(bt, seen.observations, seen.commands);
  benchCoach(fsm, seen.observations, seen.commands);
  return 0;
}
