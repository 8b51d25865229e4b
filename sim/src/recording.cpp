#include "vsss/sim/recording.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>

#include "vsss/sim/state_limits.h"

namespace vsss::sim {
namespace {

constexpr char kMagic[8] = {'V', 'S', 'S', 'S', 'R', 'E', 'C', '\0'};

// Little-endian, field by field: the file does not depend on struct padding.
class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.put(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  void vec(Vec2 v) {
    f64(v.x);
    f64(v.y);
  }

 private:
  std::ofstream& out_;
};

class Reader {
 public:
  Reader(std::ifstream& in, const std::string& path) : in_(in), path_(path) {}
  std::uint8_t u8() {
    const int c = in_.get();
    if (c == std::char_traits<char>::eof()) fail("truncated (ends in the middle of the data)");
    return static_cast<std::uint8_t>(c);
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(u8()) << (8 * i);
    return v;
  }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string str() {
    const std::uint32_t n = u32();
    if (n > kMaxString) fail("corrupt (a text of " + std::to_string(n) + " bytes)");
    std::string s(n, '\0');
    in_.read(s.data(), n);
    if (static_cast<std::uint32_t>(in_.gcount()) != n)
      fail("truncated (ends in the middle of a text)");
    return s;
  }
  Vec2 vec() {
    const double x = f64();
    return {x, f64()};
  }
  std::uint64_t count(const char* what) {
    const std::uint64_t n = u64();
    if (n > kMaxCount) fail(std::string("corrupt (") + std::to_string(n) + " " + what + ")");
    return n;
  }
  template <typename E>
  E enumeration(int max) {
    const std::uint8_t v = u8();
    if (v > max) fail("corrupt (an enumeration out of range)");
    return static_cast<E>(v);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw RecordingError(path_ + ": " + what);
  }
  // Refuses a count of items of at least `min_bytes` each that the rest of the file cannot hold,
  // before anything is allocated for them.
  std::uint64_t fitting(const char* what, std::uint64_t min_bytes) {
    const std::uint64_t n = count(what);
    const auto here = in_.tellg();
    in_.seekg(0, std::ios::end);
    const auto end = in_.tellg();
    in_.seekg(here);
    if (here < 0 || end < here || n > static_cast<std::uint64_t>(end - here) / min_bytes) {
      fail(std::string("truncated or corrupt (") + std::to_string(n) + " " + what +
           " cannot fit in the rest of the file)");
    }
    return n;
  }

