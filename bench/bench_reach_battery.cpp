// bench_reach_battery: how fast one robot reaches a still ball and strikes it, from many start
// poses, with the ball in the open, beside a side wall, beside an end wall and in the corners.
// The robot plays the shared Striker behaviour (the same for both coaches: the coach only picks
// roles, and here the roles are fixed); every other robot is switched off and parked out of the
// way. Prints, per ball group, how many runs reached the ball (touched it), struck it (moved it
// 0.15 m without sending it back toward our goal), and the mean and median times.
// Usage: bench_reach_battery [seconds per run, default 8] [--physics NAME|FILE.yaml] [--list]
// (--list: one line per run that did not strike)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "vsss/app/physics.h"
#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/match.h"
#include "vsss/sim/physics_profiles.h"
#include "vsss/strategy/behaviours.h"

namespace {

using namespace vsss;
using sim::Vec2;
using strategy::Role;

sim::SimConfig g_physics;  // --physics

// The shared behaviours with the roles fixed: robot 1 strikes; 0 and 2 are switched off.
class FixedRoles : public sim::TeamPolicy {
 public:
  std::string name() const override { return "striker"; }
  sim::TeamCommands tick(const sim::Observation& obs) override {
    return behaviours_.act(obs, {Role::Goalkeeper, Role::Striker, Role::Assistant});
  }

 private:
  strategy::Behaviours behaviours_;
};

struct Spot {
  std::string group;
  Vec2 ball;
};

std::vector<Spot> spots() {
  std::vector<Spot> out;
  for (Vec2 b : {Vec2{-0.30, 0.0}, Vec2{0.0, 0.25}, Vec2{0.30, -0.25}, Vec2{0.45, 0.10}})
    out.push_back({"open", b});
  // 7 cm from a side wall (y = +-0.65): the ball's centre 2.1 cm plus a finger's gap.
  for (double x : {-0.40, 0.0, 0.40})
    for (double y : {-0.58, 0.58}) out.push_back({"side wall", {x, y}});
  // Beside the end walls, outside the goal areas (|y| > 0.35) and their goal mouth.
  for (double x : {-0.68, 0.68})
    for (double y : {-0.42, 0.42}) out.push_back({"end wall", {x, y}});
  // In the corners, against the 45-degree corner triangles.
  for (double x : {-0.64, 0.64})
    for (double y : {-0.54, 0.54}) out.push_back({"corner", {x, y}});
  return out;
}

struct Run {
  double reached = -1.0;  // s to the first touch, or -1
  double struck = -1.0;   // s to the strike, or -1
};

Run play(const Spot& spot, const sim::Pose& start, std::uint64_t seed, double limit) {
  sim::MatchConfig config;
  config.sim = g_physics;
  config.seed = seed;
  config.referee.automatic = false;
  config.begin_with_kickoff = false;
  config.vision = {0.002, 0.01, 0};  // as tournaments play
  sim::Placement p;
  p.ball = sim::BallState{spot.ball, {0.0, 0.0}};
  // The other robots are parked inside the goals, away from every spot's start poses.
  p.robot(sim::Team::Blue, 0) = sim::Pose{{-0.80, -0.10}, 0.0};
  p.robot(sim::Team::Blue, 1) = start;
  p.robot(sim::Team::Blue, 2) = sim::Pose{{-0.80, 0.10}, 0.0};
  for (int i = 0; i < sim::kRobotsPerTeam; ++i)
    p.robot(sim::Team::Yellow, i) = sim::Pose{{0.80, -0.12 + 0.12 * i}, 0.0};
  config.start = p;
  sim::Match m(config, std::make_unique<FixedRoles>(), std::make_unique<sim::IdlePolicy>());
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    if (i != 1) m.world().setRobotEnabled(sim::Team::Blue, i, false);
    m.world().setRobotEnabled(sim::Team::Yellow, i, false);
  }
  Run r;
  while (m.world().state().time < limit) {
    m.step();
    const auto& s = m.world().state();
    const double moved = sim::distance(s.ball.position, spot.ball);
    if (r.reached < 0 && (moved > 0.02 || sim::norm(s.ball.velocity) > 0.10)) r.reached = s.time;
    if ((moved > 0.15 && s.ball.position.x > spot.ball.x - 0.03) || s.score.blue > 0) {
      r.struck = s.time;
      if (r.reached < 0) r.reached = s.time;
      return r;
    }
  }
  return r;
}

