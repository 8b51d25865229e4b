// Strict reading of scenario files: every key is known, every value has the right type and
// range, and every error names the file, line and column.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vsss/app/input.h"
#include "vsss/app/physics.h"
#include "vsss/app/policies.h"
#include "vsss/app/scenario.h"
#include "vsss/bt/suggest.h"
#include "vsss/sim/state_limits.h"
#include "vsss/sim/world.h"
#include "vsss/strategy/coach_state.h"
#include "vsss/strategy/roles_spec.h"

namespace vsss::app {
namespace {

using strategy::Role;

constexpr double kDegrees = sim::kPi / 180.0;

// Ranges of the numbers a scenario holds (docs/INPUT.md), by what a VSSS game can mean.
constexpr double kMaxSeconds = 1200.0;      // s: a 10-minute game plus overtime
constexpr double kMaxHeadingDeg = 720.0;    // degrees: two turns either way
constexpr double kMaxWheel = 50.0;          // rad/s: the motor limit (sim_config.h)
constexpr double kMaxPositionSd = 0.1;      // m: 10 cm of vision noise is already no vision
constexpr double kMaxHeadingSd = sim::kPi;  // rad
constexpr double kMaxCoordinate = 2.0;      // m: region bounds; the field is 1.5 x 1.3 m

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const auto m = at.Mark();
    throw ScenarioError(file_ + ":" + std::to_string(m.line + 1) + ":" +
                        std::to_string(m.column + 1) + ": " + what);
  }
  SourceSpot spot(const YAML::Node& n) const { return {n.Mark().line + 1, n.Mark().column + 1}; }

