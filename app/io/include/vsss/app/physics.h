#pragma once
// Choosing the world's physics: a profile name (firasim, real-robot) or a YAML file that
// overrides fields of one. docs/SIM.md describes the file format.
#include <stdexcept>
#include <string>

#include "vsss/sim/sim_config.h"
#include "vsss/sim/world_state.h"

namespace YAML {
class Node;
}

namespace vsss::app {

// A bad profile name or a bad profile file; the message names the file:line:column.
struct PhysicsError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// `spec` is a profile name or the path of a YAML profile file (paths are taken relative to
// `dir` when it is not empty). Throws PhysicsError.
sim::SimConfig loadPhysics(const std::string& spec, const std::string& dir = "");

// The text of a YAML profile file: an optional `base: NAME` (default firasim), an optional
// `name:`, then nested maps of SimConfig fields (`robot: {mass: 2.4}`). Every key must be a
// field, every value a number in its range. `file` names the source in errors.
sim::SimConfig parsePhysics(const std::string& yaml_text, const std::string& file);

// A profile read once at the start of a run and kept for all its games, identified by its
// values (sim::describePhysics: the profile name and configHash): two runs played the same world
// exactly when their ids are equal, whatever the file's path or whether it changed since.
struct LoadedPhysics {
  sim::SimConfig config;
  std::string id;  // "" until loaded (a manifest read back has the id only)
  bool operator==(const LoadedPhysics& o) const { return id == o.id; }
};
LoadedPhysics loadPhysicsOnce(const std::string& spec);

// Runs a world on `c` for a few seconds with every robot at full speed and the ball struck at
// them; throws sim::ImpossibleStateError (exit 2, naming tick, body and likely field) when the
// profile leads the world into a state it cannot be in. `vsss tournament` runs it before its
// first game, the physics fuzz target on every input. Returns the final state.
sim::WorldState smokeRunPhysics(const sim::SimConfig& c);

// A YAML overlay of the fields in which `c` differs from its base profile `base`: a profile
// file `vsss calibrate --fit` prints and --physics reads back.
std::string physicsOverlay(const sim::SimConfig& c, const sim::SimConfig& base);

// The help text of --physics.
inline constexpr const char* kPhysicsHelp =
    "Physics: a profile (firasim, real-robot) or a YAML file overriding one";

}  // namespace vsss::app
