#include "vsss/strategy/diff_drive.h"

#include <algorithm>
#include <cmath>

namespace vsss::strategy {

using sim::kPi;
using sim::wrapAngle;

sim::WheelCommand DiffDriveController::wheels(double v, double omega, const sim::RobotModel& m) {
  double left = (v - omega * m.wheel_track / 2) / m.wheel_radius;
  double right = (v + omega * m.wheel_track / 2) / m.wheel_radius;
  const double biggest = std::max(std::abs(left), std::abs(right));
  if (biggest > m.max_wheel_speed) {
    // Keep the turn, give up forward speed first: heading errors cost more than slowness.
    const double turn = omega * m.wheel_track / 2 / m.wheel_radius;
    const double room = std::max(0.0, m.max_wheel_speed - std::abs(turn));
    const double forward = std::clamp(v / m.wheel_radius, -room, room);
    left = std::clamp(forward - turn, -m.max_wheel_speed, m.max_wheel_speed);
    right = std::clamp(forward + turn, -m.max_wheel_speed, m.max_wheel_speed);
  }
  return {left, right};
}

namespace {

// The body's angular acceleration at full wheel torque, rad/s^2: both wheels push opposite ways
// at motor_torque / wheel_radius each, against the cube's inertia m s^2 / 6 and the wheels'
// own inertia seen at the body (FIRASim's 2.4 kg robot: about 150 rad/s^2).
double turnAcceleration(const sim::RobotModel& m) {
  const double arm = m.wheel_track / 2;
  const double torque = 2 * (m.motor_torque / m.wheel_radius) * arm;
  const double wheels = 2 * m.wheel_inertia * (arm / m.wheel_radius) * (arm / m.wheel_radius);
  return torque / (m.mass * m.size * m.size / 6 + wheels);
}

// A turn rate the robot can still brake from within |error| rad, using half its turn
// acceleration (the rest is margin for driving and for the floor).
double brakeableTurn(double omega, double error, const sim::RobotModel& m) {
  const double cap = std::sqrt(2 * turnAcceleration(m) * std::abs(error));
  return std::clamp(omega, -cap, cap);
}

}  // namespace

sim::WheelCommand DiffDriveController::followHeading(const sim::RobotState& r, double heading,
                                                     double speed, const sim::RobotModel& m) {
  // A command acts command_latency later: steer from where the heading will be by then.
  const double ahead = r.pose.heading + r.angular_velocity * m.command_latency;
  const double error_forward = wrapAngle(heading - ahead);
  const double flip = kPi / 2 + gains_.reverse_hysteresis;
  if (forward_ && std::abs(error_forward) > flip) forward_ = false;
  if (!forward_ && std::abs(wrapAngle(error_forward - kPi)) > flip) forward_ = true;
  const double error = forward_ ? error_forward : wrapAngle(error_forward - kPi);
  const double top = m.max_wheel_speed * m.wheel_radius;
  // Slow down while turning: full speed within ~20 degrees, nothing beyond 90.
  const double v =
      std::clamp(speed, 0.0, top) * std::max(0.0, std::cos(error)) * (forward_ ? 1.0 : -1.0);
  const double omega = brakeableTurn(
      std::clamp(gains_.turn_gain * error, -gains_.max_turn_rate, gains_.max_turn_rate), error, m);
  return wheels(v, omega, m);
}

sim::WheelCommand DiffDriveController::face(const sim::RobotState& r, double heading,
                                            const sim::RobotModel& m) {
  const double ahead = r.pose.heading + r.angular_velocity * m.command_latency;
  double error = wrapAngle(heading - ahead);
  if (std::abs(error) > kPi / 2) error = wrapAngle(error - kPi);  // either end will do
  const double omega = brakeableTurn(
      std::clamp(gains_.turn_gain * error, -gains_.max_turn_rate, gains_.max_turn_rate), error, m);
  return wheels(0.0, omega, m);
}

}  // namespace vsss::strategy
