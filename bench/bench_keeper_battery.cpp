// bench_keeper_battery: our goalkeeper against a grid of shots (positions, aims, speeds), shots
// banked off a side wall, and a second shot right after each save. Prints the save rate per kind
// and speed and what beat the keeper. The keeper is the coach's own (BT or FSM, same behaviour);
// the field defenders are switched off and parked up the field, so only the keeper defends.
// Usage: bench_keeper_battery [bt|fsm] [--list] [--physics NAME|FILE.yaml]
// (--list: one line per goal conceded)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vsss/app/physics.h"
#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/match.h"
#include "vsss/sim/physics_profiles.h"
#include "vsss/strategy/bt_coach.h"
#include "vsss/strategy/coached_team.h"
#include "vsss/strategy/fsm_coach.h"

namespace {

using namespace vsss;

sim::SimConfig g_physics;  // --physics
using sim::Vec2;

enum class Kind { Direct, Banked, Second };
constexpr const char* kKindName[] = {"direct", "banked", "second"};

// What beat the keeper, judged from the keeper and ball when the ball crossed the keeper's line.
enum class Beaten { Wedged, Stuck, WrongWay, TooSlow, DeflectedIn, Count };
constexpr const char* kBeatenName[] = {"wedged", "stuck", "wrong way", "too slow", "deflected in"};

// The smallest gap between the robot's corners and the field's walls, m.
double wallGap(const sim::FieldModel& f, const sim::Pose& pose, double half) {
  const Vec2 axis = sim::unitFromAngle(pose.heading);
  const Vec2 side{-axis.y, axis.x};
  double gap = 1e9;
  for (double a : {-1.0, 1.0}) {
    for (double b : {-1.0, 1.0}) {
      gap = std::min(gap,
                     f.signedDistanceInside(pose.position + axis * (a * half) + side * (b * half)));
    }
  }
  return gap;
}

enum class Outcome { Saved, Goal, Wide };

struct ShotResult {
  Outcome outcome = Outcome::Wide;
  Beaten beaten = Beaten::TooSlow;
  double saved_at = -1.0;  // s, when the keeper turned the ball away (saves only)
};

constexpr double kSettle = 1.0;      // s the keeper has to place itself before the shot
constexpr double kShotWindow = 3.0;  // s after a shot within which a goal counts
constexpr double kLineX = -0.70;     // m, the keeper's line (BehaviourParams)

std::unique_ptr<strategy::CoachedTeam> keeperTeam(const std::string& coach) {
  std::unique_ptr<strategy::Coach> c;
  if (coach == "fsm") {
    c = std::make_unique<strategy::FsmCoach>();
  } else {
    c = std::make_unique<strategy::BtCoach>();
  }
  auto team = std::make_unique<strategy::CoachedTeam>(std::move(c));
  team->coach().forceRoles(
      {strategy::Role::Goalkeeper, strategy::Role::Fullback, strategy::Role::Wingback}, false);
  return team;
}

std::unique_ptr<sim::Match> newMatch(const std::string& coach, std::uint64_t seed, Vec2 ball) {
  sim::MatchConfig config;
  config.sim = g_physics;
  config.seed = seed;
  config.referee.automatic = false;
  config.begin_with_kickoff = false;
  config.vision = {0.002, 0.01, 0};  // as tournaments play
  sim::Placement p;
  p.ball = sim::BallState{ball, {0.0, 0.0}};
  p.robot(sim::Team::Blue, 0) = sim::Pose{{kLineX, 0.0}, sim::kPi / 2};
  p.robot(sim::Team::Blue, 1) = sim::Pose{{0.55, 0.45}, 0.0};
  p.robot(sim::Team::Blue, 2) = sim::Pose{{0.55, -0.45}, 0.0};
  p.robot(sim::Team::Yellow, 0) = sim::Pose{{0.70, 0.0}, sim::kPi / 2};
  p.robot(sim::Team::Yellow, 1) = sim::Pose{{0.40, 0.58}, 0.0};
  p.robot(sim::Team::Yellow, 2) = sim::Pose{{0.40, -0.58}, 0.0};
  config.start = p;
  auto m =
      std::make_unique<sim::Match>(config, keeperTeam(coach), std::make_unique<sim::IdlePolicy>());
  m->world().setRobotEnabled(sim::Team::Blue, 1, false);
  m->world().setRobotEnabled(sim::Team::Blue, 2, false);
  return m;
}

void shoot(sim::Match& m, Vec2 from, Vec2 velocity) {
  sim::Placement p;
  p.ball = sim::BallState{from, velocity};
  m.world().place(p);
}

// Steps until the shot is decided: a goal, a save (the keeper turned the ball away) or the
// window is over. Leaves the match at that tick.
ShotResult playShot(sim::Match& m) {
  const double shot_at = m.world().state().time;
  const double half = m.world().config().robot.size / 2;
  ShotResult r;
  bool touched = false, crossed = false;
  Beaten at_cross = Beaten::TooSlow;
  std::vector<Vec2> keeper_track;
  const int goals_before = m.world().state().score.yellow;
  while (m.world().state().time - shot_at < kShotWindow) {
    const sim::BallState before = m.world().state().ball;
    m.step();
    const auto& s = m.world().state();
    const sim::RobotState& k = s.robot(sim::Team::Blue, 0);
    keeper_track.push_back(k.pose.position);
    const double gap = sim::distance(k.pose.position, s.ball.position);
    // The keeper touched the ball when the ball changed course beside it.
    if (gap < half * std::sqrt(2.0) + 0.03 && sim::distance(before.velocity, s.ball.velocity) > 0.1)
      touched = true;
    if (!crossed && s.ball.position.x < kLineX) {
      crossed = true;
      // Where the keeper stood and went when the ball passed its line.
      const std::size_t n = keeper_track.size();
      const Vec2 moved = keeper_track[n - 1] - keeper_track[n > 30 ? n - 30 : 0];
      const double need = s.ball.position.y - k.pose.position.y;
      if (sim::norm(moved) < 0.01 && wallGap(m.world().field(), k.pose, half) < 0.004) {
        at_cross = Beaten::Wedged;  // a corner on a wall, not moving
      } else if (sim::norm(moved) < 0.01) {
        at_cross = Beaten::Stuck;
      } else if (moved.y * need < 0 && std::abs(need) > half) {
        at_cross = Beaten::WrongWay;
      } else {
        at_cross = Beaten::TooSlow;
      }
    }
    if (s.score.yellow > goals_before) {
      r.outcome = Outcome::Goal;
      const bool still = at_cross == Beaten::Stuck || at_cross == Beaten::Wedged;
      r.beaten = touched && !still ? Beaten::DeflectedIn : at_cross;
      return r;
    }
    if (touched && s.ball.velocity.x > -0.05 && !crossed) {
      r.outcome = Outcome::Saved;
      r.saved_at = s.time;
      // Play on a little so a ball that dribbles back in still counts as a goal.
      const double until = s.time + 0.25;
      while (m.world().state().time < until) {
        m.step();
        if (m.world().state().score.yellow > goals_before) {
          r.outcome = Outcome::Goal;
          r.beaten = Beaten::DeflectedIn;
          return r;
        }
      }
      return r;
    }
  }
  r.outcome = touched ? Outcome::Saved : Outcome::Wide;
  return r;
}

struct Tally {
  int shots = 0, saved = 0, goals = 0, wide = 0;
  int beaten[static_cast<int>(Beaten::Count)] = {};
  void add(const ShotResult& r) {
    ++shots;
    if (r.outcome == Outcome::Saved) ++saved;
    if (r.outcome == Outcome::Wide) ++wide;
    if (r.outcome == Outcome::Goal) {
      ++goals;
      ++beaten[static_cast<int>(r.beaten)];
    }
  }
  double saveRate() const { return saved + goals > 0 ? 100.0 * saved / (saved + goals) : 0.0; }
};

struct Shot {
  Kind kind;
  Vec2 from;
  Vec2 velocity;
  double speed;
};

std::vector<Shot> grid() {
  std::vector<Shot> shots;
  const double speeds[] = {0.8, 1.2, 1.6};  // m/s as the ball leaves its spot
  // Straight at the goal mouth (posts at y = +-0.20) from nine spots.
  for (double x : {-0.35, -0.05, 0.25}) {
    for (double y : {-0.40, 0.0, 0.40}) {
      for (double aim : {-0.16, -0.06, 0.06, 0.16}) {
        for (double v : speeds) {
          const Vec2 d = Vec2{-0.75, aim} - Vec2{x, y};
          shots.push_back({Kind::Direct, {x, y}, d / sim::norm(d) * v, v});
        }
      }
    }
  }
  // Banked off a side wall (y = +-0.65) toward the goal: aimed at the goal point mirrored in
  // the wall.
  for (double x : {-0.30, 0.0, 0.30}) {
    for (double side : {-1.0, 1.0}) {
      for (double aim : {-0.10, 0.10}) {
        for (double v : {1.2, 1.6}) {
          const Vec2 from{x, -side * 0.30};
          const Vec2 mirrored{-0.75, side * 1.30 - aim};
          const Vec2 d = mirrored - from;
          shots.push_back({Kind::Banked, from, d / sim::norm(d) * v, v});
        }
      }
    }
  }
  return shots;
}

}  // namespace

