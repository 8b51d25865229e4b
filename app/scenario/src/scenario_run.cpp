#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <tuple>

#include "vsss/app/policies.h"
#include "vsss/app/scenario_runner.h"
#include "vsss/strategy/bt_coach.h"
#include "vsss/strategy/coached_team.h"
#include "vsss/strategy/roles_spec.h"

namespace vsss::app {
namespace {

using Outcome = ExpectationResult::Outcome;
using K = Condition::Kind;

std::unique_ptr<sim::TeamPolicy> policyFor(const TeamSetup& t) {
  if (t.policy == "scripted") return std::make_unique<sim::ScriptedPolicy>(t.script);
  if (t.policy == "bt" && !t.tree.empty()) return makePolicy("bt:" + t.tree);
  return makePolicy(t.policy);
}

std::string at(const Scenario& s, SourceSpot spot) {
  return s.file + ":" + std::to_string(spot.line) + ":" + std::to_string(spot.column);
}

std::string formatTime(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", t);
  return buf;
}

// m from `p` to the nearest point of `r` (0 inside): regions are boxes in the world frame.
double distanceOutside(const Region& r, sim::Vec2 p, const sim::FieldModel& f, sim::Team left) {
  const double s = sim::sign(r.team == left ? sim::Side::Left : sim::Side::Right);
  const double hx = f.halfLength();
  double x0 = r.x0, x1 = r.x1, y0 = r.y0, y1 = r.y1;
  auto span = [&](double a, double b, double half_width) {
    x0 = std::min(s * a, s * b);
    x1 = std::max(s * a, s * b);
    y0 = -half_width;
    y1 = half_width;
  };
  switch (r.kind) {
    case Region::Kind::Box:
      break;
    case Region::Kind::GoalArea:
      span(hx - f.goal_area_depth, hx, f.goal_area_width / 2);
      break;
    case Region::Kind::Goal:
      span(hx, hx + f.goal_depth, f.goal_width / 2);
      break;
    case Region::Kind::Half:
      return std::max(0.0, -s * p.x);
  }
  const double dx = std::max({x0 - p.x, 0.0, p.x - x1}), dy = std::max({y0 - p.y, 0.0, p.y - y1});
  return std::hypot(dx, dy);
}

// Everything the conditions look at, kept up to date tick by tick.
class Watch {
 public:
  Watch(const Scenario& s, sim::Match& m) : s_(s), m_(m) {
    for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
      if (const auto* c = coached(t)) last_roles_[sim::index(t)] = c->coach().roles();
    }
  }

  const strategy::CoachedTeam* coached(sim::Team t) const {
    return dynamic_cast<const strategy::CoachedTeam*>(&m_.policy(t));
  }

  // Called after every tick (and after a timeline event changed something).
  void update() {
    const auto& commands = m_.commands();
    restart_ = false;
    for (std::size_t i = seen_commands_; i < commands.size(); ++i) {
      restart_ = restart_ || sim::needsPlacement(commands[i].command.foul);
    }
    seen_commands_ = commands.size();
    const double now = m_.world().state().time;
    for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
      const int i = sim::index(t);
      prev_roles_[i] = last_roles_[i];
      if (const auto* c = coached(t)) last_roles_[i] = c->coach().roles();
      for (int r = 0; r < sim::kRobotsPerTeam; ++r) {
        if (prev_roles_[i][r] != last_roles_[i][r]) changes_[i].push_back(now);
      }
      while (!changes_[i].empty() && changes_[i].front() <= now - 1.0 + 1e-9)
        changes_[i].pop_front();
    }
  }

