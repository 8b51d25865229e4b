// Strict reading of physics profile files: every key is a SimConfig field, every value a number
// in its range, and every error names the file, line and column.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "vsss/app/physics.h"

#include "vsss/app/input.h"
#include "vsss/sim/physics_profiles.h"
#include "vsss/sim/world.h"

namespace vsss::app {
namespace {

std::string profileList() {
  std::string s;
  for (const auto& n : sim::profileNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

class PhysicsReader {
 public:
  explicit PhysicsReader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const auto m = at.Mark();
    throw PhysicsError(file_ + ":" + std::to_string(m.line + 1) + ":" +
                       std::to_string(m.column + 1) + ": " + what);
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, "'" + key + "' must be a number");
    const std::string& s = n.Scalar();
    std::istringstream in(s);
    in.imbue(std::locale::classic());
    double v = 0.0;
    in >> v;
    if (s.empty() || in.fail() || !in.eof())
      fail(n, "'" + key + "' must be a number, not '" + s + "'");
    return v;
  }

  // Reads the fields under `prefix` ("" for the top level) into `c`.
  void fields(const YAML::Node& map, const std::string& prefix, sim::SimConfig& c) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (prefix.empty() && (key == "base" || key == "name")) continue;
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      const YAML::Node value = kv.second;
      if (value.IsMap()) {
        if (!hasGroup(path)) fail(kv.first, "unknown key '" + path + "'" + known(prefix));
        fields(value, path, c);
        continue;
      }
      if (hasGroup(path)) fail(value, "'" + path + "' must be a mapping of its fields");
      const sim::ConfigField* f = sim::findConfigField(path);
      if (!f) fail(kv.first, "unknown key '" + path + "'" + known(prefix));
      const double v = number(value, path);
      if (!f->accepts(v)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%g", v);
        fail(value,
             "'" + path + "' = " + buf + " is out of range " + f->range() + " (" + f->unit + ")");
      }
      f->set(c, v);
    }
  }

 private:
  static bool hasGroup(const std::string& path) {
    for (const auto& f : sim::configFields()) {
      if (f.key.rfind(path + ".", 0) == 0) return true;
    }
    return false;
  }
  // " (known: a, b, c)" for the keys directly under `prefix`.
  static std::string known(const std::string& prefix) {
    std::string list;
    std::string last;
    for (const auto& f : sim::configFields()) {
      std::string rest = f.key;
      if (!prefix.empty()) {
        if (f.key.rfind(prefix + ".", 0) != 0) continue;
        rest = f.key.substr(prefix.size() + 1);
      }
      const std::string head = rest.substr(0, rest.find('.'));
      if (head == last) continue;
      last = head;
      list += (list.empty() ? "" : ", ") + head;
    }
    if (prefix.empty()) list = "base, name, " + list;
    return " (known: " + list + ")";
  }
  std::string file_;
};

}  // namespace

sim::SimConfig parsePhysics(const std::string& yaml_text, const std::string& file) {
  const PhysicsReader r(file);
  const YAML::Node root = loadYamlDocument(yaml_text, file);  // one document, no duplicate keys
  if (!root.IsMap()) r.fail(root, "a physics file must be a mapping of SimConfig fields");
  sim::SimConfig c = sim::firasimProfile();
  if (const YAML::Node base = root["base"]) {
    if (!base.IsScalar()) r.fail(base, "'base' must be a profile name");
    const auto named = sim::namedProfile(base.Scalar());
    if (!named) r.fail(base, "unknown profile '" + base.Scalar() + "' (" + profileList() + ")");
    c = *named;
  }
  if (const YAML::Node name = root["name"]) {
    if (!name.IsScalar() || name.Scalar().empty()) r.fail(name, "'name' must be a text");
    c.profile = name.Scalar();
  } else {
    c.profile = std::filesystem::path(file).filename().string();
  }
  r.fields(root, "", c);
  // Limits between fields: each is in range, but together robots would outrun the recordings.
  if (auto why = sim::checkConfig(c)) r.fail(root, *why);
  return c;
}

sim::SimConfig loadPhysics(const std::string& spec, const std::string& dir) {
  if (auto named = sim::namedProfile(spec)) return *named;
  const bool looks_like_file =
      spec.find('/') != std::string::npos || spec.ends_with(".yaml") || spec.ends_with(".yml");
  if (!looks_like_file) {
    throw PhysicsError("unknown physics profile '" + spec + "' (" + profileList() +
                       ", or a .yaml file)");
  }
  std::filesystem::path path(spec);
  if (!dir.empty() && path.is_relative()) path = std::filesystem::path(dir) / path;
  return parsePhysics(readInputFile(path.string(), kMaxPhysicsBytes), path.string());
}

LoadedPhysics loadPhysicsOnce(const std::string& spec) {
  LoadedPhysics p;
  p.config = loadPhysics(spec);
  p.id = sim::describePhysics(p.config);
  return p;
}

sim::WorldState smokeRunPhysics(const sim::SimConfig& c) {
  sim::World world(c);
  world.place(sim::kickoffLineup(world.field()));
  sim::Placement strike;
  strike.ball = sim::BallState{{0.0, 0.0}, {-8.0, 1.0}};  // m, m/s: hard at the blue robots
  world.place(strike);
  sim::Commands full{};
  const double w = c.robot.max_wheel_speed;  // rad/s
  for (auto& team : full) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) team[i] = {w, i == 1 ? -w : w};  // 1 spins
  }
  const long ticks = std::lround(3.0 / c.dt);  // 3 s: into the walls, each other and the ball
  for (long k = 0; k < ticks; ++k) world.step(full);
  return world.state();
}

std::string physicsOverlay(const sim::SimConfig& c, const sim::SimConfig& base) {
  std::ostringstream out;
  out << "base: " << base.profile << "\n";
  std::string group;
  for (const auto& f : sim::configFields()) {
    const double v = f.get(c);
    if (v == f.get(base)) continue;
    const auto dot = f.key.find('.');
    const std::string g = dot == std::string::npos ? "" : f.key.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? f.key : f.key.substr(dot + 1);
    if (g != group && !g.empty()) out << g << ":\n";
    group = g;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out << (g.empty() ? "" : "  ") << leaf << ": " << buf << "  # " << f.unit << "\n";
  }
  return out.str();
}

}  // namespace vsss::app