  // Checks that `n` is a mapping whose keys are all in `allowed`.
  void keys(const YAML::Node& n, const char* what,
            std::initializer_list<std::string_view> allowed) const {
    if (!n.IsMap()) fail(n, std::string(what) + " must be a mapping");
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(kv.first, "unknown key '" + key + "' in " + what + bt::didYouMean(key, allowed) +
                           " (known: " + list + ")");
      }
    }
  }
  YAML::Node need(const YAML::Node& map, const char* key, const char* what) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, std::string(what) + " needs '" + key + "'");
    return n;
  }

  std::string text(const YAML::Node& n, const char* what) const {
    if (!n.IsScalar()) fail(n, std::string(what) + " must be a text");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const char* what) const {
    if (!n.IsScalar()) fail(n, std::string(what) + " must be a number");
    const std::string& s = n.Scalar();
    try {  // strict: decimal, whole text, finite (no hex, .inf, .nan)
      return parseNumber(s, what, {-1e300, 1e300, ""});
    } catch (const std::invalid_argument&) {
      fail(n, std::string(what) + " must be a number, not '" + s + "'");
    }
  }
  double inRange(const YAML::Node& n, const char* what, const NumberRange& range) const {
    const double v = number(n, what);
    const bool inside = (range.above ? v > range.lo : v >= range.lo) && v <= range.hi;
    if (!inside) fail(n, std::string(what) + " must be " + describe(range));
    return v;
  }
  // A time in a scenario, s.
  double seconds(const YAML::Node& n, const char* what) const {
    return inRange(n, what, {0.0, kMaxSeconds, "s"});
  }
  int integer(const YAML::Node& n, const char* what, int lo, int hi) const {
    const double v = number(n, what);
    if (v != std::floor(v) || v < lo || v > hi) {
      fail(n, std::string(what) + " must be a whole number from " + std::to_string(lo) + " to " +
                  std::to_string(hi));
    }
    return static_cast<int>(v);
  }
  sim::Team team(const YAML::Node& n) const {
    const std::string s = text(n, "a team");
    if (s == "blue") return sim::Team::Blue;
    if (s == "yellow") return sim::Team::Yellow;
    fail(n, "unknown team '" + s + "' (blue or yellow)");
  }
  Role role(const YAML::Node& n) const {
    const std::string s = text(n, "a role");
    if (auto r = strategy::roleFromString(s)) return *r;
    fail(n, "unknown role '" + s +
                "' (Goalkeeper, Striker, Assistant, Fullback, Wingback, PenaltyKicker, "
                "PenaltyDefender)");
  }
  std::vector<double> numbers(const YAML::Node& n, const char* what, std::size_t lo, std::size_t hi,
                              const NumberRange& range = {-1e300, 1e300, ""}) const {
    if (!n.IsSequence() || n.size() < lo || n.size() > hi) {
      fail(n, std::string(what) + " must be a list of " + std::to_string(lo) +
                  (hi > lo ? " or " + std::to_string(hi) : std::string()) + " numbers");
    }
    std::vector<double> out;
    for (const auto& v : n) out.push_back(inRange(v, what, range));
    return out;
  }
  sim::Vec2 vec(const YAML::Node& n, const char* what,
                const NumberRange& range = {-kMaxCoordinate, kMaxCoordinate, "m"}) const {
    const auto v = numbers(n, what, 2, 2, range);
    return {v[0], v[1]};
  }
  // A ball velocity, m/s: each component, then the speed, within the world's limit.
  sim::Vec2 velocity(const YAML::Node& n, const char* what) const {
    constexpr double kMax = sim::StateLimits::kMaxBallSpeed;
    const sim::Vec2 v = vec(n, what, {-kMax, kMax, "m/s"});
    if (std::hypot(v.x, v.y) > kMax) {
      fail(n, std::string(what) + " is faster than the " + std::to_string(int(kMax)) +
                  " m/s a ball can move");
    }
    return v;
  }
  // [x, y] or [x, y, heading in degrees]
  sim::Pose pose(const YAML::Node& n, const char* what) const {
    const auto v = numbers(n, what, 2, 3);
    const sim::Vec2 p{v[0], v[1]};
    if (v.size() == 3 && std::fabs(v[2]) > kMaxHeadingDeg) {
      fail(n[2], "a heading must be in [-720, 720] degrees");
    }
    return {p, v.size() == 3 ? v[2] * kDegrees : 0.0};
  }
  void inField(const YAML::Node& n, sim::Vec2 p, const char* what) const {
    if (!field_.contains(p)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, " at (%.3f, %.3f) is outside the field", p.x, p.y);
      fail(n, what + std::string(buf));
    }
  }
  sim::BallState ball(const YAML::Node& n) const {
    sim::BallState b;
    if (n.IsSequence()) {
      b.position = vec(n, "the ball's position");
    } else {
      keys(n, "the ball", {"position", "velocity"});
      b.position = vec(need(n, "position", "the ball"), "the ball's position");
      if (n["velocity"]) b.velocity = velocity(n["velocity"], "the ball's velocity (m/s)");
    }
    inField(n, b.position, "the ball");
    return b;
  }
  Region region(const YAML::Node& n) const {
    keys(n, "a region", {"x", "y", "goal_area", "goal", "half"});
    Region r;
    if (n["x"] || n["y"]) {
      if (n["goal_area"] || n["goal"] || n["half"])
        fail(n, "a region is a box or a named area, not both");
      r.kind = Region::Kind::Box;
      const sim::Vec2 x = n["x"] ? vec(n["x"], "a region's x range") : sim::Vec2{-1.0, 1.0};
      const sim::Vec2 y = n["y"] ? vec(n["y"], "a region's y range") : sim::Vec2{-1.0, 1.0};
      if (x.x > x.y || y.x > y.y) fail(n, "a region's ranges must be [low, high]");
      r.x0 = x.x, r.x1 = x.y, r.y0 = y.x, r.y1 = y.y;
      return r;
    }
    int named = 0;
    for (auto [key, kind] :
         {std::pair{"goal_area", Region::Kind::GoalArea}, std::pair{"goal", Region::Kind::Goal},
          std::pair{"half", Region::Kind::Half}}) {
      if (!n[key]) continue;
      ++named;
      r.kind = kind;
      r.team = team(n[key]);
    }
    if (named != 1) fail(n, "a region needs x/y ranges or one of goal_area, goal, half");
    return r;
  }
  sim::RefereeCommand command(const YAML::Node& n) const {
    sim::RefereeCommand c;
    const YAML::Node name = n.IsMap() ? need(n, "command", "a referee command") : n;
    if (n.IsMap()) keys(n, "a referee command", {"command", "team", "quadrant"});
    const auto foul = sim::foulFromString(text(name, "a referee command"));
    if (!foul) {
      fail(name, "unknown referee command '" + name.Scalar() +
                     "' (KICKOFF, PENALTY_KICK, GOAL_KICK, FREE_BALL, STOP, GAME_ON, HALT)");
    }
    if (*foul == sim::Foul::FreeKick) fail(name, "FREE_KICK is never given by the referee");
    c.foul = *foul;
    if (n.IsMap() && n["team"]) c.team = team(n["team"]);
    if (n.IsMap() && n["quadrant"]) c.quadrant = quadrant(n["quadrant"]);
    const bool team_restart = c.foul == sim::Foul::Kickoff || c.foul == sim::Foul::PenaltyKick ||
                              c.foul == sim::Foul::GoalKick;
    if (team_restart && !c.team) fail(n, std::string(sim::toString(c.foul)) + " needs a team");
    if (c.foul == sim::Foul::FreeBall && c.quadrant == sim::Quadrant::None) {
      fail(n, "FREE_BALL needs a quadrant (Q1..Q4)");
    }
    return c;
  }
  sim::Quadrant quadrant(const YAML::Node& n) const {
    const std::string s = text(n, "a quadrant");
    for (auto q : {sim::Quadrant::Q1, sim::Quadrant::Q2, sim::Quadrant::Q3, sim::Quadrant::Q4}) {
      if (sim::toString(q) == s) return q;
    }
    fail(n, "unknown quadrant '" + s + "' (Q1, Q2, Q3, Q4)");
  }

 private:
  const std::string& file_;
  sim::FieldModel field_;
};

