// Replaying FIRASim traces in our world and reducing both trajectories to the same figures.
#include "vsss/app/calibration.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "vsss/app/input.h"
#include "vsss/sim/world.h"

namespace vsss::app {
namespace {

constexpr double kDegrees = sim::kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Sidecar ranges: inside the field's outline and its region bounds (docs/INPUT.md), a ball no
// faster than the world allows, headings as in scenarios, commands within the widest motor a
// profile may have, traces of at most a minute (FIRASim's are a few seconds).
constexpr double kMaxPosition = 2.0;                    // m
constexpr double kMaxHeadingDegrees = 720.0;            // degrees
constexpr double kMaxBallSpeed = 10.0;                  // m/s, sim::StateLimits::kMaxBallSpeed
constexpr double kMaxWheel = 500.0;                     // rad/s, robot.max_wheel_speed's range
constexpr double kMaxTraceSeconds = 60.0;               // s
constexpr std::uintmax_t kMaxTraceBytes = 16u << 20;    // 16 MiB; FIRASim's traces are ~20 KiB
constexpr std::uintmax_t kMaxSidecarBytes = 64u << 10;  // 64 KiB; a sidecar is < 1 KiB

// ---- reading ----------------------------------------------------------------------------------

double parseNumber(const std::string& s, const std::string& where) {
  std::istringstream in(s);
  in.imbue(std::locale::classic());
  double v = 0.0;
  in >> v;
  if (s.empty() || in.fail() || !in.eof() || !std::isfinite(v)) {
    throw TraceError(where + ": '" + s + "' is not a finite number");
  }
  return v;
}

std::vector<std::string> splitCsv(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

class SidecarReader {
 public:
  explicit SidecarReader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const auto m = at.Mark();
    throw TraceError(file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                     ": " + what);
  }
  double number(const YAML::Node& n, const char* what) const {
    if (!n.IsScalar()) fail(n, std::string(what) + " must be a number");
    try {
      return parseNumber(n.Scalar(), file_);
    } catch (const TraceError&) {
      fail(n, std::string(what) + " must be a finite number");
    }
  }
  std::vector<double> numbers(const YAML::Node& n, const char* what, std::size_t count) const {
    if (!n.IsSequence() || n.size() != count) {
      fail(n, std::string(what) + " must be a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> v;
    for (const auto& x : n) v.push_back(number(x, what));
    return v;
  }
  // Each of `count` numbers in [lo, hi] `unit` (what a VSSS field and a trace can hold).
  std::vector<double> ranged(const YAML::Node& n, const char* what, std::size_t count, double lo,
                             double hi, const char* unit) const {
    std::vector<double> v = numbers(n, what, count);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(v[i] >= lo && v[i] <= hi)) {
        char range[96];
        std::snprintf(range, sizeof range, " must be in [%g, %g] %s", lo, hi, unit);
        fail(n[i], std::string(what) + range);
      }
    }
    return v;
  }
  void keys(const YAML::Node& n, const char* what,
            std::initializer_list<std::string> allowed) const {
    if (!n.IsMap()) fail(n, std::string(what) + " must be a mapping");
    for (const auto& kv : n) {
      if (std::find(allowed.begin(), allowed.end(), kv.first.Scalar()) == allowed.end()) {
        fail(kv.first, "unknown key '" + kv.first.Scalar() + "' in " + what);
      }
    }
  }

  TraceSetup read(const YAML::Node& root) const {
    keys(root, "a trace sidecar",
         {"kind", "frame", "robot", "ball", "commands", "robot2", "commands2"});
    TraceSetup s;
    const YAML::Node kind = root["kind"];
    if (!kind || !kind.IsScalar()) fail(root, "a trace sidecar needs 'kind'");
    s.kind = kind.Scalar();
    static const std::vector<std::string> kinds = {
        "ball_roll",  "ball_wall", "robot_straight",  "robot_spin", "robot_hits_ball", "robot_wall",
        "robot_push", "ball_push", "ball_into_robot", "robot_arc",  "spin_kick"};
    if (std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end()) {
      fail(kind, "unknown kind '" + s.kind +
                     "' (ball_roll, ball_wall, robot_straight, robot_spin, robot_hits_ball, "
                     "robot_wall, robot_push, ball_push, ball_into_robot, robot_arc, spin_kick)");
    }
    if (const YAML::Node f = root["frame"]) {
      s.frame = number(f, "frame");
      if (!(s.frame > 0.0 && s.frame <= 1.0)) fail(f, "frame must be in (0, 1] s");
    }
    if (const YAML::Node r = root["robot"]) s.robot = robotPose(r, "robot");
    if (const YAML::Node b = root["ball"]) {
      keys(b, "ball", {"position", "velocity"});
      if (!b["position"]) fail(b, "ball needs 'position'");
      const auto p = ranged(b["position"], "ball position", 2, -kMaxPosition, kMaxPosition, "m");
      sim::BallState ball{{p[0], p[1]}, {0.0, 0.0}};
      if (b["velocity"]) {
        const auto v =
            ranged(b["velocity"], "ball velocity", 2, -kMaxBallSpeed, kMaxBallSpeed, "m/s");
        ball.velocity = {v[0], v[1]};
      }
      s.ball = ball;
    }
    if (const YAML::Node r = root["robot2"]) s.robot2 = robotPose(r, "robot2");
    if (const YAML::Node cs = root["commands"]) s.commands = commandList(cs);
    if (const YAML::Node cs = root["commands2"]) s.commands2 = commandList(cs);
    if (!s.robot && !s.ball) fail(root, "a trace sidecar places a robot, a ball or both");
    if (!s.commands.empty() && !s.robot) fail(root, "commands need a placed robot");
    if (!s.commands2.empty() && !s.robot2) fail(root, "commands2 need a placed robot2");
    if (s.kind == "robot_push" && !s.robot2) fail(root, "a robot_push trace needs robot2");
    return s;
  }

 private:
  sim::Pose robotPose(const YAML::Node& r, const std::string& name) const {
    const auto v = numbers(r, (name + " (x, y, heading in degrees)").c_str(), 3);
    for (int i = 0; i < 2; ++i) {
      if (!(std::fabs(v[i]) <= kMaxPosition)) fail(r[i], "a robot position must be in [-2, 2] m");
    }
    if (!(std::fabs(v[2]) <= kMaxHeadingDegrees)) {
      fail(r[2], "a heading must be in [-720, 720] degrees");
    }
    return sim::Pose{{v[0], v[1]}, v[2] * kDegrees};
  }

  std::vector<TimedCommand> commandList(const YAML::Node& cs) const {
    if (!cs.IsSequence()) fail(cs, "commands must be a list");
    std::vector<TimedCommand> out;
    for (const auto& c : cs) {
      keys(c, "a command", {"at", "wheels"});
      if (!c["at"] || !c["wheels"]) fail(c, "a command needs 'at' and 'wheels'");
      TimedCommand tc;
      tc.at = number(c["at"], "at");
      if (!(tc.at >= 0.0 && tc.at <= kMaxTraceSeconds)) fail(c["at"], "at must be in [0, 60] s");
      if (!out.empty() && tc.at < out.back().at) fail(c["at"], "commands must be in time order");
      const auto w =
          ranged(c["wheels"], "wheels (left, right in rad/s)", 2, -kMaxWheel, kMaxWheel, "rad/s");
      tc.wheels = {w[0], w[1]};
      out.push_back(tc);
    }
    return out;
  }

  std::string file_;
};

// ---- figures ----------------------------------------------------------------------------------

// The first frame whose ball velocity turned by more than 20 degrees (a bounce), or 0.
std::size_t firstTurn(const std::vector<TraceFrame>& fr) {
  for (std::size_t k = 2; k < fr.size(); ++k) {
    const sim::Vec2 a = fr[k - 1].ball_velocity, b = fr[k].ball_velocity;
    const double na = sim::norm(a), nb = sim::norm(b);
    if (na > 0.0 && nb > 0.0 && sim::dot(a, b) < std::cos(20 * kDegrees) * na * nb) return k;
  }
  return 0;
}

// The inward normal of the wall nearest to p.
sim::Vec2 wallNormal(sim::Vec2 p) {
  const auto loop = sim::FieldModel{}.boundary();
  double best = std::numeric_limits<double>::infinity();
  sim::Vec2 normal{0.0, 1.0};
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const sim::Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    const sim::Vec2 ab = b - a;
    const double len2 = sim::dot(ab, ab);
    if (len2 == 0.0) continue;
    const double s = std::clamp(sim::dot(p - a, ab) / len2, 0.0, 1.0);
    const sim::Vec2 q = a + ab * s;
    const double d = sim::norm(p - q);
    if (d < best && d > 0.0) best = d, normal = (p - q) * (1.0 / d);
  }
  return normal;
}

double speedOf(sim::Vec2 v) {
  return sim::norm(v);
}

// The time at which `f(k)` first reaches `level` (rising) from frame `from`, interpolated.
template <class F>
double firstCrossing(const std::vector<TraceFrame>& fr, std::size_t from, double level, F f,
                     bool rising) {
  for (std::size_t k = std::max<std::size_t>(from, 1); k < fr.size(); ++k) {
    const double a = f(fr[k - 1]), b = f(fr[k]);
    const bool crossed = rising ? (a < level && b >= level) : (a > level && b <= level);
    if (crossed) return fr[k - 1].t + (level - a) / (b - a) * (fr[k].t - fr[k - 1].t);
  }
  return kNaN;
}

// A frame value at time t, interpolated linearly.
template <class F>
double at(const std::vector<TraceFrame>& fr, double t, F f) {
  for (std::size_t k = 1; k < fr.size(); ++k) {
    if (fr[k].t >= t) {
      const double w = (t - fr[k - 1].t) / (fr[k].t - fr[k - 1].t);
      return f(fr[k - 1]) * (1 - w) + f(fr[k]) * w;
    }
  }
  return kNaN;
}

// The last frame before a command sent at `t` acts.
std::size_t frameOf(double t, double frame) {
  return static_cast<std::size_t>(std::floor(t / frame + 1e-9));
}

double forwardSpeed(const TraceFrame& f) {
  return sim::dot(f.robot_velocity, sim::unitFromAngle(f.robot.heading));
}

std::optional<double> stopTime(const TraceSetup& s) {
  for (const auto& c : s.commands) {
    if (c.wheels.left == 0.0 && c.wheels.right == 0.0 && c.at > 0.0) return c.at;
  }
  return std::nullopt;
}

void robotDriveFigures(const Trace& tr, const std::vector<TraceFrame>& fr,
                       std::vector<NamedValue>& out) {
  const auto stop = stopTime(tr.setup);
  const std::size_t k_stop =
      stop ? std::min(frameOf(*stop, tr.setup.frame), fr.size() - 1) : fr.size() - 1;
  double top = 0.0;
  for (std::size_t k = 0; k <= k_stop; ++k) top = std::max(top, forwardSpeed(fr[k]));
  out.push_back({"top speed", "m/s", top});
  const double t10 = firstCrossing(fr, 0, 0.1 * top, forwardSpeed, true);
  const double t90 = firstCrossing(fr, 0, 0.9 * top, forwardSpeed, true);
  out.push_back({"10-90 % acceleration time", "s", t90 - t10});
  if (!stop || tr.setup.kind == "robot_wall") return;
  const sim::Vec2 dir = sim::unitFromAngle(fr[k_stop].robot.heading);
  double furthest = 0.0;
  for (std::size_t k = k_stop; k < fr.size(); ++k) {
    furthest = std::max(furthest, sim::dot(fr[k].robot.position - fr[k_stop].robot.position, dir));
  }
  out.push_back({"braking distance", "m", furthest});
  const double v0 = forwardSpeed(fr[k_stop]);
  out.push_back({"braking time (to 10 %)", "s",
                 firstCrossing(fr, k_stop, 0.1 * v0, forwardSpeed, false) - fr[k_stop].t});
}

void spinFigures(const Trace& tr, const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  const auto stop = stopTime(tr.setup);
  const std::size_t k_stop =
      stop ? std::min(frameOf(*stop, tr.setup.frame), fr.size() - 1) : fr.size() - 1;
  const auto rate = [](const TraceFrame& f) { return std::abs(f.robot_omega); };
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = k_stop >= 10 ? k_stop - 9 : 0; k <= k_stop; ++k, ++n) sum += rate(fr[k]);
  const double turn = sum / std::max(n, 1);
  out.push_back({"turn rate", "rad/s", turn});
  // The spin-up's linear part (FIRASim's last 15 % come slower, a tail we do not model).
  out.push_back({"turn acceleration (10-50 %)", "rad/s^2",
                 0.4 * turn /
                     (firstCrossing(fr, 0, 0.5 * turn, rate, true) -
                      firstCrossing(fr, 0, 0.1 * turn, rate, true))});
  if (stop) {
    out.push_back({"turn stopping time (to 10 %)", "s",
                   firstCrossing(fr, k_stop, 0.1 * turn, rate, false) - fr[k_stop].t});
  }
}

void rollFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  const auto speed = [](const TraceFrame& f) { return speedOf(f.ball_velocity); };
  out.push_back({"ball speed 0.1 s after placement", "m/s", at(fr, 0.1, speed)});
  // Rolling deceleration: the least-squares slope of the speed from 0.2 s on, above 0.05 m/s,
  // until the ball first turns (a wall).
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  const std::size_t k_turn = firstTurn(fr);
  for (std::size_t k = 0; k < (k_turn ? k_turn - 1 : fr.size()); ++k) {
    const TraceFrame& f = fr[k];
    if (f.t < 0.2 || speed(f) < 0.05) continue;
    st += f.t, sv += speed(f), stt += f.t * f.t, stv += f.t * speed(f), ++n;
  }
  const double slope = n > 2 ? (n * stv - st * sv) / (n * stt - st * st) : kNaN;
  out.push_back({"rolling deceleration", "m/s^2", -slope});
  double stop_t = kNaN;
  for (std::size_t k = 1; k < fr.size(); ++k) {
    if (speed(fr[k]) == 0.0) {
      stop_t = fr[k].t;
      break;
    }
  }
  out.push_back({"stopping time", "s", stop_t});
  out.push_back({"stopping distance", "m", sim::norm(fr.back().ball - fr.front().ball)});
}

void wallFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  const std::size_t k_hit = firstTurn(fr);
  if (!k_hit) {
    out.push_back({"restitution", "1", kNaN});
    return;
  }
  const sim::Vec2 before = fr[k_hit - 1].ball_velocity;
  const double t_after = fr[k_hit].t + 0.1;
  const auto vx = [](const TraceFrame& f) { return f.ball_velocity.x; };
  const auto vy = [](const TraceFrame& f) { return f.ball_velocity.y; };
  const sim::Vec2 later{at(fr, t_after, vx), at(fr, t_after, vy)};
  const sim::Vec2 n = wallNormal(fr[k_hit].ball);
  const double v_in = -sim::dot(before, n);
  out.push_back({"restitution", "1", sim::dot(fr[k_hit].ball_velocity, n) / v_in});
  out.push_back({"speed 0.1 s after / before", "1", speedOf(later) / speedOf(before)});
  const double along = speedOf(later - n * sim::dot(later, n));
  out.push_back(
      {"outgoing angle from the wall", "deg", std::atan2(sim::dot(later, n), along) / kDegrees});
}

void hitFigures(const Trace& tr, const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  std::size_t k_hit = 0;
  for (std::size_t k = 1; k < fr.size() && !k_hit; ++k) {
    if (speedOf(fr[k].ball_velocity) > 0.05) k_hit = k;
  }
  if (!k_hit) {
    out.push_back({"ball peak / robot speed", "1", kNaN});
    return;
  }
  double peak = 0.0;
  for (std::size_t k = k_hit; k < std::min(fr.size(), k_hit + 5); ++k) {
    peak = std::max(peak, speedOf(fr[k].ball_velocity));
  }
  out.push_back({"ball peak / robot speed", "1", peak / forwardSpeed(fr[k_hit - 1])});
  if (const auto stop = stopTime(tr.setup)) {
    const auto speed = [](const TraceFrame& f) { return speedOf(f.ball_velocity); };
    out.push_back({"ball speed 0.3 s after the push", "m/s", at(fr, *stop + 0.3, speed)});
  }
}

void robotWallFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  std::size_t k_hit = 0;
  for (std::size_t k = 1; k < fr.size() && !k_hit; ++k) {
    const double a = forwardSpeed(fr[k - 1]), b = forwardSpeed(fr[k]);
    if (a > 0.2 && b < 0.5 * a) k_hit = k;
  }
  if (!k_hit) {
    out.push_back({"wall rebound / incoming", "1", kNaN});
    return;
  }
  double rebound = 0.0;
  for (std::size_t k = k_hit; k < std::min(fr.size(), k_hit + 5); ++k) {
    rebound = std::max(rebound, -forwardSpeed(fr[k]));
  }
  out.push_back({"wall rebound / incoming", "1", rebound / forwardSpeed(fr[k_hit - 1])});
}

// ---- contact figures ----

double travel(sim::Vec2 from, sim::Vec2 to) {
  return sim::norm(to - from);
}

// The heading's total turn (rad, signed), unwrapped frame by frame.
double headingTurn(const std::vector<TraceFrame>& fr) {
  double turn = 0.0;
  for (std::size_t k = 1; k < fr.size(); ++k) {
    turn += std::remainder(fr[k].robot.heading - fr[k - 1].robot.heading, 2 * sim::kPi);
  }
  return turn;
}

void robotPushFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  out.push_back({"robot travel", "m", travel(fr.front().robot.position, fr.back().robot.position)});
  out.push_back(
      {"robot 2 shoved", "m", travel(fr.front().robot2.position, fr.back().robot2.position)});
}

void ballPushFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  out.push_back({"ball travel", "m", travel(fr.front().ball, fr.back().ball)});
  out.push_back({"robot travel", "m", travel(fr.front().robot.position, fr.back().robot.position)});
  out.push_back({"robot turn", "deg", std::abs(headingTurn(fr)) / kDegrees, 2.0});
}

void ballIntoRobotFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  const auto speed = [](const TraceFrame& f) { return speedOf(f.ball_velocity); };
  out.push_back({"ball speed 0.3 s after placement", "m/s", at(fr, 0.3, speed)});
  // The hit: the first frame at which the ball lost half its speed.
  std::size_t k_hit = 0;
  for (std::size_t k = 1; k < fr.size() && !k_hit; ++k) {
    if (speed(fr[k - 1]) > 0.1 && speed(fr[k]) < 0.5 * speed(fr[k - 1])) k_hit = k;
  }
  if (k_hit) {
    const sim::Vec2 in = fr[k_hit - 1].ball_velocity;
    double back = 0.0;
    for (std::size_t k = k_hit; k < std::min(fr.size(), k_hit + 5); ++k) {
      back = std::max(back, -sim::dot(fr[k].ball_velocity, in) / sim::norm(in));
    }
    out.push_back({"rebound / incoming speed", "1", back / sim::norm(in), 0.05});
  }
  out.push_back({"ball travel", "m", travel(fr.front().ball, fr.back().ball)});
}

void arcFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  out.push_back({"robot travel", "m", travel(fr.front().robot.position, fr.back().robot.position)});
  out.push_back({"robot turn", "deg", std::abs(headingTurn(fr)) / kDegrees});
}

void spinKickFigures(const std::vector<TraceFrame>& fr, std::vector<NamedValue>& out) {
  double peak = 0.0;
  for (const TraceFrame& f : fr) peak = std::max(peak, speedOf(f.ball_velocity));
  out.push_back({"ball peak speed", "m/s", peak});
  out.push_back({"ball travel", "m", travel(fr.front().ball, fr.back().ball)});
}

double rms(const std::vector<TraceFrame>& a, const std::vector<TraceFrame>& b, bool robot) {
  double sum = 0.0;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k) {
    const sim::Vec2 d = robot ? a[k].robot.position - b[k].robot.position : a[k].ball - b[k].ball;
    sum += sim::dot(d, d);
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

}  // namespace