int main(int argc, char** argv) {
  std::string coach = "bt";
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      list = true;
    } else if (a == "--physics" && i + 1 < argc) {
      try {
        g_physics = app::loadPhysics(argv[++i]);
      } catch (const app::PhysicsError& e) {
        std::fprintf(stderr, "bench_keeper_battery: --physics: %s\n", e.what());
        return 2;
      }
    } else if (a == "bt" || a == "fsm") {
      coach = a;
    } else {
      std::fprintf(stderr, "bench_keeper_battery: unknown argument '%s' (bt, fsm, --list)\n",
                   a.c_str());
      return 2;
    }
  }
  // One line per goal: the shot, where the keeper stood when it was fired, and why it went in.
  auto report = [&](const char* kind, sim::Match& m, Vec2 from, Vec2 v, double at,
                    const ShotResult& r) {
    if (!list || r.outcome != Outcome::Goal) return;
    std::printf(
        "goal: %-6s from (%.2f, %.2f) v (%.2f, %.2f) at %.2f s, %s; keeper now (%.3f, %.3f, %.0f "
        "deg)\n",
        kind, from.x, from.y, v.x, v.y, at, kBeatenName[static_cast<int>(r.beaten)],
        m.world().state().robot(sim::Team::Blue, 0).pose.position.x,
        m.world().state().robot(sim::Team::Blue, 0).pose.position.y,
        m.world().state().robot(sim::Team::Blue, 0).pose.heading * 180 / sim::kPi);
  };
  const std::vector<Shot> shots = grid();
  // [kind][speed index]
  const double speed_rows[] = {0.8, 1.2, 1.6};
  Tally by[3][3];
  Tally total;
  std::uint64_t seed = 1;
  for (const Shot& shot : shots) {
    auto m = newMatch(coach, seed++, shot.from);
    while (m->world().state().time < kSettle) m->step();
    shoot(*m, shot.from, shot.velocity);
    const ShotResult first = playShot(*m);
    report(kKindName[static_cast<int>(shot.kind)], *m, shot.from, shot.velocity, kSettle, first);
    const int si = shot.speed < 1.0 ? 0 : shot.speed < 1.4 ? 1 : 2;
    by[static_cast<int>(shot.kind)][si].add(first);
    total.add(first);
    if (first.outcome != Outcome::Saved) continue;
    // A follow-up from the other side of the field at the far half of the goal, fired 0.2 s
    // after the save, before the keeper is back on its line.
    while (m->world().state().time < first.saved_at + 0.2) m->step();
    const Vec2 keeper = m->world().state().robot(sim::Team::Blue, 0).pose.position;
    const double far = keeper.y >= 0 ? -1.0 : 1.0;
    const Vec2 from{-0.20, far * 0.25};
    const Vec2 d = Vec2{-0.75, far * 0.12} - from;
    const double fired = m->world().state().time;
    shoot(*m, from, d / sim::norm(d) * shot.speed);
    const ShotResult second = playShot(*m);
    if (list && second.outcome == Outcome::Goal)
      std::printf("after a save of: from (%.2f, %.2f) v (%.2f, %.2f) at %.2f s\n", shot.from.x,
                  shot.from.y, shot.velocity.x, shot.velocity.y, kSettle);
    report("second", *m, from, d / sim::norm(d) * shot.speed, fired, second);
    by[static_cast<int>(Kind::Second)][si].add(second);
    total.add(second);
  }

  std::printf(
      "keeper battery: %s coach's goalkeeper alone, %d shots (%zu on the grid + second "
      "shots), vision noise 2 mm / 0.01 rad, physics %s\n",
      coach.c_str(), total.shots, shots.size(), sim::describePhysics(g_physics).c_str());
  std::printf("%-8s %6s %6s %6s %6s %6s %10s\n", "kind", "m/s", "shots", "saved", "goals", "wide",
              "save rate");
  for (int k = 0; k < 3; ++k) {
    for (int s = 0; s < 3; ++s) {
      const Tally& t = by[k][s];
      if (t.shots == 0) continue;
      std::printf("%-8s %6.1f %6d %6d %6d %6d %9.1f%%\n", kKindName[k], speed_rows[s], t.shots,
                  t.saved, t.goals, t.wide, t.saveRate());
    }
  }
  std::printf("%-8s %6s %6d %6d %6d %6d %9.1f%%\n", "all", "", total.shots, total.saved,
              total.goals, total.wide, total.saveRate());
  std::printf("what beat the keeper (goals):\n%-8s", "kind");
  for (const char* b : kBeatenName) std::printf(" %13s", b);
  std::printf("\n");
  for (int k = 0; k < 3; ++k) {
    std::printf("%-8s", kKindName[k]);
    for (int b = 0; b < static_cast<int>(Beaten::Count); ++b) {
      int n = 0;
      for (int s = 0; s < 3; ++s) n += by[k][s].beaten[b];
      std::printf(" %13d", n);
    }
    std::printf("\n");
  }
  return 0;
}