TeamSetup readTeam(const Reader& r, const YAML::Node& n, const std::string& dir) {
  r.keys(n, "a team", {"policy", "tree", "script"});
  TeamSetup t;
  const YAML::Node policy = r.need(n, "policy", "a team");
  t.policy = r.text(policy, "a policy");
  const auto names = policyNames();
  if (t.policy != "scripted" && std::find(names.begin(), names.end(), t.policy) == names.end()) {
    r.fail(policy, "unknown policy '" + t.policy + "' (bt, fsm, idle, chaser, scripted)");
  }
  if (n["tree"]) {
    if (t.policy != "bt") r.fail(n["tree"], "only a bt team takes a tree");
    const std::filesystem::path p(r.text(n["tree"], "a tree file"));
    t.tree = p.is_absolute() ? p.string() : (std::filesystem::path(dir) / p).string();
    try {  // a regular file below the cap: never a device or FIFO that reads for ever
      checkInputFile(t.tree, kMaxTreeBytes);
    } catch (const std::invalid_argument& e) {
      r.fail(n["tree"], std::string("the tree file ") + e.what());
    }
  }
  if (n["script"]) {
    if (t.policy != "scripted") r.fail(n["script"], "only a scripted team takes a script");
    const YAML::Node script = n["script"];
    if (!script.IsSequence()) r.fail(script, "a script must be a list of {at, robot, wheels}");
    for (const auto& row : script) {
      r.keys(row, "a script row", {"at", "robot", "wheels"});
      const auto w = r.numbers(r.need(row, "wheels", "a script row"), "wheels (rad/s)", 2, 2,
                               {-kMaxWheel, kMaxWheel, "rad/s"});
      t.script.push_back({r.seconds(r.need(row, "at", "a script row"), "at (s)"),
                          r.integer(r.need(row, "robot", "a script row"), "robot", 0, 2),
                          {w[0], w[1]}});
    }
  } else if (t.policy == "scripted") {
    r.fail(n, "a scripted team needs a script");
  }
  return t;
}