  // Whether `c` holds now; `why` says what was seen when it does not; `value` gets the checked
  // number when there is one (see quantityOf).
  bool holds(const Condition& c, std::string& why, double& value) const {
    const sim::WorldState& w = m_.world().state();
    const sim::FieldModel& f = m_.world().field();
    const int t = sim::index(c.team);
    switch (c.kind) {
      case K::Roles: {
        const auto& roles = last_roles_[t];
        why = "roles are " + strategy::describe(roles);
        if (c.robot >= 0) return roles[c.robot] == c.roles.front();
        std::vector<strategy::Role> have(roles.begin(), roles.end()), want = c.roles;
        std::sort(have.begin(), have.end());
        std::sort(want.begin(), want.end());
        return have == want;
      }
      case K::TeamState: {
        const std::string state = coached(c.team)->coach().teamState();
        why = "team_state is " + state;
        return state == c.value;
      }
      case K::Blackboard: {
        const auto& coach = static_cast<const strategy::BtCoach&>(coached(c.team)->coach());
        const bt::Entry* e = coach.tree().blackboard().find(c.key);
        const std::string value = e && e->hasValue() ? bt::toString(e->value()) : "(no value)";
        why = c.key + " is " + value;
        return value == c.value;
      }
      case K::Goal: {
        int goals = 0;
        for (const auto& g : m_.referee().goals())
          goals += !g.annulled && g.scorer == c.team ? 1 : 0;
        why = std::to_string(goals) + " goals by " + std::string(sim::toString(c.team));
        value = goals;
        return goals > 0;
      }
      case K::Foul: {
        for (const auto& r : m_.commands()) {
          const auto& cmd = r.command;
          if (cmd.foul == c.foul && (!c.foul_team || cmd.team == c.foul_team) &&
              (c.quadrant == sim::Quadrant::None || cmd.quadrant == c.quadrant)) {
            why = std::string(sim::toString(cmd.foul)) +
                  (cmd.team ? " " + std::string(sim::toString(*cmd.team)) : "") + " at " +
                  formatTime(static_cast<double>(r.tick) * m_.config().sim.dt);
            return true;
          }
        }
        why = "no such command yet";
        return false;
      }
      case K::BallIn: {
        char buf[64];
        std::snprintf(buf, sizeof buf, "the ball is at (%.3f, %.3f)", w.ball.position.x,
                      w.ball.position.y);
        why = buf;
        value = distanceOutside(c.region, w.ball.position, f, w.left_team);
        return c.region.contains(w.ball.position, f, w.left_team);
      }
      case K::RobotIn: {
        const sim::Vec2 p = w.robot(c.team, c.robot).pose.position;
        char buf[64];
        std::snprintf(buf, sizeof buf, "the robot is at (%.3f, %.3f)", p.x, p.y);
        why = buf;
        value = distanceOutside(c.region, p, f, w.left_team);
        return c.region.contains(p, f, w.left_team);
      }
      case K::ValidRoles: {
        const auto& spec = strategy::RolesSpec::builtin();
        auto problem = spec.checkChange(prev_roles_[t], last_roles_[t], restart_);
        if (problem) why = *problem;
        return !problem;
      }
      case K::InsideField: {
        const double tolerance = 0.003;  // m: Box2D's skin and slop
        if (!f.contains(w.ball.position, m_.config().sim.ball.radius - tolerance)) {
          why = "the ball left the field";
          return false;
        }
        for (sim::Team team : {sim::Team::Blue, sim::Team::Yellow}) {
          for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
            if (!f.contains(w.robot(team, i).pose.position,
                            m_.config().sim.robot.size / 2 - tolerance)) {
              why = std::string(sim::toString(team)) + " robot " + std::to_string(i) +
                    " left the field";
              return false;
            }
          }
        }
        return true;
      }
      case K::RoleChangeRate:
        why = std::to_string(changes_[t].size()) + " role changes in the last second";
        value = static_cast<double>(changes_[t].size());
        return static_cast<int>(changes_[t].size()) <= c.max_changes;
      case K::StillDuringStop: {
        const int moves = m_.counters(c.team).moves_while_stopped;
        why = std::to_string(moves) + " ticks of wheel commands outside GAME_ON";
        value = moves;
        return moves == 0;
      }
    }
    return false;
  }

 private:
  const Scenario& s_;
  sim::Match& m_;
  std::size_t seen_commands_ = 0;
  bool restart_ = false;
  std::array<strategy::RoleAssignment, sim::kTeams> last_roles_{}, prev_roles_{};
  std::array<std::deque<double>, sim::kTeams> changes_;
};

// What a condition's number is and its limit, or an empty name when it has none.
std::pair<std::string, std::optional<double>> quantityOf(const Condition& c) {
  const std::string team(sim::toString(c.team));
  switch (c.kind) {
    case K::Goal:
      return {"goals by " + team, 1.0};
    case K::BallIn:
      return {"ball's distance outside " + c.region.describe() + " (m)", 0.0};
    case K::RobotIn:
      return {team + " " + std::to_string(c.robot) + "'s distance outside " + c.region.describe() +
                  " (m)",
              0.0};
    case K::RoleChangeRate:
      return {team + " role changes in the last second", static_cast<double>(c.max_changes)};
    case K::StillDuringStop:
      return {team + " ticks of wheel commands outside GAME_ON", 0.0};
    default:
      return {"", std::nullopt};
  }
}

void applyEvent(const Scenario& s, const TimelineEvent& e, sim::Match& m) {
  sim::World& w = m.world();
  sim::Placement p;
  switch (e.kind) {
    case TimelineEvent::Kind::Referee:
      m.order(e.command);
      return;
    case TimelineEvent::Kind::Kick:
      p.ball = sim::BallState{w.state().ball.position, e.ball.velocity};
      break;
    case TimelineEvent::Kind::TeleportBall:
      p.ball = e.ball;
      break;
    case TimelineEvent::Kind::TeleportRobot:
      p.robot(e.team, e.robot) = e.pose;
      break;
    case TimelineEvent::Kind::SwitchOff:
      w.setRobotEnabled(e.team, e.robot, false);
      return;
    case TimelineEvent::Kind::SwitchOn:
      w.setRobotEnabled(e.team, e.robot, true);
      return;
  }
  if (auto why = w.checkPlacement(p)) {
    throw ScenarioError(at(s, e.spot) + ": impossible placement at " + formatTime(e.at) + ": " +
                        *why);
  }
  w.place(p);
}

}  // namespace

