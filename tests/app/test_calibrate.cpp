// Calibration against FIRASim's traces, the physics profile files and the scenario `physics:` key.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "vsss/app/calibration.h"
#include "vsss/app/physics.h"
#include "vsss/app/scenario.h"
#include "vsss/sim/physics_profiles.h"

using namespace vsss;
using namespace vsss::app;

namespace {

const std::string kTraces = VSSS_SOURCE_DIR "/tests/data/firasim/";

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A scratch copy of a trace with its own sidecar text.
std::string traceWithSidecar(const std::string& name, const std::string& sidecar) {
  const std::filesystem::path dir = VSSS_BINARY_DIR "/calibrate_scratch";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kTraces + "robot_straight_w50.csv", dir / (name + ".csv"),
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / (name + ".yaml")) << sidecar;
  return (dir / (name + ".csv")).string();
}

}  // namespace

TEST_CASE("every FIRASim trace replays within tolerance with the firasim profile") {
  for (const char* name : {"ball_roll_v0.5", "ball_wall45_v1.0", "robot_straight_w50",
                           "robot_spin_w50", "robot_hits_ball_w50", "robot_wall90_w50"}) {
    INFO(name);
    const Trace tr = readTrace(kTraces + name + ".csv");
    const TraceComparison c = compareTrace(tr, sim::firasimProfile());
    CHECK(c.ok());
    CHECK_FALSE(c.figures.empty());
  }
}

TEST_CASE("the old rSim-like robot does not pass as FIRASim: the check can fail") {
  const Trace tr = readTrace(kTraces + "robot_straight_w50.csv");
  const TraceComparison c = compareTrace(tr, sim::realRobotProfile());
  CHECK_FALSE(c.ok());
  CHECK(c.rms_robot > 0.05);  // 1.7 m/s of motors against FIRASim's 1.0
}

TEST_CASE("a figure is measured the same way on both trajectories") {
  const Trace tr = readTrace(kTraces + "robot_straight_w50.csv");
  const auto figures = traceFigures(tr, tr.frames);
  REQUIRE(figures.size() == 4);
  CHECK(figures[0].name == "top speed");
  CHECK(figures[0].value == Approx(1.0).epsilon(0.01));  // FIRASim at (50, 50)
  CHECK(figures[2].name == "braking distance");
  CHECK(figures[2].value == Approx(0.086).epsilon(0.02));
}

TEST_CASE("the fit recovers a physics parameter moved away from FIRASim's") {
  const std::vector<Trace> traces = {readTrace(kTraces + "robot_straight_w50.csv"),
                                     readTrace(kTraces + "robot_straight_w25.csv")};
  sim::SimConfig start = sim::firasimProfile();
  start.robot.caster_friction = 0.20;
  CHECK_FALSE(compareTrace(traces[0], start).ok());
  const FitReport fit = fitPhysics(traces, start, {"robot.caster_friction"}, 15);
  CHECK(fit.cost_after < 0.1 * fit.cost_before);
  CHECK(fit.fitted.robot.caster_friction == Approx(0.325).epsilon(0.03));
  CHECK(compareTrace(traces[0], fit.fitted).ok());
}

TEST_CASE("trace sidecars are read strictly, naming the file and line") {
  const std::string bad_key =
      traceWithSidecar("bad_key", "kind: robot_straight\nrobbot: [0, 0, 0]\n");
  CHECK_THAT(errorOf([&] { readTrace(bad_key); }),
             Catch::Contains("bad_key.yaml:2:1: unknown key 'robbot'"));
  const std::string bad_kind =
      traceWithSidecar("bad_kind", "kind: robot_flies\nrobot: [0, 0, 0]\n");
  CHECK_THAT(errorOf([&] { readTrace(bad_kind); }),
             Catch::Contains("bad_kind.yaml:1:7: unknown kind"));
  const std::string no_sidecar = VSSS_BINARY_DIR "/calibrate_scratch/none.csv";
  std::filesystem::copy_file(kTraces + "ball_roll_v0.5.csv", no_sidecar,
                             std::filesystem::copy_options::overwrite_existing);
  CHECK_THAT(errorOf([&] { readTrace(no_sidecar); }), Catch::Contains("none.yaml: no such file"));
  // Like every YAML input: no key twice, one document, every number in a range with its unit.
  const std::string twice =
      traceWithSidecar("twice", "kind: robot_straight\nrobot: [0, 0, 0]\nrobot: [1, 0, 0]\n");
  CHECK_THAT(errorOf([&] { readTrace(twice); }), Catch::Contains("duplicate key 'robot'"));
  const std::string two_docs =
      traceWithSidecar("two_docs", "kind: robot_straight\nrobot: [0, 0, 0]\n---\nkind: x\n");
  CHECK_THAT(errorOf([&] { readTrace(two_docs); }), Catch::Contains("a second YAML document"));
  const std::string far =
      traceWithSidecar("far", "kind: ball_roll\nball: {position: [1e300, 0]}\n");
  CHECK_THAT(errorOf([&] { readTrace(far); }),
             Catch::Contains("far.yaml:2:19: ball position must be in [-2, 2] m"));
  const std::string fast = traceWithSidecar(
      "fast", "kind: robot_straight\nrobot: [0, 0, 0]\ncommands:\n  - {at: 0, wheels: [1e9, 0]}\n");
  CHECK_THAT(errorOf([&] { readTrace(fast); }),
             Catch::Contains("wheels (left, right in rad/s) must be in [-500, 500] rad/s"));
  // The trace itself through the bounded reader: a device or a folder is refused unopened.
  CHECK_THAT(errorOf([&] { readTrace("/dev/zero"); }),
             Catch::Contains("/dev/zero: not a regular file (a device)"));
  CHECK_THAT(errorOf([&] { readTrace(VSSS_BINARY_DIR); }), Catch::Contains("not a regular file"));
}