void readStart(const Reader& r, const YAML::Node& n, Scenario& s) {
  r.keys(n, "start", {"ball", "blue", "yellow", "roles", "team_state"});
  sim::Placement p = sim::kickoffLineup(sim::FieldModel{}, s.left_team);
  if (n["ball"]) p.ball = r.ball(n["ball"]);
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    const YAML::Node robots = n[std::string(sim::toString(t))];
    if (!robots) continue;
    if (!robots.IsSequence() || robots.size() != 3) {
      r.fail(robots, "a team's start is a list of three poses [x, y, heading_degrees]");
    }
    for (int i = 0; i < 3; ++i) {
      p.robot(t, i) = r.pose(robots[i], "a robot's pose");
      r.inField(robots[i], p.robot(t, i)->position, "the robot");
    }
  }
  if (auto why = sim::checkLayout(p, sim::FieldModel{})) r.fail(n, "impossible start: " + *why);
  s.start = p;
  if (const YAML::Node roles = n["roles"]) {
    r.keys(roles, "start roles", {"blue", "yellow"});
    for (const auto& kv : roles) {
      const sim::Team t = r.team(kv.first);
      TeamSetup& team = s.teams[sim::index(t)];
      if (!isCoachedPolicy(team.policy)) {
        r.fail(kv.first, "starting roles need a bt or fsm team");
      }
      if (!kv.second.IsSequence() || kv.second.size() != 3) {
        r.fail(kv.second, "starting roles are a list of three roles, by robot id");
      }
      strategy::RoleAssignment a{};
      for (int i = 0; i < 3; ++i) a[i] = r.role(kv.second[i]);
      const auto* group = strategy::RolesSpec::builtin().groupOf(a);
      if (!group) {
        r.fail(kv.second, "starting roles " + strategy::describe(a) +
                              " are not a valid composition (docs/TEAM.md)");
      }
      team.roles = a;
    }
  }
  // The coach's team state (its blackboard's team_state for bt, its state for fsm): attacking
  // or defending; with starting roles it must agree with their group.
  if (const YAML::Node states = n["team_state"]) {
    r.keys(states, "start team_state", {"blue", "yellow"});
    for (const auto& kv : states) {
      const sim::Team t = r.team(kv.first);
      TeamSetup& team = s.teams[sim::index(t)];
      if (!isCoachedPolicy(team.policy)) r.fail(kv.first, "a team state needs a bt or fsm team");
      const std::string state = r.text(kv.second, "a team state");
      if (state != "attacking" && state != "defending") {
        r.fail(kv.second,
               "unknown team state '" + state + "' (attacking, defending)" +
                   bt::didYouMean(state, std::vector<std::string>{"attacking", "defending"}));
      }
      team.attacking = state == "attacking";
      // Without start.roles the coach keeps its own first roles (CoachState: the defense group).
      const strategy::RoleAssignment roles = team.roles.value_or(strategy::CoachState{}.roles);
      const bool attack_roles = strategy::RolesSpec::builtin().groupOf(roles)->name == "attack";
      if (attack_roles != *team.attacking) {
        r.fail(kv.second, "team state " + state + " contradicts the " +
                              (team.roles ? "starting roles " : "coach's first roles ") +
                              strategy::describe(roles) + " (the " +
                              (attack_roles ? "attack" : "defense") + " group; set start.roles)");
      }
    }
  }
}

