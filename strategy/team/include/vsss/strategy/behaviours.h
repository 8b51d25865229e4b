#pragma once
// What each role does: a target (and how to arrive there) per robot, turned into wheel speeds by
// univector navigation and the differential-drive controller. All in the team's own frame.
// Behaviours keep the rules: only the keeper enters our goal area, only one robot enters the
// opponent's, and nobody moves outside GAME_ON.
#include <array>
#include <optional>

#include "vsss/sim/team_policy.h"
#include "vsss/strategy/diff_drive.h"
#include "vsss/strategy/roles.h"
#include "vsss/strategy/univector.h"

namespace vsss::strategy {

struct BehaviourParams {
  double keeper_line_x = -0.70;      // m, where the goalkeeper tracks the ball
  double keeper_reach_y = 0.20;      // m, how far it follows the ball sideways
  double keeper_lead = 0.05;         // s the keeper aims ahead of the ball (its own lag)
  double penalty_line_x = -0.71;     // m, the penalty defender's line
  double keeper_contest = 0.15;      // m: an opponent this near the ball: block it, not clear it
  double keeper_ball_margin = 0.03;  // m around our area within which the ball is the keeper's
  // A slow ball this near our area, with no opponent within sweep_contest of it, is the
  // keeper's too: nobody else can get behind it without entering the area.
  double keeper_sweep = 0.055;      // m outside our area: what the keeper reaches from inside it
  double sweep_contest = 0.30;      // m
  double sweep_lane = 0.15;         // m either side of the sweep's path kept clear by field robots
  double sweep_roll_speed = 0.6;    // m/s: a swept ball slower than this still has its lane kept
  double sweep_roll_margin = 0.25;  // m outside our area within which it does
  double area_clearance = 0.05;     // m kept between a field robot's target and an area edge
  double area_guard = 0.14;         // m from an area edge where field robots stop heading in
  // Deceleration the behaviours plan stops with, m/s^2: well inside what the wheels can do
  // (about 6.5 m/s^2 in the legacy world; FIRASim's robots brake at about 7 m/s^2 though they
  // accelerate at only 1.25, docs/SIM.md), to cover the motor's lag.
  double brake = 2.0;
  double area_wait = 0.12;        // m in front of our area where field robots wait while the
                                  // ball is the keeper's
  double assistant_back = 0.30;   // m the assistant stays behind the ball
  double assistant_side = 0.28;   // m it stands off the ball's line, toward the middle
  double fullback_radius = 0.32;  // m from our goal centre, between it and the ball
  // A spinning cube reaches 5.3 cm (half its diagonal) plus the ball's radius.
  double kick_distance = 0.07;       // m between robot and ball centres for a spin kick
  double push_distance = 0.12;       // m: closer than this and lined up, drive through the ball
  double push_alignment = 0.45;      // rad between robot->ball and ball->aim to count as lined up
  double approach_slowdown = 0.25;   // m from the ball where approach speed starts to fall
  double approach_min_speed = 0.35;  // fraction of top speed kept when closest
  // A robot pushing a ball that does not move (pinned against a robot or a wall) backs off.
  // Time constant of goTo's heading filter, in command latencies: a robot whose commands act
  // late (FIRASim: 16 ms) cannot follow a heading that jumps faster than that; one without
  // latency follows the field unfiltered.
  double steer_smoothing = 4.0;
  double stall_time = 0.6;       // s of pushing without moving before backing off
  double backoff_time = 0.35;    // s spent backing off
  double detour_time = 1.5;      // s after that the push aims past the blocker
  double detour_angle = 0.9;     // rad the push is turned away from the blocker
  double ball_lookahead = 0.12;  // s the ball is led by when approaching it
  // A robot with a corner on a wall that is told to turn may be wedged: the wall stops the turn,
  // and the controller does not drive until it has turned. It then drives along its own axis,
  // away from the wall, before turning again.
  double wedge_contact = 0.004;   // m between a corner and a wall that counts as touching
  double wedge_time = 0.05;       // s turning without turning before it counts as wedged
  double wedge_free_time = 0.20;  // s spent driving off the wall
  // Reaching the ball. Within wall_zone of a wall (or a corner) the univector spirals would
  // lead outside the field, so the robot goes straight to a point behind the ball instead (on
  // its own side of the ball first when it is in front), then drives through it.
  double wall_zone = 0.12;   // m between the ball's centre and the nearest wall
  double behind_gap = 0.09;  // m behind the ball's centre where the straight approach lines up
  double side_gap = 0.11;    // m beside the ball where it passes a ball it is in front of
  double line_up = 0.03;     // m sideways off the push line that still counts as lined up
  // A chaser that gets no nearer a still ball within its reach for reach_patience approaches it
  // straight (as by a wall) for reach_direct_time.
  double reach_patience = 1.0;     // s
  double reach_progress = 0.03;    // m nearer that counts as progress
  double reach_radius = 0.6;       // m: a ball this near is within reach
  double reach_direct_time = 2.0;  // s
  // Un-jamming: a field robot told to drive that touches a wall or a robot and has not moved
  // for jam_time backs off (the other way) for jam_backoff_time.
  double jam_time = 0.8;           // s
  double jam_backoff_time = 0.35;  // s
  double jam_contact = 0.012;      // m of a wall, or between two robots' bodies, that is touching
  // Robots not sent to the ball keep this far from a slow ball, so they do not block it.
  double ball_clearance = 0.18;  // m between their target and the ball's centre
  // The keeper: a shot heading within keeper_shot_margin of the goal mouth, faster than
  // keeper_shot_speed, is met where it will cross the keeper's line (its velocity extrapolated,
  // banked off the side walls), not on the bisector of where the ball is now.
  double keeper_shot_speed = 0.25;   // m/s toward our goal line
  double keeper_shot_margin = 0.06;  // m outside the posts
  double keeper_shot_horizon = 1.5;  // s: slower shots are tracked on the bisector
  // The striker aims at the middle of the wider gap between their keeper and a post, this far
  // in from the post at least, once the ball is within aim_range of their goal line.
  double aim_post_margin = 0.05;  // m
  double aim_range = 0.55;        // m
  UnivectorParams univector;
  DriveGains drive;
};

struct RobotAction {
  sim::WheelCommand wheels;
  std::optional<sim::Vec2> target;  // where the robot is heading, for overlays
};

class Behaviours {
 public:
  explicit Behaviours(const BehaviourParams& p = {});

