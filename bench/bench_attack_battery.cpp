// bench_attack_battery: our attack (BT and FSM coaches, full team) from 32 starting layouts
// against a keeper-only defence (the opponents' goalkeeper is our own goalkeeper behaviour; their
// field robots are switched off and parked in our corners). Prints the goal rate and the time to
// goal per layout group, for each coach.
// Usage: bench_attack_battery [seconds per layout, default 30] [--physics NAME|FILE.yaml] [--list]
// (--list: one line per layout that did not score)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "vsss/app/physics.h"
#include "vsss/sim/match.h"
#include "vsss/sim/physics_profiles.h"
#include "vsss/strategy/bt_coach.h"
#include "vsss/strategy/coached_team.h"
#include "vsss/strategy/fsm_coach.h"

namespace {

using namespace vsss;

sim::SimConfig g_physics;  // --physics
using sim::Vec2;
using strategy::Role;

std::unique_ptr<strategy::CoachedTeam> team(const std::string& coach,
                                            strategy::RoleAssignment roles, bool attacking) {
  std::unique_ptr<strategy::Coach> c;
  if (coach == "fsm") {
    c = std::make_unique<strategy::FsmCoach>();
  } else {
    c = std::make_unique<strategy::BtCoach>();
  }
  auto t = std::make_unique<strategy::CoachedTeam>(std::move(c));
  t->coach().forceRoles(roles, attacking);
  return t;
}

struct Layout {
  std::string group;
  Vec2 ball;
  sim::Pose striker, assistant;
};

// Ball on a 4 x 4 grid over the field; our two field robots either behind the ball (toward our
// goal) or ahead of it (they must come round it).
sim::Pose onField(Vec2 p, double heading) {
  return {{std::clamp(p.x, -0.55, 0.55), std::clamp(p.y, -0.57, 0.57)}, heading};
}

std::vector<Layout> layouts() {
  std::vector<Layout> out;
  for (double x : {-0.45, -0.15, 0.15, 0.45}) {
    for (double y : {-0.45, -0.15, 0.15, 0.45}) {
      const double in = y > 0 ? -1.0 : 1.0;  // toward the middle
      out.push_back({"behind",
                     {x, y},
                     onField({x - 0.25, y + in * 0.05}, 0.0),
                     onField({x - 0.45, y + in * 0.30}, 0.3)});
      out.push_back({"ahead",
                     {x, y},
                     onField({x + 0.20, y + in * 0.10}, 2.5),
                     onField({x + 0.10, y + in * 0.35}, -1.0)});
    }
  }
  return out;
}

struct Run {
  bool goal = false;
  bool own_goal = false;
  bool stuck = false;  // no goal, and the ball moved less than 5 cm over the last 5 s
  double time = 0.0;   // s to the goal
  Vec2 ball_end;       // where the ball was at the end
};

Run play(const std::string& coach, const Layout& l, std::uint64_t seed, double limit) {
  sim::MatchConfig config;
  config.sim = g_physics;
  config.seed = seed;
  config.referee.automatic = false;
  config.begin_with_kickoff = false;
  config.vision = {0.002, 0.01, 0};  // as tournaments play
  sim::Placement p;
  p.ball = sim::BallState{l.ball, {0.0, 0.0}};
  p.robot(sim::Team::Blue, 0) = sim::Pose{{-0.70, 0.0}, sim::kPi / 2};
  p.robot(sim::Team::Blue, 1) = l.striker;
  p.robot(sim::Team::Blue, 2) = l.assistant;
  p.robot(sim::Team::Yellow, 0) = sim::Pose{{0.70, 0.0}, sim::kPi / 2};
  p.robot(sim::Team::Yellow, 1) = sim::Pose{{-0.64, 0.55}, 0.0};
  p.robot(sim::Team::Yellow, 2) = sim::Pose{{-0.64, -0.55}, 0.0};
  config.start = p;
  sim::Match m(config, team(coach, {Role::Goalkeeper, Role::Striker, Role::Assistant}, true),
               team("bt", {Role::Goalkeeper, Role::Fullback, Role::Wingback}, false));
  m.world().setRobotEnabled(sim::Team::Yellow, 1, false);
  m.world().setRobotEnabled(sim::Team::Yellow, 2, false);
  Run r;
  std::vector<Vec2> track;  // the ball, once per second
  while (m.world().state().time < limit) {
    if (m.world().state().tick % 60 == 0) track.push_back(m.world().state().ball.position);
    m.step();
    const auto& s = m.world().state();
    if (s.score.blue > 0 || s.score.yellow > 0) {
      r.goal = s.score.blue > 0;
      r.own_goal = s.score.yellow > 0;
      r.time = s.time;
      return r;
    }
  }
  r.ball_end = m.world().state().ball.position;
  r.stuck = track.size() > 5 && sim::distance(track.back(), track[track.size() - 6]) < 0.05;
  return r;
}

struct Tally {
  int runs = 0, goals = 0, own_goals = 0, stuck = 0;
  std::vector<double> times;
  void add(const Run& r) {
    ++runs;
    goals += r.goal;
    own_goals += r.own_goal;
    stuck += r.stuck;
    if (r.goal) times.push_back(r.time);
  }
  void print(const char* coach, const std::string& group) {
    std::sort(times.begin(), times.end());
    double mean = 0.0;
    for (double t : times) mean += t;
    mean = times.empty() ? 0.0 : mean / static_cast<double>(times.size());
    const double median = times.empty() ? 0.0 : times[times.size() / 2];
    std::printf("%-5s %-12s %6d %6d %9.1f%% %8.1f %8.1f %6d %6d\n", coach, group.c_str(), runs,
                goals, runs ? 100.0 * goals / runs : 0.0, mean, median, own_goals, stuck);
  }
};

}  // namespace