TimelineEvent readEvent(const Reader& r, const YAML::Node& n) {
  r.keys(n, "a timeline event",
         {"at", "referee", "kick", "teleport_ball", "teleport_robot", "switch_off", "switch_on"});
  TimelineEvent e;
  e.spot = r.spot(n);
  e.at = r.seconds(r.need(n, "at", "a timeline event"), "at (s)");
  int actions = 0;
  if (n["referee"]) {
    ++actions;
    e.kind = TimelineEvent::Kind::Referee;
    e.command = r.command(n["referee"]);
  }
  if (n["kick"]) {
    ++actions;
    e.kind = TimelineEvent::Kind::Kick;
    e.ball.velocity = r.velocity(n["kick"], "a kick's velocity (m/s)");
  }
  if (n["teleport_ball"]) {
    ++actions;
    e.kind = TimelineEvent::Kind::TeleportBall;
    e.ball = r.ball(n["teleport_ball"]);
  }
  for (auto [key, kind] : {std::pair{"teleport_robot", TimelineEvent::Kind::TeleportRobot},
                           std::pair{"switch_off", TimelineEvent::Kind::SwitchOff},
                           std::pair{"switch_on", TimelineEvent::Kind::SwitchOn}}) {
    const YAML::Node a = n[key];
    if (!a) continue;
    ++actions;
    e.kind = kind;
    if (kind == TimelineEvent::Kind::TeleportRobot) {
      r.keys(a, key, {"team", "robot", "pose"});
      e.pose = r.pose(r.need(a, "pose", key), "a robot's pose");
      r.inField(a["pose"], e.pose.position, "the robot");
    } else {
      r.keys(a, key, {"team", "robot"});
    }
    e.team = r.team(r.need(a, "team", key));
    e.robot = r.integer(r.need(a, "robot", key), "robot", 0, 2);
  }
  if (actions != 1) {
    r.fail(n,
           "a timeline event needs exactly one of referee, kick, teleport_ball, "
           "teleport_robot, switch_off, switch_on");
  }
  return e;
}

