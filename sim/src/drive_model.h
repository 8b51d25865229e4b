#pragma once
// The differential-drive model: torque-limited wheel servos, wheel inertia, caster drag and
// traction-limited wheel forces. Pure functions in SI units; world.cpp applies their results to
// Box2D bodies.
#include "vsss/sim/geometry.h"
#include "vsss/sim/sim_config.h"

namespace vsss::sim::detail {

// The command a motor acts on: clamped to its free-running speed if it has one.
double motorTarget(double command, const RobotModel& m);

struct RobotDynamics {
  double mass;     // kg
  double inertia;  // kg m^2, about the vertical axis through the centre
};

struct DriveImpulses {
  Vec2 left;    // N s, world frame, applied at the left wheel's contact point
  Vec2 right;   // N s, at the right wheel's contact point
  Vec2 centre;  // N s, at the centre (the casters' drag)
};

// The floor impulses over a step of length h. Each wheel servo pushes towards its commanded rim
// speed (forward speed from the mean, turn rate from the difference) with at most
// motor_torque / r, part of it spent spinning the wheels up; the casters drag against the
// forward speed; the wheels stop sideways slip. Each wheel's impulse is limited by its traction.
// `forward` is the robot's heading as a unit vector.
DriveImpulses driveImpulses(Vec2 forward, Vec2 velocity, double angular_velocity,
                            double target_left, double target_right, const RobotModel& m,
                            const RobotDynamics& d, double gravity, double h);

}  // namespace vsss::sim::detail