int main(int argc, char** argv) {
  double limit = 30.0;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      list = true;
    } else if (a == "--physics" && i + 1 < argc) {
      try {
        g_physics = app::loadPhysics(argv[++i]);
      } catch (const app::PhysicsError& e) {
        std::fprintf(stderr, "bench_attack_battery: --physics: %s\n", e.what());
        return 2;
      }
    } else {
      limit = std::atof(argv[i]);
    }
  }
  if (!(limit > 0.0)) {
    std::fprintf(stderr, "bench_attack_battery: seconds per layout must be > 0\n");
    return 2;
  }
  const std::vector<Layout> all = layouts();
  std::printf(
      "attack battery: %zu layouts, %.0f s each, against a keeper-only defence, vision "
      "noise 2 mm / 0.01 rad, physics %s\n",
      all.size(), limit, sim::describePhysics(g_physics).c_str());
  std::printf("%-5s %-12s %6s %6s %10s %8s %8s %6s %6s\n", "coach", "layouts", "runs", "goals",
              "goal rate", "mean s", "median s", "own", "stuck");
  for (const char* coach : {"bt", "fsm"}) {
    Tally total;
    std::vector<std::pair<std::string, Tally>> groups;
    for (const char* g : {"behind", "ahead", "ball x<-0.3", "ball x<0", "ball x<0.3", "ball x>0.3"})
      groups.push_back({g, {}});
    auto groupOf = [&](const std::string& name) -> Tally& {
      for (auto& g : groups)
        if (g.first == name) return g.second;
      groups.push_back({name, {}});
      return groups.back().second;
    };
    std::uint64_t seed = 1;
    for (const Layout& l : all) {
      const Run r = play(coach, l, seed++, limit);
      if (list && !r.goal)
        std::printf("%s no goal: %s ball (%.2f, %.2f), ended at (%.3f, %.3f)%s\n", coach,
                    l.group.c_str(), l.ball.x, l.ball.y, r.ball_end.x, r.ball_end.y,
                    r.stuck ? ", stuck" : "");
      total.add(r);
      groupOf(l.group).add(r);
      const char* band = l.ball.x < -0.3  ? "ball x<-0.3"
                         : l.ball.x < 0   ? "ball x<0"
                         : l.ball.x < 0.3 ? "ball x<0.3"
                                          : "ball x>0.3";
      groupOf(band).add(r);
    }
    for (auto& g : groups) g.second.print(coach, g.first);
    total.print(coach, "all");
  }
  return 0;
}
