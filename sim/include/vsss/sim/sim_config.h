#pragma once
// Every physical parameter of the world, with its default, unit and source. Constant during a
// match (the MuJoCo mjModel idea): change it before constructing a World. The defaults are the
// `firasim` profile: FIRASim (VSSSLeague/FIRASim 8955749, the world of the paper's games),
// calibrated against its traces in tests/data/firasim. "fit" marks a value that `vsss calibrate
// --fit` determined from those traces; physics_profiles.h has the other profiles and
// docs/SIM.md explains the models.
#include <string>

namespace vsss::sim {

struct RobotModel {
  double size = 0.075;  // m, side of the cube (VSSS maximum; FIRASim 0.075), > 0
  // FIRASim: body 2.0 kg (its BodyMass default; Parsian.ini's key is misspelt) + 2 wheels of
  // 0.2 kg + 2 casters of 0.001 kg.
  double mass = 2.4;            // kg, > 0
  double wheel_radius = 0.020;  // m (FIRASim), > 0
  // Between the wheels' contact points. FIRASim's wheel centres are 0.080 m apart; its turn rate
  // (26.6 rad/s at +-50 rad/s) implies 0.076 m (fit).
  double wheel_track = 0.0760;  // m, > 0 (FIRASim's wheels stand out of the cube)
  // The fastest wheel speed a team's controller commands (strategy scales its speeds to it).
  // FIRASim accepts any command; 50 rad/s (1.0 m/s at the rim) is the command of the traces.
  double max_wheel_speed = 50.0;  // rad/s, > 0
  // The motor's own speed limit: commands beyond it are clamped. 0 = none (FIRASim's ODE motor
  // drives the wheel to any commanded speed with at most motor_torque).
  double motor_free_speed = 0.0;  // rad/s, >= 0
  // Each wheel is a velocity servo: it pushes the robot towards the commanded rim speed with at
  // most motor_torque / wheel_radius (FIRASim WheelMotorMaximumApplyingTorque 0.11 N m).
  double motor_torque = 0.11;  // N m per wheel, > 0
  // Spinning the wheels up takes torque too: each adds wheel_inertia / r^2 to the mass it drives
  // (fit; FIRASim's wheel, a 0.2 kg solid cylinder of radius 0.02 m, has 0.5 m r^2 = 4e-5).
  double wheel_inertia = 5.5e-5;  // kg m^2, >= 0
  // FIRASim's two casters (front and back) roll only sideways: driving forward they slide, a
  // Coulomb force caster_friction * m g against the forward speed (fit: FIRASim accelerates at
  // 1.26 m/s^2 with 11 N of wheel force and brakes at about 7 m/s^2). 0 for a robot on skids.
  double caster_friction = 0.325;  // dimensionless, >= 0
  // Tyre-floor friction: each wheel pushes at most traction * (m g / 2) along the floor, forward
  // or sideways; beyond it the wheel slips (FIRASim WheelTangentFriction 0.8).
  double traction_coefficient = 0.8;  // dimensionless, > 0
  // A command moves the robot this much later (FIRASim: one 16 ms vision frame, measured).
  // Rounded to whole control ticks.
  double command_latency = 0.016;  // s, >= 0
};

struct BallModel {
  double radius = 0.0215;  // m (FIRASim), > 0
  double mass = 0.043;     // kg (FIRASim), > 0
  // The ball is a spinning solid sphere. It slides while its surface speed differs from its
  // speed over the floor; sliding friction brings both to rolling at 5/7 of the speed of a ball
  // struck without spin (FIRASim ball-floor friction 1).
  double floor_friction = 1.0;  // dimensionless, >= 0
  // Once rolling it loses a constant deceleration plus a linear drag: dv/dt = -(a + c v).
  // FIRASim: a constant 0.0756 m/s^2 (measured; its extra force 0.06 * 0.043 * 9.8 * 0.09 N on
  // a rolling sphere), no drag.
  double rolling_deceleration = 0.0756;  // m/s^2, >= 0
  double linear_drag = 0.0;              // 1/s, >= 0
  double stop_speed = 0.01;              // m/s, a rolling ball slower than this stops (FIRASim)
  // A ball placed with a velocity (a referee placement, a scenario kick) starts without spin and
  // this high above the floor: it flies, lands and then rolls (FIRASim places it at 1.2 radii).
  double placement_drop = 0.0043;  // m, >= 0
  double floor_restitution = 0.5;  // the landing's bounce (FIRASim BallBounce), [0, 1]
  // At a wall the ball's spin meets the wall's friction (FIRASim ball-wall friction 1): the
  // tangential speed loses up to 2/7 (the ball sticks, spinning about the vertical), and its
  // rolling spin keeps these fractions (fit), so that rolling again on the floor it leaves at a
  // flatter angle (FIRASim: 21 deg from the wall at 45 deg in).
  double wall_friction = 1.0;            // dimensionless, >= 0
  double wall_spin_kept_normal = 0.248;  // of the spin towards the wall, [-1, 1]
  double wall_spin_kept_along = 0.863;   // of the spin along the wall, [-1, 1]
};

// Coefficient of restitution per pair of materials (Box2D would otherwise mix max(a, b)).
struct Restitution {
  double ball_wall = 0.5;  // FIRASim BallBounce
  // FIRASim has none, but its soft contacts give a ball hit at 1.0 m/s a peak of 1.05 m/s and
  // a robot driven into a wall at 1.0 m/s a rebound of 0.08 m/s after the motors' pull (fit).
  double ball_robot = 0.150;
  double robot_wall = 0.139;
  double robot_robot = 0.0;  // FIRASim: none
};

// Coulomb friction per pair of materials (ball-wall is BallModel::wall_friction).
struct Friction {
  double ball_robot = 0.5;   // FIRASim
  double robot_wall = 0.5;   // FIRASim
  double robot_robot = 0.5;  // FIRASim
};

struct SimConfig {
  // The profile these values came from ("firasim", "real-robot", or the YAML file that
  // overrode one); recordings and reports carry it with configHash().
  std::string profile = "firasim";
  double dt = 1.0 / 60.0;       // s, one control tick (the 60 Hz vision/referee loop), > 0
  int substeps = 2;             // physics steps per control tick (120 Hz), >= 1
  int velocity_iterations = 8;  // Box2D solver iterations per physics step, >= 1
  int position_iterations = 3;  // >= 1
  // Which team's robots Box2D creates, and so solves, first (docs/SIM.md#solver-order): 0
  // alternates it at every placement of all robots (each restart), 1 keeps blue first, 2 keeps
  // yellow first (the last two only to measure the order's bias).
  int body_order = 0;     // 0, 1 or 2
  double gravity = 9.81;  // m/s^2, for traction, friction and rolling resistance
  RobotModel robot;
  BallModel ball;
  Restitution restitution;
  Friction friction;
};

}  // namespace vsss::sim