Trace readTrace(const std::string& csv_path) {
  Trace tr;
  tr.path = csv_path;
  tr.name = std::filesystem::path(csv_path).stem().string();
  std::istringstream in;
  try {
    in.str(readInputFile(csv_path, kMaxTraceBytes));  // a FIFO, device or folder: refused
  } catch (const std::invalid_argument& e) {
    throw TraceError(e.what());
  }
  std::string line;
  if (!std::getline(in, line)) throw TraceError(csv_path + ":1: empty trace");
  const auto header = splitCsv(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"t", "ball_x", "ball_y", "ball_vx", "ball_vy"}) {
    if (!col.count(need)) throw TraceError(csv_path + ":1: no column '" + need + "'");
  }
  const char* robot_cols[] = {"robot_x",  "robot_y",  "robot_theta",
                              "robot_vx", "robot_vy", "robot_omega"};
  int robot_found = 0;
  for (const char* c : robot_cols) robot_found += col.count(c) ? 1 : 0;
  if (robot_found != 0 && robot_found != 6) {
    throw TraceError(csv_path +
                     ":1: the robot needs all of robot_x, robot_y, robot_theta, "
                     "robot_vx, robot_vy, robot_omega");
  }
  tr.has_robot = robot_found == 6;
  const char* robot2_cols[] = {"robot2_x",  "robot2_y",  "robot2_theta",
                               "robot2_vx", "robot2_vy", "robot2_omega"};
  int robot2_found = 0;
  for (const char* c : robot2_cols) robot2_found += col.count(c) ? 1 : 0;
  if (robot2_found != 0 && robot2_found != 6) {
    throw TraceError(csv_path +
                     ":1: the second robot needs all of robot2_x, robot2_y, robot2_theta, "
                     "robot2_vx, robot2_vy, robot2_omega");
  }
  tr.has_robot2 = robot2_found == 6;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const auto cells = splitCsv(line);
    const std::string where = csv_path + ":" + std::to_string(line_no);
    if (cells.size() != header.size()) {
      throw TraceError(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                       std::to_string(header.size()));
    }
    const auto num = [&](const char* name) { return parseNumber(cells[col.at(name)], where); };
    TraceFrame f;
    f.t = num("t");
    f.ball = {num("ball_x"), num("ball_y")};
    f.ball_velocity = {num("ball_vx"), num("ball_vy")};
    if (tr.has_robot) {
      f.robot = {{num("robot_x"), num("robot_y")}, num("robot_theta")};
      f.robot_velocity = {num("robot_vx"), num("robot_vy")};
      f.robot_omega = num("robot_omega");
    }
    if (tr.has_robot2) {
      f.robot2 = {{num("robot2_x"), num("robot2_y")}, num("robot2_theta")};
      f.robot2_velocity = {num("robot2_vx"), num("robot2_vy")};
    }
    if (!tr.frames.empty() && !(f.t > tr.frames.back().t)) {
      throw TraceError(where + ": time must increase");
    }
    tr.frames.push_back(f);
  }
  if (tr.frames.size() < 2) throw TraceError(csv_path + ": a trace needs at least two frames");

  std::filesystem::path sidecar = csv_path;
  sidecar.replace_extension(".yaml");
  const SidecarReader r(sidecar.string());
  YAML::Node root;
  try {
    // Bounded, one document, no key given twice (docs/INPUT.md).
    root = loadYamlDocument(readInputFile(sidecar.string(), kMaxSidecarBytes), sidecar.string());
  } catch (const std::invalid_argument& e) {
    throw TraceError(std::string(e.what()) + " (the trace's sidecar: placements, commands)");
  }
  tr.setup = r.read(root);
  if (tr.setup.robot2 && !tr.has_robot2) {
    throw TraceError(csv_path + ": the sidecar places robot2 but the trace has no robot2 columns");
  }
  if ((tr.setup.robot || tr.setup.kind.rfind("robot", 0) == 0) && !tr.has_robot) {
    throw TraceError(csv_path + ": a " + tr.setup.kind + " trace needs the robot columns");
  }
  return tr;
}

