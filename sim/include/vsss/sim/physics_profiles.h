#pragma once
// Named physics profiles, the table of every SimConfig field (key, unit, range) and the hash of
// a configuration's values. The YAML profile reader (app), the calibration fit and the
// recordings all go through this table, so a new field is one line here.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsss/sim/sim_config.h"

namespace vsss::sim {

// FIRASim, the world of the paper's games: SimConfig's defaults.
SimConfig firasimProfile();
// A real VSSS robot from documented numbers (docs/SIM.md cites them).
SimConfig realRobotProfile();
// The profile called `name`, or nullopt.
std::optional<SimConfig> namedProfile(std::string_view name);
std::vector<std::string> profileNames();

struct ConfigField {
  std::string key;              // as in a YAML profile: "robot.mass"
  std::string unit;             // "kg", "1" for dimensionless
  double min, max;              // the allowed range, inclusive unless open_min
  bool open_min;                // the value must be > min
  bool integer;                 // an int field
  double* (*real)(SimConfig&);  // exactly one of real / whole is set
  int* (*whole)(SimConfig&);

  double get(const SimConfig& c) const;
  void set(SimConfig& c, double v) const;
  bool accepts(double v) const;
  std::string range() const;  // "> 0", "[0, 1]", ...
};

const std::vector<ConfigField>& configFields();
const ConfigField* findConfigField(std::string_view key);

// Limits that involve two fields (each field's own range is in configFields()): robots cannot
// drive faster than kMaxDrivenSpeed or spin faster than kMaxDrivenTurn (half of the world's state
// limits, state_limits.h, which leave the other half for a push), and one physics step is
// between kMinPhysicsStep and kMaxPhysicsStep. Returns why `c` breaks one, or nullopt.
inline constexpr double kMaxDrivenSpeed = 2.5;       // m/s; VSSS robots reach 1.2-2 m/s
inline constexpr double kMaxDrivenTurn = 100.0;      // rad/s
inline constexpr double kMinPhysicsStep = 1e-4;      // s (10 kHz)
inline constexpr double kMaxPhysicsStep = 1.0 / 60;  // s (Box2D's manual: 60 Hz or faster)
std::optional<std::string> checkConfig(const SimConfig& c);

// For an impossible state of a body of `group` ("ball." or "robot."): the fields of `c` most
// likely responsible, those of that body and the world's steps that differ from the named
// profile `c` is closest to, as "likely cause: robot.motor_torque, dt (differing from profile
// 'firasim')".
std::string suspectFields(const SimConfig& c, std::string_view group);

// FNV-1a over the exact bits of every field's value (not the profile name).
std::uint64_t configHash(const SimConfig& c);
// "firasim 1a2b3c4d5e6f7081": how recordings and reports name the physics.
std::string describePhysics(const SimConfig& c);

}  // namespace vsss::sim