Condition readCondition(const Reader& r, const YAML::Node& n, const std::string& section,
                        const Scenario& s) {
  using K = Condition::Kind;
  Condition c;
  c.spot = r.spot(n);
  if (!n.IsMap()) r.fail(n, "an expectation is a mapping with one condition");
  const bool eventually = section == "eventually";
  std::vector<std::string> conditions;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "within") {
      if (!eventually) r.fail(kv.first, "'within' belongs to eventually goals only");
      c.within = r.seconds(kv.second, "within (s)");
      if (c.within > s.time_limit) r.fail(kv.second, "within is past the scenario's time_limit");
      continue;
    }
    conditions.push_back(key);
  }
  static const std::vector<std::string> event_kinds = {"goal", "foul"};
  static const std::vector<std::string> state_kinds = {"roles", "team_state", "blackboard",
                                                       "ball_in", "robot_in"};
  static const std::vector<std::string> invariant_kinds = {
      "valid_roles", "inside_field", "max_role_changes_per_second", "still_during_stop"};
  // A key that is no condition at all is a typo (e.g. "witihn"): name it, with the closest key.
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    std::vector<std::string> known = {"within"};
    for (const auto* l : {&event_kinds, &state_kinds, &invariant_kinds})
      known.insert(known.end(), l->begin(), l->end());
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      r.fail(kv.first, "unknown key '" + key + "' in an expectation" + bt::didYouMean(key, known));
    }
  }
  if (conditions.size() != 1) r.fail(n, "an expectation needs exactly one condition");
  if (eventually && !n["within"]) c.within = s.time_limit;
  const std::string kind = conditions.front();
  const YAML::Node v = n[kind];

  auto coachedTeam = [&](const YAML::Node& at) {
    const sim::Team t = r.team(at);
    const std::string& p = s.team(t).policy;
    if (!isCoachedPolicy(p))
      r.fail(at, "the " + std::string(sim::toString(t)) + " team (" + p + ") has no coach");
    return t;
  };

  auto listed = [&](const std::vector<std::string>& l) {
    return std::find(l.begin(), l.end(), kind) != l.end();
  };
  const bool allowed = section == "always" ? listed(state_kinds) || listed(invariant_kinds)
                                           : listed(state_kinds) || listed(event_kinds);
  if (!allowed) {
    if (listed(state_kinds) || listed(event_kinds) || listed(invariant_kinds)) {
      r.fail(n.begin()->first, "'" + kind + "' cannot be used in " + section);
    }
    r.fail(n.begin()->first, "unknown condition '" + kind + "'");
  }

  if (kind == "roles") {
    c.kind = K::Roles;
    r.keys(v, "roles", {"team", "robot", "role", "set"});
    c.team = coachedTeam(r.need(v, "team", "roles"));
    if (v["set"]) {
      if (v["robot"] || v["role"]) r.fail(v, "roles takes robot+role or set, not both");
      if (!v["set"].IsSequence() || v["set"].size() != 3)
        r.fail(v["set"], "a role set lists three roles");
      for (const auto& role : v["set"]) c.roles.push_back(r.role(role));
    } else {
      c.robot = r.integer(r.need(v, "robot", "roles"), "robot", 0, 2);
      c.roles.push_back(r.role(r.need(v, "role", "roles")));
    }
  } else if (kind == "team_state") {
    c.kind = K::TeamState;
    r.keys(v, "team_state", {"team", "is"});
    c.team = coachedTeam(r.need(v, "team", "team_state"));
    c.value = r.text(r.need(v, "is", "team_state"), "a team state");
    if (c.value != "attacking" && c.value != "defending") {
      r.fail(v["is"], "a team state is attacking or defending");
    }
  } else if (kind == "blackboard") {
    c.kind = K::Blackboard;
    r.keys(v, "blackboard", {"team", "key", "is"});
    c.team = r.team(r.need(v, "team", "blackboard"));
    if (s.team(c.team).policy != "bt") r.fail(v["team"], "only a bt team has a blackboard");
    c.key = r.text(r.need(v, "key", "blackboard"), "a blackboard key");
    c.value = r.text(r.need(v, "is", "blackboard"), "a blackboard value");
  } else if (kind == "goal") {
    c.kind = K::Goal;
    c.team = r.team(v);
  } else if (kind == "foul") {
    c.kind = K::Foul;
    const YAML::Node name = v.IsMap() ? r.need(v, "command", "foul") : v;
    if (v.IsMap()) r.keys(v, "foul", {"command", "team", "quadrant"});
    const auto f = sim::foulFromString(r.text(name, "a referee command"));
    if (!f) r.fail(name, "unknown referee command '" + name.Scalar() + "'");
    c.foul = *f;
    if (v.IsMap() && v["team"]) c.foul_team = r.team(v["team"]);
    if (v.IsMap() && v["quadrant"]) c.quadrant = r.quadrant(v["quadrant"]);
  } else if (kind == "ball_in") {
    c.kind = K::BallIn;
    c.region = r.region(v);
  } else if (kind == "robot_in") {
    c.kind = K::RobotIn;
    r.keys(v, "robot_in", {"team", "robot", "region"});
    c.team = r.team(r.need(v, "team", "robot_in"));
    c.robot = r.integer(r.need(v, "robot", "robot_in"), "robot", 0, 2);
    c.region = r.region(r.need(v, "region", "robot_in"));
  } else if (kind == "valid_roles") {
    c.kind = K::ValidRoles;
    c.team = coachedTeam(v);
  } else if (kind == "inside_field") {
    c.kind = K::InsideField;
    if (!v.IsScalar() || v.Scalar() != "true") r.fail(v, "inside_field takes true");
  } else if (kind == "max_role_changes_per_second") {
    c.kind = K::RoleChangeRate;
    r.keys(v, "max_role_changes_per_second", {"team", "at_most"});
    c.team = coachedTeam(r.need(v, "team", "max_role_changes_per_second"));
    c.max_changes =
        r.integer(r.need(v, "at_most", "max_role_changes_per_second"), "at_most", 0, 1000);
  } else {
    c.kind = K::StillDuringStop;
    c.team = r.team(v);
  }
  return c;
}

}  // namespace