  // Wheel speeds for the team given its roles. Zero outside GAME_ON.
  sim::TeamCommands act(const sim::Observation& obs, const RoleAssignment& roles);
  // Where each robot was heading at the last act(), for overlays.
  const std::array<std::optional<sim::Vec2>, sim::kRobotsPerTeam>& targets() const {
    return targets_;
  }
  const BehaviourParams& params() const { return p_; }

 private:
  struct Context;
  RobotAction goalkeeper(const Context& c, double line_x);
  // Where a shot heading for our goal will cross the keeper's line (y, m), or nullopt.
  std::optional<double> shotCrossing(const Context& c, double line_x) const;
  RobotAction striker(const Context& c, bool may_enter_their_area);
  // Gets behind the ball and pushes it toward `aim`: drives straight through when lined up,
  // follows the univector field otherwise, slowing near the ball to follow its tight spirals.
  RobotAction pushBallTo(const Context& c, sim::Vec2 aim, bool may_enter_their_area);
  RobotAction assistant(const Context& c);
  RobotAction fullback(const Context& c);
  RobotAction wingback(const Context& c);
  RobotAction penaltyKicker(const Context& c);
  // Straight to a point behind the ball (passing beside it first when in front), then through
  // it toward `aim`: the approach by walls and in corners, where the spirals would leave the
  // field, and for a chaser that the spirals did not bring nearer a still ball.
  RobotAction straightApproach(const Context& c, sim::Vec2 aim, bool may_enter_their_area);
  // Whether the chaser has stopped getting nearer a still ball in its reach (then approaches
  // straight for a while).
  bool reachStalled(const Context& c);
  // `wanted`, or, for a field robot pushing a wall or a robot without moving, a drive back.
  RobotAction unjam(const Context& c, const RobotAction& wanted);
  // Where the striker aims: the middle of the wider gap beside their keeper.
  sim::Vec2 openSide(const Context& c) const;
  // `p` moved out to ball_clearance from a slow ball, for robots not sent to it.
  sim::Vec2 clearOfBall(const Context& c, sim::Vec2 p) const;