 private:
  static constexpr std::uint32_t kMaxString = 1u << 20;
  static constexpr std::uint64_t kMaxCount = 1ull << 28;
  std::ifstream& in_;
  const std::string& path_;
};

void writeTeam(Writer& w, const std::optional<Team>& t) {
  w.u8(t ? static_cast<std::uint8_t>(*t) + 1 : 0);
}
std::optional<Team> readTeam(Reader& r) {
  const std::uint8_t v = r.u8();
  if (v > 2) r.fail("corrupt (a team out of range)");
  if (v == 0) return std::nullopt;
  return static_cast<Team>(v - 1);
}

void writeState(Writer& w, const WorldState& s) {
  w.i64(s.tick);
  w.f64(s.time);
  w.vec(s.ball.position);
  w.vec(s.ball.velocity);
  for (const auto& team : s.robots) {
    for (const auto& r : team) {
      w.vec(r.pose.position);
      w.f64(r.pose.heading);
      w.vec(r.velocity);
      w.f64(r.angular_velocity);
      w.f64(r.wheel_left);
      w.f64(r.wheel_right);
      w.u8(r.enabled ? 1 : 0);
    }
  }
  w.u32(static_cast<std::uint32_t>(s.score.blue));
  w.u32(static_cast<std::uint32_t>(s.score.yellow));
  w.u8(static_cast<std::uint8_t>(s.left_team));
}

WorldState readState(Reader& r) {
  WorldState s;
  s.tick = r.i64();
  s.time = r.f64();
  s.ball.position = r.vec();
  s.ball.velocity = r.vec();
  for (auto& team : s.robots) {
    for (auto& robot : team) {
      robot.pose.position = r.vec();
      robot.pose.heading = r.f64();
      robot.velocity = r.vec();
      robot.angular_velocity = r.f64();
      robot.wheel_left = r.f64();
      robot.wheel_right = r.f64();
      robot.enabled = r.u8() != 0;
    }
  }
  s.score.blue = static_cast<int>(r.u32());
  s.score.yellow = static_cast<int>(r.u32());
  s.left_team = r.enumeration<Team>(1);
  return s;
}

void writeCommand(Writer& w, const RefereeCommand& c) {
  w.u8(static_cast<std::uint8_t>(c.foul));
  writeTeam(w, c.team);
  w.u8(static_cast<std::uint8_t>(c.quadrant));
  w.u8(static_cast<std::uint8_t>(c.half));
  w.f64(c.half_time);
}

RefereeCommand readCommand(Reader& r) {
  RefereeCommand c;
  c.foul = r.enumeration<Foul>(7);
  c.team = readTeam(r);
  c.quadrant = r.enumeration<Quadrant>(4);
  c.half = r.enumeration<Half>(5);
  c.half_time = r.f64();
  return c;
}

// Why snapshot `k` (after `previous`, if any) is impossible, or nullopt: the world's boundary
// (state_limits.h) plus a time that is finite and tick x dt, ticks one apart, finite targets.
std::optional<std::string> checkSnapshot(const Snapshot& s, const Snapshot* previous, double dt) {
  // A recording may come from another robot model: only wheel speeds no motor reaches fail.
  SimConfig any_motor;
  any_motor.robot.max_wheel_speed = 1000.0;  // rad/s
  if (auto why = checkWorldState(s.world, FieldModel{}, any_motor)) return why;
  const double expected = static_cast<double>(s.world.tick) * dt;
  if (std::fabs(s.world.time - expected) > 1e-6 + 1e-9 * expected) {
    return "time " + std::to_string(s.world.time) + " s is not tick x dt";
  }
  if (previous != nullptr && s.world.tick != previous->world.tick + 1) {
    return std::string("ticks are not consecutive");
  }
  if (!std::isfinite(s.command.half_time) || std::fabs(s.command.half_time) > 1e6) {
    return std::string("the referee command's half time is not a finite time");
  }
  for (const auto& team : s.targets) {
    for (const auto& t : team) {
      if (t && !(std::fabs(t->x) <= 10.0 && std::fabs(t->y) <= 10.0)) {  // m; NaN fails too
        return std::string("a robot's target is not a finite point near the field");
      }
    }
  }
  return std::nullopt;
}

}  // namespace

TeamLabels Recording::labels(Team team, std::int64_t tick) const {
  TeamLabels out;
  for (const LabelChange& c : label_changes) {
    if (c.tick > tick) break;
    if (c.team == team) out = c.labels;
  }
  return out;
}

std::size_t Recording::indexAt(double t) const {
  if (snapshots.empty()) return 0;
  const auto it = std::upper_bound(snapshots.begin(), snapshots.end(), t + 1e-9,
                                   [](double v, const Snapshot& s) { return v < s.world.time; });
  return it == snapshots.begin() ? 0 : static_cast<std::size_t>(it - snapshots.begin()) - 1;
}

void Recording::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write the recording");
  Writer w(out);
  out.write(kMagic, sizeof kMagic);
  w.u32(kVersion);
  w.u64(info.seed);
  w.f64(info.dt);
  w.str(info.blue_policy);
  w.str(info.yellow_policy);
  w.str(info.description);
  w.str(info.physics);
  w.str(info.build);

