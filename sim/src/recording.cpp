#include "vsss/sim/recording.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>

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
  if (version != kVersion) {
    r.fail("recording version " + std::to_string(version) + "; this build reads version " +
           std::to_string(kVersion));
  }
  Recording rec;
  rec.info.seed = r.u64();
  rec.info.dt = r.f64();
  rec.info.blue_policy = r.str();
  rec.info.yellow_policy = r.str();
  rec.info.description = r.str();
  rec.info.physics = r.str();

  rec.snapshots.resize(r.count("snapshots"));
  for (Snapshot& s : rec.snapshots) {
    s.world = readState(r);
    s.command = readCommand(r);
    for (auto& team : s.targets) {
      for (auto& t : team) {
        if (r.u8() != 0) t = r.vec();
      }
    }
  }
  rec.events.resize(r.count("events"));
  for (Event& e : rec.events) {
    e.tick = r.i64();
    e.kind = r.enumeration<EventKind>(4);
    e.team = readTeam(r);
    e.text = r.str();
  }
  rec.label_changes.resize(r.count("label changes"));
  for (LabelChange& c : rec.label_changes) {
    c.tick = r.i64();
    c.team = r.enumeration<Team>(1);
    for (auto& l : c.labels.robots) l = r.str();
    c.labels.team_state = r.str();
    c.labels.active_path = r.str();
  }
  in.read(magic, sizeof magic);
  if (in.gcount() != sizeof magic || std::memcmp(magic, kMagic, sizeof magic) != 0) {
    r.fail("truncated (the end marker is missing)");
  }
  return rec;
}

}  // namespace vsss::sim