const char* toString(ExpectationResult::Outcome o) {
  switch (o) {
    case Outcome::Passed:
      return "PASS";
    case Outcome::Failed:
      return "FAIL";
    case Outcome::NotReached:
      return "----";
  }
  return "?";
}

std::string replayCommand(const Scenario& s, double from, double to) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " --seed %llu --from %.2f --to %.2f",
                static_cast<unsigned long long>(s.seed), std::max(0.0, from), to);
  return "vsss replay " + s.file + buf + " --out replay-" + s.name;
}

ScenarioResult runScenario(const Scenario& s, const RunOptions& options) {
  sim::MatchConfig config;
  config.seed = s.seed;
  config.first_left = s.left_team;
  config.first_kickoff = s.left_team;
  config.start = s.start;
  config.begin_with_kickoff = false;
  config.referee.automatic = s.automatic_referee;
  config.referee.half_duration = s.half_duration;
  config.vision = s.vision;
  config.sim = s.physics;
  config.record = true;
  config.description = s.name + " (" + s.file + ")";
  sim::Match m(config, policyFor(s.team(sim::Team::Blue)), policyFor(s.team(sim::Team::Yellow)));
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    const TeamSetup& setup = s.team(t);
    if (!setup.roles && !setup.attacking) continue;
    auto& team = dynamic_cast<strategy::CoachedTeam&>(m.policy(t));
    const strategy::RoleAssignment roles = setup.roles.value_or(team.coach().roles());
    const auto* group = strategy::RolesSpec::builtin().groupOf(roles);
    if (!group) {
      throw ScenarioError(s.file + ": starting roles " + strategy::describe(roles) +
                          " are not a valid composition");
    }
    // The team state as given (start.team_state), else the one the roles' group implies.
    team.coach().forceRoles(roles, setup.attacking.value_or(group->name == "attack"));
  }

  ScenarioResult out;
  struct Item {
    const Condition* c;
    std::string section;
  };
  std::vector<Item> items;
  for (const auto& c : s.eventually) items.push_back({&c, "eventually"});
  for (const auto& c : s.always) items.push_back({&c, "always"});
  for (const auto& c : s.never) items.push_back({&c, "never"});
  for (const Item& it : items) {
    out.expectations.push_back({it.section, it.c->describe()});
    std::tie(out.expectations.back().quantity, out.expectations.back().threshold) =
        quantityOf(*it.c);
  }

  Watch watch(s, m);
  std::size_t next_event = 0;
  auto applyDue = [&] {
    while (next_event < s.timeline.size() &&
           s.timeline[next_event].at <= m.world().state().time + 1e-9) {
      applyEvent(s, s.timeline[next_event++], m);
    }
  };
  auto fail = [&](std::size_t i, const std::string& why) {
    out.expectations[i].outcome = Outcome::Failed;
    out.expectations[i].time = m.world().state().time;
    out.expectations[i].detail = why;
    out.failed = i;
    out.failure_tick = m.world().state().tick;
    out.failure_time = m.world().state().time;
  };

  while (!out.failed) {
    applyDue();
    m.step();
    watch.update();
    const double now = m.world().state().time;
    bool all_met = !s.eventually.empty();
    for (std::size_t i = 0; i < items.size() && !out.failed; ++i) {
      ExpectationResult& r = out.expectations[i];
      const Condition& c = *items[i].c;
      std::string why;
      double value = std::nan("");
      const bool holds = watch.holds(c, why, value);
      if (std::isfinite(value) && !r.quantity.empty()) r.series.emplace_back(now, value);
      if (items[i].section == "eventually") {
        if (r.outcome == Outcome::Passed) continue;
        if (holds) {
          r.outcome = Outcome::Passed;
          r.time = now;
        } else if (now > c.within + 1e-9) {
          fail(i, "not met within " + formatTime(c.within) + " (" + why + ")");
        } else {
          all_met = false;
        }
      } else if (items[i].section == "always" ? !holds : holds) {
        fail(i, why);
      }
    }
    if (out.failed || all_met || now + 1e-9 >= s.time_limit || m.finished()) break;
  }
  // Unmet goals at the time limit.
  for (std::size_t i = 0; i < items.size() && !out.failed; ++i) {
    if (items[i].section == "eventually" && out.expectations[i].outcome != Outcome::Passed) {
      fail(i, "not met within " + formatTime(items[i].c->within));
    }
  }
  if (!out.failed) {
    for (auto& r : out.expectations) {
      if (r.outcome == Outcome::NotReached) r.outcome = Outcome::Passed;  // held to the end
    }
  }
  // Play on a little so a report can show what followed a failure, or as far as a replay asks.
  const double until =
      std::max(out.failed ? out.failure_time + options.after_failure : 0.0, options.play_until);
  while (m.world().state().time + 1e-9 < until && !m.finished()) {
    applyDue();
    m.step();
  }
  out.passed = !out.failed;
  out.end_time = m.world().state().time;
  out.recording = *m.recording();
  return out;
}

}  // namespace vsss::app