TEST_CASE("a physics file overrides fields of its base profile") {
  const sim::SimConfig c = parsePhysics(
      "base: real-robot\nname: heavier\nrobot:\n  mass: 0.25\nball: {rolling_deceleration: 0.2}\n",
      "p.yaml");
  CHECK(c.profile == "heavier");
  CHECK(c.robot.mass == 0.25);
  CHECK(c.ball.rolling_deceleration == 0.2);
  CHECK(c.robot.wheel_radius == sim::realRobotProfile().robot.wheel_radius);
  CHECK(sim::configHash(c) != sim::configHash(sim::realRobotProfile()));
  CHECK(parsePhysics("dt: 0.02\n", "q.yaml").profile == "q.yaml");
}

TEST_CASE("a physics file is strict: unknown keys, wrong types and ranges name file:line:column") {
  CHECK(errorOf([] {
          parsePhysics("robot:\n  masss: 2\n", "p.yaml");
        }).starts_with("p.yaml:2:3: unknown key 'robot.masss' (known: size, mass,"));
  CHECK(errorOf([] { parsePhysics("robot:\n  mass: heavy\n", "p.yaml"); }) ==
        "p.yaml:2:9: 'robot.mass' must be a number, not 'heavy'");
  CHECK(errorOf([] { parsePhysics("robot:\n  mass: -1\n", "p.yaml"); }) ==
        "p.yaml:2:9: 'robot.mass' = -1 is out of range [0.05, 10] (kg)");
  // Where a model divides, a zero or a denormal is refused (these hung Box2D for ever).
  CHECK(errorOf([] { parsePhysics("ball:\n  stop_speed: 0\n", "p.yaml"); }) ==
        "p.yaml:2:15: 'ball.stop_speed' = 0 is out of range (0, 0.5] (m/s)");
  CHECK(errorOf([] {
          parsePhysics("robot: {wheel_radius: 1e-300}\n", "p.yaml");
        }).starts_with("p.yaml:1:23: 'robot.wheel_radius' = 1e-300 is out of range [0.005"));
  CHECK(errorOf([] {
          parsePhysics("dt: 1e-300\n", "p.yaml");
        }).starts_with("p.yaml:1:5: 'dt' = 1e-300 is out of range [0.001, 0.05]"));
  // Fields in range that together make robots faster than a recording may hold.
  CHECK(errorOf([] {
          parsePhysics("robot: {wheel_radius: 0.05, max_wheel_speed: 100}\n", "p.yaml");
        }).find("robots would drive faster than 2.5 m/s") != std::string::npos);
  CHECK(errorOf([] {
          parsePhysics("robot: {wheel_track: 0.02, wheel_radius: 0.04}\n", "p.yaml");
        }).find("spins a robot at") != std::string::npos);
  CHECK(errorOf([] {
          parsePhysics("dt: 0.05\nsubsteps: 1\n", "p.yaml");
        }).find("per physics step, outside") != std::string::npos);
  CHECK(errorOf([] {
          parsePhysics("substeps: 2.5\n", "p.yaml");
        }).starts_with("p.yaml:1:11: 'substeps' = 2.5 is out of range [1, 100], a whole number"));
  CHECK(errorOf([] {
          parsePhysics("base: rsim\n", "p.yaml");
        }).starts_with("p.yaml:1:7: unknown profile 'rsim'"));
  CHECK(errorOf([] {
          parsePhysics("ball: [1, 2]\n", "p.yaml");
        }).starts_with("p.yaml:1:7: 'ball' must be a mapping of its fields"));
  CHECK(errorOf([] { loadPhysics("fira"); }).starts_with("unknown physics profile 'fira'"));
  CHECK(errorOf([] { loadPhysics("missing.yaml"); }) == "missing.yaml: no such file");
}

TEST_CASE("the fit's printed overlay reads back as the same physics") {
  sim::SimConfig c = sim::firasimProfile();
  c.robot.caster_friction = 0.3125;
  c.restitution.robot_wall = 0.11;
  const sim::SimConfig back = parsePhysics(physicsOverlay(c, sim::firasimProfile()), "fit.yaml");
  CHECK(sim::configHash(back) == sim::configHash(c));
}

TEST_CASE("a scenario chooses its physics with `physics:`") {
  const std::string base =
      "name: p\ntime_limit: 1\nteams: {blue: {policy: idle}, yellow: {policy: idle}}\n"
      "expect: {always: [{inside_field: true}]}\n";
  CHECK(parseScenario(base, "s.yaml").physics.profile == "firasim");
  CHECK(parseScenario(base + "physics: real-robot\n", "s.yaml").physics.profile == "real-robot");
  CHECK(errorOf([&] {
          parseScenario(base + "physics: moon\n", "s.yaml");
        }).starts_with("s.yaml:5:10: physics: unknown physics profile 'moon'"));
}
