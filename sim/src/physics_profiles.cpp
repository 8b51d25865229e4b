#include "vsss/sim/physics_profiles.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "vsss/sim/geometry.h"
#include "vsss/sim/hash.h"

namespace vsss::sim {

SimConfig firasimProfile() {
  return SimConfig{};
}

SimConfig realRobotProfile() {
  SimConfig c;
  c.profile = "real-robot";
  RobotModel& r = c.robot;
  // A competitive VSSS robot: TraveSim's model of one (mass, wheel radius and separation, 650
  // RPM motors), inside the rulebook's 7.5 cm cube.
  r.mass = 0.18;                            // kg (TraveSim)
  r.wheel_radius = 0.025;                   // m (TraveSim)
  r.wheel_track = 0.055;                    // m (TraveSim wheel separation)
  r.motor_free_speed = 650 * 2 * kPi / 60;  // rad/s, 650 RPM (TraveSim) = 68.1
  r.max_wheel_speed = r.motor_free_speed;   // 1.70 m/s at the rim
  r.motor_torque = 0.059;  // N m, stall torque of a 6 V 30:1 micro metal gearmotor (Pololu)
  r.wheel_inertia = 0.5 * 0.01 * 0.025 * 0.025;  // kg m^2, a 10 g wheel as a solid disc
  r.caster_friction = 0.0;       // two wheels and low-friction skids: no caster drag
  r.traction_coefficient = 0.8;  // rubber on MDF
  r.command_latency = 0.0;       // a radio link well under one tick
  BallModel& b = c.ball;
  b.radius = 0.02135;  // m, golf ball (rulebook)
  b.mass = 0.046;      // kg, golf ball (TraveSim)
  // A golf ball on the MDF/rubber-mat floor: launched at 1 m/s it stops after about 1.5 m
  // (the project's earlier calibration target, docs/SIM.md).
  b.rolling_deceleration = 0.30;
  b.linear_drag = 0.05;
  b.placement_drop = 0.0;  // placed by hand, on the floor
  c.restitution = {0.5, 0.3, 0.05, 0.05};
  c.friction = {0.3, 0.3, 0.3};
  return c;
}

std::optional<SimConfig> namedProfile(std::string_view name) {
  if (name == "firasim") return firasimProfile();
  if (name == "real-robot") return realRobotProfile();
  return std::nullopt;
}

std::vector<std::string> profileNames() {
  return {"firasim", "real-robot"};
}

namespace {

#define VSSS_REAL(path) [](SimConfig& c) -> double* { return &c.path; }, nullptr
#define VSSS_INT(path) nullptr, [](SimConfig& c) -> int* { return &c.path; }

// The ranges are what a VSSS world can mean, not what a double can hold: a robot inside the
// rulebook's 7.5 cm cube (a little room either way), wheels of 0.5-5 cm, masses from a 50 g toy
// to 10 kg, a ball from 1 to 5 cm (the golf ball is 2.135 cm), coefficients of friction up to 2
// (rubber on MDF is about 0.8-1), a control tick of 1-50 ms (the league runs 60 Hz). A zero or
// 1e-300 where the models divide (stop_speed, wheel_radius, dt) is refused here, and
// checkConfig() adds the limits that involve two fields.
std::vector<ConfigField> makeFields() {
  return {
      {"dt", "s", 0.001, 0.05, false, false, VSSS_REAL(dt)},
      {"substeps", "1", 1, 100, false, true, VSSS_INT(substeps)},
      {"velocity_iterations", "1", 1, 100, false, true, VSSS_INT(velocity_iterations)},
      {"position_iterations", "1", 1, 100, false, true, VSSS_INT(position_iterations)},
      {"body_order", "1", 0, 2, false, true, VSSS_INT(body_order)},
      {"gravity", "m/s^2", 0.1, 100, false, false, VSSS_REAL(gravity)},
      {"robot.size", "m", 0.03, 0.1, false, false, VSSS_REAL(robot.size)},
      {"robot.mass", "kg", 0.05, 10, false, false, VSSS_REAL(robot.mass)},
      {"robot.wheel_radius", "m", 0.005, 0.05, false, false, VSSS_REAL(robot.wheel_radius)},
      {"robot.wheel_track", "m", 0.02, 0.2, false, false, VSSS_REAL(robot.wheel_track)},
      {"robot.max_wheel_speed", "rad/s", 0, 500, true, false, VSSS_REAL(robot.max_wheel_speed)},
      {"robot.motor_free_speed", "rad/s", 0, 500, false, false, VSSS_REAL(robot.motor_free_speed)},
      {"robot.motor_torque", "N m", 0, 10, true, false, VSSS_REAL(robot.motor_torque)},
      {"robot.wheel_inertia", "kg m^2", 0, 0.01, false, false, VSSS_REAL(robot.wheel_inertia)},
      {"robot.caster_friction", "1", 0, 2, false, false, VSSS_REAL(robot.caster_friction)},
      {"robot.traction_coefficient", "1", 0, 2, true, false, VSSS_REAL(robot.traction_coefficient)},
      {"robot.command_latency", "s", 0, 1, false, false, VSSS_REAL(robot.command_latency)},
      {"ball.radius", "m", 0.01, 0.05, false, false, VSSS_REAL(ball.radius)},
      {"ball.mass", "kg", 0.005, 1, false, false, VSSS_REAL(ball.mass)},
      {"ball.floor_friction", "1", 0, 2, false, false, VSSS_REAL(ball.floor_friction)},
      {"ball.rolling_deceleration", "m/s^2", 0, 10, false, false,
       VSSS_REAL(ball.rolling_deceleration)},
      {"ball.linear_drag", "1/s", 0, 10, false, false, VSSS_REAL(ball.linear_drag)},
      {"ball.stop_speed", "m/s", 0, 0.5, true, false, VSSS_REAL(ball.stop_speed)},
      {"ball.placement_drop", "m", 0, 0.1, false, false, VSSS_REAL(ball.placement_drop)},
      {"ball.floor_restitution", "1", 0, 1, false, false, VSSS_REAL(ball.floor_restitution)},
      {"ball.wall_friction", "1", 0, 2, false, false, VSSS_REAL(ball.wall_friction)},
      {"ball.wall_spin_kept_normal", "1", -1, 1, false, false,
       VSSS_REAL(ball.wall_spin_kept_normal)},
      {"ball.wall_spin_kept_along", "1", -1, 1, false, false, VSSS_REAL(ball.wall_spin_kept_along)},
      {"restitution.ball_wall", "1", 0, 1, false, false, VSSS_REAL(restitution.ball_wall)},
      {"restitution.ball_robot", "1", 0, 1, false, false, VSSS_REAL(restitution.ball_robot)},
      {"restitution.robot_wall", "1", 0, 1, false, false, VSSS_REAL(restitution.robot_wall)},
      {"restitution.robot_robot", "1", 0, 1, false, false, VSSS_REAL(restitution.robot_robot)},
      {"friction.ball_robot", "1", 0, 2, false, false, VSSS_REAL(friction.ball_robot)},
      {"friction.robot_wall", "1", 0, 2, false, false, VSSS_REAL(friction.robot_wall)},
      {"friction.robot_robot", "1", 0, 2, false, false, VSSS_REAL(friction.robot_robot)},
  };
}

#undef VSSS_REAL
#undef VSSS_INT

}  // namespace

double ConfigField::get(const SimConfig& c) const {
  auto& m = const_cast<SimConfig&>(c);  // the accessors only read here
  return real ? *real(m) : static_cast<double>(*whole(m));
}

void ConfigField::set(SimConfig& c, double v) const {
  if (real) {
    *real(c) = v;
  } else {
    *whole(c) = static_cast<int>(v);
  }
}

bool ConfigField::accepts(double v) const {
  if (!std::isfinite(v)) return false;
  if (integer && v != std::floor(v)) return false;
  if (open_min ? !(v > min) : !(v >= min)) return false;
  return v <= max;
}

std::string ConfigField::range() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s%g, %g]%s", open_min ? "(" : "[", min, max,
                integer ? ", a whole number" : "");
  return buf;
}