namespace {

Scenario parseRoot(const YAML::Node& root, const std::string& file);

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = loadYamlDocument(text, file);  // one document, no duplicate keys
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(e.what());
  }
  try {
    return parseRoot(root, file);
  } catch (const YAML::Exception& e) {  // a shape the checks above did not foresee: still bad input
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

namespace {

Scenario parseRoot(const YAML::Node& root, const std::string& file) {
  Reader r(file);
  if (!root.IsMap()) throw ScenarioError(file + ":1:1: a scenario must be a mapping");
  r.keys(root, "a scenario",
         {"name", "description", "seed", "time_limit", "teams", "sides", "start", "referee",
          "vision", "timeline", "expect", "physics"});
  Scenario s;
  s.file = file;
  s.name = r.text(r.need(root, "name", "a scenario"), "name");
  if (root["description"]) s.description = r.text(root["description"], "description");
  if (root["seed"])
    s.seed = static_cast<std::uint64_t>(r.integer(root["seed"], "seed", 0, 2147483647));
  s.time_limit = r.number(r.need(root, "time_limit", "a scenario"), "time_limit (s)");
  if (!(s.time_limit > 0) || s.time_limit > 1200)
    r.fail(root["time_limit"], "time_limit must be in (0, 1200] s");

  const std::string dir = std::filesystem::path(file).parent_path().string();
  if (const YAML::Node p = root["physics"]) {
    try {
      s.physics = loadPhysics(r.text(p, "physics"), dir);
    } catch (const PhysicsError& e) {
      r.fail(p, std::string("physics: ") + e.what());
    }
  }
  const YAML::Node teams = r.need(root, "teams", "a scenario");
  r.keys(teams, "teams", {"blue", "yellow"});
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    s.teams[sim::index(t)] =
        readTeam(r, r.need(teams, std::string(sim::toString(t)).c_str(), "teams"), dir);
  }
  if (root["sides"]) {
    r.keys(root["sides"], "sides", {"left"});
    s.left_team = r.team(r.need(root["sides"], "left", "sides"));
  }
  if (const YAML::Node ref = root["referee"]) {
    const YAML::Node mode = ref.IsMap() ? r.need(ref, "mode", "referee") : ref;
    if (ref.IsMap()) {
      r.keys(ref, "referee", {"mode", "half_duration"});
      if (ref["half_duration"])
        s.half_duration =
            r.inRange(ref["half_duration"], "half_duration", {0.0, kMaxSeconds, "s", true});
    }
    const std::string m = r.text(mode, "the referee mode");
    if (m != "automatic" && m != "scripted")
      r.fail(mode, "the referee mode is automatic or scripted");
    s.automatic_referee = m == "automatic";
  }
  if (const YAML::Node v = root["vision"]) {
    r.keys(v, "vision", {"position_sd", "heading_sd", "latency_ticks"});
    if (v["position_sd"])
      s.vision.position_sd = r.inRange(v["position_sd"], "position_sd", {0.0, kMaxPositionSd, "m"});
    if (v["heading_sd"])
      s.vision.heading_sd = r.inRange(v["heading_sd"], "heading_sd", {0.0, kMaxHeadingSd, "rad"});
    if (v["latency_ticks"])
      s.vision.latency_ticks = r.integer(v["latency_ticks"], "latency_ticks", 0, 60);
  }
  if (root["start"]) readStart(r, root["start"], s);
  if (const YAML::Node tl = root["timeline"]) {
    if (!tl.IsSequence()) r.fail(tl, "the timeline is a list of events");
    for (const auto& e : tl) {
      s.timeline.push_back(readEvent(r, e));
      if (s.timeline.back().at > s.time_limit) r.fail(e["at"], "the event is after the time_limit");
    }
    std::stable_sort(s.timeline.begin(), s.timeline.end(),
                     [](const TimelineEvent& a, const TimelineEvent& b) { return a.at < b.at; });
  }
  const YAML::Node expect = r.need(root, "expect", "a scenario");
  r.keys(expect, "expect", {"eventually", "always", "never"});
  for (auto [key, list] : {std::pair{"eventually", &s.eventually}, std::pair{"always", &s.always},
                           std::pair{"never", &s.never}}) {
    const YAML::Node items = expect[key];
    if (!items) continue;
    if (!items.IsSequence()) r.fail(items, std::string(key) + " is a list of conditions");
    for (const auto& item : items) list->push_back(readCondition(r, item, key, s));
  }
  if (s.eventually.empty() && s.always.empty() && s.never.empty()) {
    r.fail(expect, "a scenario needs at least one expectation");
  }
  return s;
}

}  // namespace

Scenario loadScenario(const std::string& file) {
  std::string text;
  try {
    text = readInputFile(file, kMaxScenarioBytes);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(std::string(e.what()) + " (a scenario file)");
  }
  return parseScenario(text, file);
}

}  // namespace vsss::app