  w.u64(snapshots.size());
  for (const Snapshot& s : snapshots) {
    writeState(w, s.world);
    writeCommand(w, s.command);
    for (const auto& team : s.targets) {
      for (const auto& t : team) {
        w.u8(t ? 1 : 0);
        if (t) w.vec(*t);
      }
    }
  }
  w.u64(events.size());
  for (const Event& e : events) {
    w.i64(e.tick);
    w.u8(static_cast<std::uint8_t>(e.kind));
    writeTeam(w, e.team);
    w.str(e.text);
  }
  w.u64(label_changes.size());
  for (const LabelChange& c : label_changes) {
    w.i64(c.tick);
    w.u8(static_cast<std::uint8_t>(c.team));
    for (const auto& l : c.labels.robots) w.str(l);
    w.str(c.labels.team_state);
    w.str(c.labels.active_path);
  }
  out.write(kMagic, sizeof kMagic);  // the end marker: a cut file lacks it
  if (!out) throw std::runtime_error(path + ": writing the recording failed");
}

Recording Recording::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordingError(path + ": cannot open the recording");
  Reader r(in, path);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  if (in.gcount() != sizeof magic || std::memcmp(magic, kMagic, sizeof magic) != 0) {
    r.fail("not a vsss recording");
  }
  const std::uint32_t version = r.u32();
  if (version < kOldestVersion || version > kVersion) {
    r.fail("recording version " + std::to_string(version) + "; this build reads versions " +
           std::to_string(kOldestVersion) + " to " + std::to_string(kVersion));
  }
  Recording rec;
  rec.info.seed = r.u64();
  rec.info.dt = r.f64();
  rec.info.blue_policy = r.str();
  rec.info.yellow_policy = r.str();
  rec.info.description = r.str();
  if (!(rec.info.dt > 0.0 && rec.info.dt <= 1.0)) r.fail("corrupt (dt is not in (0, 1] s)");
  rec.info.physics = r.str();
  if (version >= 3) rec.info.build = r.str();

  // Bytes of the smallest snapshot, event and label change on disk.
  constexpr std::uint64_t kMinSnapshot = 8 + 8 + 32 + 6 * 65 + 9 + 12 + 6;
  constexpr std::uint64_t kMinEvent = 8 + 1 + 1 + 4;
  constexpr std::uint64_t kMinLabels = 8 + 1 + 5 * 4;
  rec.snapshots.resize(r.fitting("snapshots", kMinSnapshot));
  for (Snapshot& s : rec.snapshots) {
    s.world = readState(r);
    s.command = readCommand(r);
    for (auto& team : s.targets) {
      for (auto& t : team) {
        if (r.u8() != 0) t = r.vec();
      }
    }
    const std::size_t k = static_cast<std::size_t>(&s - rec.snapshots.data());
    if (auto why = checkSnapshot(s, k > 0 ? &s - 1 : nullptr, rec.info.dt)) {
      r.fail("snapshot " + std::to_string(k) + ": " + *why);
    }
  }
  // Events and label changes lie inside the recorded ticks, in order.
  // Events and label changes are in tick order, from tick 0 to just past the last snapshot.
  const std::int64_t end_tick = rec.snapshots.empty() ? 0 : rec.snapshots.back().world.tick + 1;
  const auto inOrder = [&](std::int64_t tick, std::int64_t& last, const char* what) {
    if (tick < 0 || tick > end_tick || tick < last) {
      r.fail(std::string("corrupt (") + what + " at tick " + std::to_string(tick) +
             " out of order or range)");
    }
    last = tick;
  };
  std::int64_t last_tick = 0;
  rec.events.resize(r.fitting("events", kMinEvent));
  for (Event& e : rec.events) {
    e.tick = r.i64();
    e.kind = r.enumeration<EventKind>(4);
    e.team = readTeam(r);
    e.text = r.str();
    inOrder(e.tick, last_tick, "an event");
  }
  last_tick = 0;
  rec.label_changes.resize(r.fitting("label changes", kMinLabels));
  for (LabelChange& c : rec.label_changes) {
    c.tick = r.i64();
    c.team = r.enumeration<Team>(1);
    for (auto& l : c.labels.robots) l = r.str();
    c.labels.team_state = r.str();
    c.labels.active_path = r.str();
    inOrder(c.tick, last_tick, "a label change");
  }
  in.read(magic, sizeof magic);
  if (in.gcount() != sizeof magic || std::memcmp(magic, kMagic, sizeof magic) != 0) {
    r.fail("truncated (the end marker is missing)");
  }
  return rec;
}

}  // namespace vsss::sim