struct Tally {
  int runs = 0, reached = 0, struck = 0;
  std::vector<double> reach_times, strike_times;
  void add(const Run& r) {
    ++runs;
    if (r.reached >= 0) {
      ++reached;
      reach_times.push_back(r.reached);
    }
    if (r.struck >= 0) {
      ++struck;
      strike_times.push_back(r.struck);
    }
  }
  static double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double t : v) s += t;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  }
  void print(const std::string& group) const {
    std::printf("%-10s %5d %8d %7d %9.1f%% %9.2f %9.2f %9.2f %9.2f\n", group.c_str(), runs, reached,
                struck, runs ? 100.0 * struck / runs : 0.0, mean(reach_times), median(reach_times),
                mean(strike_times), median(strike_times));
  }
};

}  // namespace

int main(int argc, char** argv) {
  double limit = 8.0;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--physics" && i + 1 < argc) {
      try {
        g_physics = app::loadPhysics(argv[++i]);
      } catch (const app::PhysicsError& e) {
        std::fprintf(stderr, "bench_reach_battery: --physics: %s\n", e.what());
        return 2;
      }
    } else if (a == "--list") {
      list = true;
    } else {
      char* end = nullptr;
      limit = std::strtod(a.c_str(), &end);
      if (end == a.c_str() || *end != '\0') {
        std::fprintf(stderr,
                     "bench_reach_battery: unknown argument '%s' (seconds, --physics, --list)\n",
                     a.c_str());
        return 2;
      }
    }
  }
  if (!(limit > 0.0)) {
    std::fprintf(stderr, "bench_reach_battery: seconds per run must be > 0\n");
    return 2;
  }
  const sim::FieldModel field;
  const double half = g_physics.robot.size / 2;
  std::vector<std::pair<std::string, Tally>> groups;
  Tally total;
  std::uint64_t seed = 1;
  int runs = 0;
  for (const Spot& spot : spots()) {
    Tally* g = nullptr;
    for (auto& e : groups)
      if (e.first == spot.group) g = &e.second;
    if (!g) {
      groups.push_back({spot.group, {}});
      g = &groups.back().second;
    }
    // 8 directions 0.25 m from the ball, 3 headings each; poses whose body would not fit on the
    // field (or would touch the ball) are skipped.
    for (int d = 0; d < 8; ++d) {
      const double a = d * sim::kPi / 4;
      const Vec2 at = spot.ball + sim::unitFromAngle(a) * 0.25;
      if (!field.contains(at, half * std::sqrt(2.0) + 0.005)) continue;
      if (field.inGoalArea(sim::Side::Left, at) || field.inGoalArea(sim::Side::Right, at)) continue;
      for (double heading : {0.0, 2 * sim::kPi / 3, 4 * sim::kPi / 3}) {
        const Run r = play(spot, {at, heading}, seed++, limit);
        ++runs;
        g->add(r);
        total.add(r);
        if (list && r.struck < 0)
          std::printf("no strike: ball (%.2f, %.2f) robot (%.2f, %.2f, %.0f deg) reached %.2f s\n",
                      spot.ball.x, spot.ball.y, at.x, at.y, heading * 180 / sim::kPi, r.reached);
      }
    }
  }
  std::printf(
      "reach battery: %d runs (a still ball, one striker 0.25 m away in 8 directions x 3 "
      "headings), %.0f s each, vision noise 2 mm / 0.01 rad, physics %s\n",
      runs, limit, sim::describePhysics(g_physics).c_str());
  std::printf("%-10s %5s %8s %7s %10s %9s %9s %9s %9s\n", "ball", "runs", "reached", "struck",
              "strike %", "reach s", "med s", "strike s", "med s");
  for (const auto& e : groups) e.second.print(e.first);
  total.print("all");
  return 0;
}
