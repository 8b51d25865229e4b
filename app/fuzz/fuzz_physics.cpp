// libFuzzer target for physics profile files (--physics FILE): the input is a profile. It must be
// refused (std::invalid_argument naming the file, exit 2) or simulate: the world then runs two
// seconds with every robot at full speed and the ball struck at a robot, and must either stop
// with ImpossibleStateError (exit 2) or end in a finite state. A hang (libFuzzer's -timeout), a
// crash, a sanitizer report or a NaN is a finding. docs/INPUT.md.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "vsss/app/physics.h"
#include "vsss/sim/world_state.h"

namespace {

bool finite(const vsss::sim::WorldState& s) {
  bool ok = std::isfinite(s.ball.position.x) && std::isfinite(s.ball.position.y) &&
            std::isfinite(s.ball.velocity.x) && std::isfinite(s.ball.velocity.y);
  for (const auto& team : s.robots) {
    for (const auto& r : team) {
      ok = ok && std::isfinite(r.pose.position.x) && std::isfinite(r.pose.position.y) &&
           std::isfinite(r.pose.heading) && std::isfinite(r.velocity.x) &&
           std::isfinite(r.velocity.y) && std::isfinite(r.angular_velocity);
    }
  }
  return ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vsss::sim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SimConfig config;
  try {
    config = vsss::app::parsePhysics(text, "fuzz.yaml");
  } catch (const std::invalid_argument&) {
    return 0;  // refused with a message: the contract
  }
  try {
    if (!finite(vsss::app::smokeRunPhysics(config))) __builtin_trap();  // a NaN got through
  } catch (const std::invalid_argument&) {
    // World refused the profile or stopped at an impossible state, naming it: the contract.
  }
  return 0;
}
