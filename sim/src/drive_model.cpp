#include "drive_model.h"

#include <algorithm>
#include <cmath>

namespace vsss::sim::detail {

double motorTarget(double command, const RobotModel& m) {
  if (m.motor_free_speed <= 0.0) return command;
  return std::clamp(command, -m.motor_free_speed, m.motor_free_speed);
}

namespace {

// Scales v down to length `limit` if it is longer.
Vec2 limitLength(Vec2 v, double limit) {
  const double n = norm(v);
  return n > limit ? v * (limit / n) : v;
}

}  // namespace

DriveImpulses driveImpulses(Vec2 forward, Vec2 velocity, double angular_velocity,
                            double target_left, double target_right, const RobotModel& m,
                            const RobotDynamics& d, double gravity, double h) {
  const Vec2 leftward{-forward.y, forward.x};
  const double half_track = m.wheel_track / 2;
  const double v_forward = dot(velocity, forward);

  // A wheel's torque also spins the wheel up: with k = I_w / r^2 a forward impulse P of both
  // wheels changes the forward speed by P / (m + 2k), a turning one the turn rate by
  // P * half_track / (I + 2k half_track^2).
  const double k = m.wheel_inertia / (m.wheel_radius * m.wheel_radius);
  const double mass_eff = d.mass + 2 * k;
  const double inertia_eff = d.inertia + 2 * k * half_track * half_track;

  const double want_forward = m.wheel_radius * (target_left + target_right) / 2;
  const double want_turn = m.wheel_radius * (target_right - target_left) / m.wheel_track;
  // The casters' Coulomb drag: at most drag_limit against the forward speed the servos leave,
  // sticking at rest. The servos' impulses would reach the commanded speeds in this step,
  // pushing through the drag when the command is to move.
  const double drag_limit = m.caster_friction * d.mass * gravity * h;
  const double sign = want_forward > 0.0 ? 1.0 : (want_forward < 0.0 ? -1.0 : 0.0);
  const double p_forward = mass_eff * (want_forward - v_forward) + sign * drag_limit;
  const double p_turn = inertia_eff * (want_turn - angular_velocity) / half_track;
  const double p_limit = m.motor_torque / m.wheel_radius * h;
  const double p_right = std::clamp((p_forward + p_turn) / 2, -p_limit, p_limit);
  const double p_left = std::clamp((p_forward - p_turn) / 2, -p_limit, p_limit);
  const double v_driven = v_forward + (p_right + p_left) / mass_eff;
  const double j_caster = -std::clamp(mass_eff * v_driven, -drag_limit, drag_limit);

  // What reaches the body: the speed changes times the body's own mass and inertia.
  const double dv_forward = (p_right + p_left + j_caster) / mass_eff;
  const double d_turn = (p_right - p_left) * half_track / inertia_eff;
  const double body_caster = j_caster * d.mass / mass_eff;
  const double body_forward = d.mass * dv_forward - body_caster;  // the wheels' share
  const double body_turn = d.inertia * d_turn / half_track;
  const double j_side = d.mass * (0.0 - dot(velocity, leftward));

  const double limit = m.traction_coefficient * d.mass * gravity / 2 * h;
  const Vec2 left = limitLength({(body_forward - body_turn) / 2, j_side / 2}, limit);
  const Vec2 right = limitLength({(body_forward + body_turn) / 2, j_side / 2}, limit);
  return {forward * left.x + leftward * left.y, forward * right.x + leftward * right.y,
          forward * body_caster};
}

}  // namespace vsss::sim::detail