  // Drives to `target`, arriving along `approach` when given, around the other robots and,
  // unless the robot keeps goal, around our goal area (and theirs unless it may enter).
  RobotAction goTo(const Context& c, sim::Vec2 target, std::optional<double> approach, double speed,
                   bool avoid = true, bool may_enter_their_area = false);
  // Backing off a ball that neither it nor the robot has moved for a while (pinned against a
  // robot or a wall); nullopt while the robot is free.
  std::optional<RobotAction> unstick(const Context& c, bool may_enter_their_area);
  // A spin that sweeps the ball toward `direction` when it lies beside the robot.
  std::optional<RobotAction> spinKick(const Context& c, sim::Vec2 direction);
  // `wanted`, or, while the robot is wedged against a wall, a straight drive off it.
  RobotAction unwedge(const Context& c, const RobotAction& wanted);
  sim::Vec2 keepOutOfOwnArea(sim::Vec2 p, const sim::FieldModel& f) const;
  // A slow, uncontested ball just outside our area that the keeper comes out to sweep away.
  bool keeperSweeps(const Context& c) const;
  // `p`, moved sideways out of the lane along which the keeper sweeps the ball, if it sweeps.
  sim::Vec2 clearOfSweep(const Context& c, sim::Vec2 p) const;
  sim::Vec2 keepOutOfTheirArea(sim::Vec2 p, const sim::FieldModel& f) const;

  struct Stall {
    double since = -1.0;          // s when the robot started pushing without moving, or -1
    double backoff_until = -1.0;  // s
    // After backing off, the next push goes past whatever pinned the ball, to this side of it.
    double detour_until = -1.0;  // s
    double detour_side = 1.0;    // +1: turn the push counter-clockwise, -1 clockwise
  };

  BehaviourParams p_;
  std::array<DiffDriveController, sim::kRobotsPerTeam> drive_;
  std::array<Stall, sim::kRobotsPerTeam> stall_;
  // The side (+1 counter-clockwise, -1 clockwise, 0 none) a robot passes an obstacle that lies
  // right across its path: there the avoidance heading points back against the goal heading and
  // its sign flips from tick to tick, so the side is chosen once and kept.
  std::array<double, sim::kRobotsPerTeam> pass_side_{};
  // goTo's heading, smoothed: near the ball and between robots the field's heading can jump
  // from tick to tick, and a 2.4 kg robot that turns after each jump never drives.
  struct Steer {
    sim::Vec2 direction;  // unit vector, or zero when unset
    double time = -1.0;   // s of the last update
  };
  std::array<Steer, sim::kRobotsPerTeam> steer_{};
  struct Wedge {
    double since = -1.0;       // s when the robot began turning without turning, or -1
    double free_until = -1.0;  // s
    double direction = 1.0;    // +1 drive forwards off the wall, -1 backwards
  };
  std::array<Wedge, sim::kRobotsPerTeam> wedge_;
  struct Reach {
    double best = 1e9;           // m, the nearest the robot got to the still ball
    double best_at = -1.0;       // s when it got there
    double last = -1.0;          // s of the last check (stale after a pause)
    double direct_until = -1.0;  // s
  };
  std::array<Reach, sim::kRobotsPerTeam> reach_;
  struct Jam {
    double since = -1.0;          // s when the robot began pushing without moving, or -1
    double backoff_until = -1.0;  // s
    double direction = -1.0;      // wheel speed sign of the backing off
  };
  std::array<Jam, sim::kRobotsPerTeam> jam_;
  std::array<std::optional<sim::Vec2>, sim::kRobotsPerTeam> targets_;
};

}  // namespace vsss::strategy
