#pragma once
// Calibration against FIRASim: a trace (FIRASim's CSV of one experiment plus a YAML sidecar with
// its placements and command times) is replayed in our world through the World's public API, and
// both trajectories are reduced to the same figures (top speed, acceleration time, braking
// distance, ball speed after a placement, restitution, ...). docs/SIM.md lists them.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsss/sim/commands.h"
#include "vsss/sim/geometry.h"
#include "vsss/sim/sim_config.h"
#include "vsss/sim/world_state.h"

namespace vsss::app {

// A malformed trace or sidecar; the message names the file and line.
struct TraceError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// One vision frame: the ball and the tracked robot (blue 0).
struct TraceFrame {
  double t = 0.0;  // s
  sim::Vec2 ball, ball_velocity;
  sim::Pose robot;
  sim::Vec2 robot_velocity;
  double robot_omega = 0.0;  // rad/s
  // The second robot (yellow 0) of two-robot traces; zero otherwise.
  sim::Pose robot2;
  sim::Vec2 robot2_velocity;
};

struct TimedCommand {
  double at = 0.0;  // s: sent after frame int(at / frame), acting from the step after it
  sim::WheelCommand wheels;
};

// What the replay needs, from the sidecar TRACE.yaml.
struct TraceSetup {
  std::string kind;      // ball_roll, ball_wall, robot_straight, robot_spin, robot_hits_ball,
                         // robot_wall; contacts: robot_push, ball_push, ball_into_robot,
                         // robot_arc, spin_kick
  double frame = 0.016;  // s between frames
  std::optional<sim::Pose> robot;       // blue 0's placement
  std::optional<sim::BallState> ball;   // the ball's placement (else parked at rest)
  std::vector<TimedCommand> commands;   // to blue 0
  std::optional<sim::Pose> robot2;      // yellow 0's placement (two-robot traces)
  std::vector<TimedCommand> commands2;  // to yellow 0
};

struct Trace {
  std::string name;  // the file's stem
  std::string path;
  TraceSetup setup;
  bool has_robot = false;   // the CSV has the robot columns
  bool has_robot2 = false;  // ... and robot2_* (yellow 0)
  std::vector<TraceFrame> frames;
};

// Reads TRACE.csv and its sidecar TRACE.yaml. Throws TraceError.
Trace readTrace(const std::string& csv_path);

// Replays the trace's experiment in a World with `physics` (its dt set to the trace's frame, its
// physics step kept as close as whole sub-steps allow) and returns one frame per trace frame.
std::vector<TraceFrame> replayTrace(const Trace& trace, const sim::SimConfig& physics);

struct Figure {
  std::string name;
  std::string unit;
  double firasim = 0.0;
  double ours = 0.0;
  double tolerance = 0.10;  // relative
  double floor = 0.0;       // absolute, in the figure's unit: for figures that may be near 0
  bool ok() const;
};

struct TraceComparison {
  std::string name;
  double rms_ball = 0.0, rms_robot = 0.0;  // m, over the whole trace
  double rms_ball_limit = 0.02, rms_robot_limit = 0.01;
  bool has_robot = false;
  std::vector<Figure> figures;
  bool ok() const;
};

// The figures of a trajectory of the trace's kind (empty names for kinds without figures).
struct NamedValue {
  std::string name, unit;
  double value;
  double floor = 0.0;  // the figure's absolute tolerance (Figure::floor)
};
std::vector<NamedValue> traceFigures(const Trace& trace, const std::vector<TraceFrame>& frames);

TraceComparison compareTrace(const Trace& trace, const sim::SimConfig& physics);

// Least squares over all traces at once (Levenberg-Marquardt, finite-difference Jacobian with
// Eigen): the residuals are each trace's position errors over its RMS limit and each figure's
// error over its tolerance. Returns the fitted configuration.
struct FitReport {
  sim::SimConfig fitted;
  double cost_before = 0.0, cost_after = 0.0;  // sum of squared residuals
  int iterations = 0;
};
FitReport fitPhysics(const std::vector<Trace>& traces, const sim::SimConfig& start,
                     const std::vector<std::string>& free_keys, int max_iterations = 30);

// The fields `vsss calibrate --fit` frees by default.
std::vector<std::string> defaultFreeParameters();

}  // namespace vsss::app