std::vector<TraceFrame> replayTrace(const Trace& trace, const sim::SimConfig& physics) {
  const TraceSetup& s = trace.setup;
  sim::SimConfig c = physics;
  const double step = physics.dt / physics.substeps;  // the profile's physics step
  c.dt = s.frame;
  c.substeps = std::max(1, static_cast<int>(std::lround(s.frame / step)));
  sim::World w(c);

  // FIRASim's procedure: every robot parked along the top wall, the ball at rest below them;
  // the experiment's bodies replace the parked ones.
  sim::Placement parked;
  const double xs[] = {-0.60, -0.36, -0.12};
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    parked.robot(sim::Team::Blue, i) = sim::Pose{{xs[i], 0.55}, 0.0};
    parked.robot(sim::Team::Yellow, i) = sim::Pose{{-xs[2 - i], 0.55}, 0.0};
  }
  parked.ball = s.ball ? *s.ball : sim::BallState{{0.0, 0.45}, {0.0, 0.0}};
  if (s.robot) parked.robot(sim::Team::Blue, 0) = *s.robot;
  if (s.robot2) parked.robot(sim::Team::Yellow, 0) = *s.robot2;
  w.place(parked);

  const auto frameOfState = [](const sim::WorldState& st, double t) {
    const sim::RobotState& r = st.robot(sim::Team::Blue, 0);
    const sim::RobotState& r2 = st.robot(sim::Team::Yellow, 0);
    return TraceFrame{t,          st.ball.position,   st.ball.velocity, r.pose,
                      r.velocity, r.angular_velocity, r2.pose,          r2.velocity};
  };
  const auto inForce = [&](const std::vector<TimedCommand>& list, std::size_t k) {
    sim::WheelCommand now{};
    for (const auto& cmd : list) {
      if (frameOf(cmd.at, s.frame) + 1 <= k) now = cmd.wheels;
    }
    return now;
  };
  std::vector<TraceFrame> out;
  out.push_back(frameOfState(w.state(), trace.frames.front().t));
  for (std::size_t k = 1; k < trace.frames.size(); ++k) {
    sim::Commands commands{};
    commands[sim::index(sim::Team::Blue)][0] = inForce(s.commands, k);
    commands[sim::index(sim::Team::Yellow)][0] = inForce(s.commands2, k);
    w.step(commands);
    out.push_back(frameOfState(w.state(), trace.frames[k].t));
  }
  return out;
}

std::vector<NamedValue> traceFigures(const Trace& trace, const std::vector<TraceFrame>& frames) {
  std::vector<NamedValue> out;
  const std::string& k = trace.setup.kind;
  if (k == "ball_roll") rollFigures(frames, out);
  if (k == "ball_wall") wallFigures(frames, out);
  if (k == "robot_straight" || k == "robot_hits_ball" || k == "robot_wall") {
    robotDriveFigures(trace, frames, out);
  }
  if (k == "robot_spin") spinFigures(trace, frames, out);
  if (k == "robot_hits_ball") hitFigures(trace, frames, out);
  if (k == "robot_hits_ball") wallFigures(frames, out);
  if (k == "robot_wall") robotWallFigures(frames, out);
  if (k == "robot_push") robotPushFigures(frames, out);
  if (k == "ball_push") ballPushFigures(frames, out);
  if (k == "ball_into_robot") ballIntoRobotFigures(frames, out);
  if (k == "robot_arc") arcFigures(frames, out);
  if (k == "spin_kick") spinKickFigures(frames, out);
  return out;
}

bool Figure::ok() const {
  if (!std::isfinite(firasim)) return true;  // nothing to compare with
  return std::isfinite(ours) &&
         std::abs(ours - firasim) <= std::max(tolerance * std::abs(firasim), floor);
}

bool TraceComparison::ok() const {
  if (rms_ball > rms_ball_limit) return false;
  if (has_robot && rms_robot > rms_robot_limit) return false;
  return std::all_of(figures.begin(), figures.end(), [](const Figure& f) { return f.ok(); });
}

TraceComparison compareTrace(const Trace& trace, const sim::SimConfig& physics) {
  const auto ours = replayTrace(trace, physics);
  TraceComparison c;
  c.name = trace.name;
  c.has_robot = trace.has_robot && trace.setup.robot.has_value();
  c.rms_ball = rms(ours, trace.frames, false);
  if (c.has_robot) c.rms_robot = rms(ours, trace.frames, true);
  const auto theirs = traceFigures(trace, trace.frames);
  const auto mine = traceFigures(trace, ours);
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    Figure f{theirs[i].name, theirs[i].unit, theirs[i].value, kNaN};
    f.floor = theirs[i].floor;
    if (i < mine.size() && mine[i].name == theirs[i].name) f.ours = mine[i].value;
    c.figures.push_back(f);
  }
  return c;
}

}  // namespace vsss::app