const std::vector<ConfigField>& configFields() {
  static const std::vector<ConfigField> fields = makeFields();
  return fields;
}

const ConfigField* findConfigField(std::string_view key) {
  for (const ConfigField& f : configFields()) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

std::optional<std::string> checkConfig(const SimConfig& c) {
  char text[240];
  // What a team's controller commands (max_wheel_speed) and what a motor allows (free speed).
  const double wheel = c.robot.motor_free_speed > 0.0
                           ? std::max(c.robot.max_wheel_speed, c.robot.motor_free_speed)
                           : c.robot.max_wheel_speed;
  const double top = wheel * c.robot.wheel_radius;  // m/s at the rim
  if (top > kMaxDrivenSpeed) {
    std::snprintf(text, sizeof text,
                  "robot.max_wheel_speed%s x robot.wheel_radius = %.3g m/s: robots would drive "
                  "faster than %.3g m/s (half the %.3g m/s a recording may hold, for pushes)",
                  c.robot.motor_free_speed > 0.0 ? " (or motor_free_speed)" : "", top,
                  kMaxDrivenSpeed, 2 * kMaxDrivenSpeed);
    return std::string(text);
  }
  const double turn = 2 * top / c.robot.wheel_track;  // rad/s, spinning on the spot
  if (turn > kMaxDrivenTurn) {
    std::snprintf(text, sizeof text,
                  "robot.wheel_track %.3g m with a rim speed of %.3g m/s spins a robot at %.3g "
                  "rad/s, more than %.3g rad/s (half the %.3g rad/s a recording may hold)",
                  c.robot.wheel_track, top, turn, kMaxDrivenTurn, 2 * kMaxDrivenTurn);
    return std::string(text);
  }
  const double h = c.dt / c.substeps;  // s, one physics step
  if (h < kMinPhysicsStep || h > kMaxPhysicsStep) {
    std::snprintf(text, sizeof text,
                  "dt / substeps = %.3g s per physics step, outside [%.3g, %.3g] s", h,
                  kMinPhysicsStep, kMaxPhysicsStep);
    return std::string(text);
  }
  return std::nullopt;
}

std::string suspectFields(const SimConfig& c, std::string_view group) {
  // The named profile c is closest to: its base, most likely.
  const SimConfig* base = nullptr;
  std::size_t fewest = configFields().size() + 1;
  const SimConfig profiles[] = {firasimProfile(), realRobotProfile()};
  for (const SimConfig& p : profiles) {
    std::size_t differ = 0;
    for (const ConfigField& f : configFields()) differ += f.get(c) != f.get(p);
    if (differ < fewest) {
      fewest = differ;
      base = &p;
    }
  }
  std::string list;
  for (const ConfigField& f : configFields()) {
    const bool general = f.key.find('.') == std::string::npos;  // dt, substeps, gravity, ...
    const bool in_group = f.key.rfind(std::string(group), 0) == 0 ||
                          (group == "ball." && f.key.find(".ball_") != std::string::npos) ||
                          (group == "robot." && f.key.find(".robot_") != std::string::npos);
    if ((general || in_group) && f.get(c) != f.get(*base)) {
      list += (list.empty() ? "" : ", ") + f.key;
    }
  }
  if (list.empty()) {
    return "no field of it differs from profile '" + base->profile +
           "': a fault of the world, please report it";
  }
  return "likely cause: " + list + " (differing from profile '" + base->profile + "')";
}

std::uint64_t configHash(const SimConfig& c) {
  Fnv1a h;
  for (const ConfigField& f : configFields()) h.f64(f.get(c));
  return h.value();
}

std::string describePhysics(const SimConfig& c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %016" PRIx64, configHash(c));
  return c.profile + buf;
}

}  // namespace vsss::sim
