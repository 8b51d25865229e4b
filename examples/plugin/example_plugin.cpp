// An example plugin (docs/EXTENDING.md): one BT leaf and one policy, registered from a shared
// library that vsss loads with --plugin, without rebuilding vsss.
//
//   BallInTheirThird   condition: the ball is in the opponents' third (own frame x > 0.25 m:
//                      the field is 1.50 m long, so the thirds meet at +-0.25 m)
//   spinner            policy: every robot turns on the spot (wheels at +-10 rad/s)
//
// Build: CMake builds it as examples/plugin/libvsss_example_plugin.so. Play with it:
//   vsss match --plugin build/release/examples/plugin/libvsss_example_plugin.so
//              --blue bt:examples/plugin/coach_with_plugin.xml --yellow spinner
#include "vsss/app/plugin.h"
#include "vsss/app/policies.h"
#include "vsss/bt/bt.h"
#include "vsss/sim/team_policy.h"
#include "vsss/strategy/bt_coach.h"

namespace {

constexpr double kTheirThird = 0.25;  // m, own frame: a third of the 1.50 m field from the centre
constexpr double kSpin = 10.0;        // rad/s per wheel, opposite signs

class Spinner : public vsss::sim::TeamPolicy {
 public:
  std::string name() const override { return "spinner"; }
  vsss::sim::TeamCommands tick(const vsss::sim::Observation&) override {
    vsss::sim::TeamCommands c{};
    for (auto& w : c) w = {kSpin, -kSpin};
    return c;
  }
};

}  // namespace

extern "C" __attribute__((visibility("default"))) int vsss_plugin_register(int api_version) {
  if (api_version != vsss::app::kPluginApiVersion) return 1;
  vsss::app::registerBtNodes([](vsss::bt::Factory& f, vsss::strategy::BtCoach& coach) {
    f.registerSimpleCondition("BallInTheirThird", [&coach](vsss::bt::TreeNode&) {
      return coach.observation().ball.position.x > kTheirThird;
    });
  });
  vsss::app::registerPolicy(
      "spinner", [](const std::string&) { return std::make_unique<Spinner>(); }, false);
  return 0;
}
