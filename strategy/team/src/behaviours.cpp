#include "vsss/strategy/behaviours.h"

#include <algorithm>
#include <cmath>

namespace vsss::strategy {

using sim::Vec2;

struct Behaviours::Context {
  const sim::Observation& obs;
  const RoleAssignment& roles;
  int id;
  const sim::RobotState& me;
  const sim::FieldModel& field;
  const sim::RobotModel& robot;
  Vec2 ball;         // where the ball will be shortly (m)
  Vec2 their_goal;   // centre of the opponent's goal line
  double top_speed;  // m/s
};

Behaviours::Behaviours(const BehaviourParams& p)
    : p_(p),
      drive_{DiffDriveController(p.drive), DiffDriveController(p.drive),
             DiffDriveController(p.drive)} {}

namespace {

bool inArea(const sim::FieldModel& f, sim::Side side, Vec2 p, double margin) {
  const double x = sim::sign(side) * p.x;
  return x > f.halfLength() - f.goal_area_depth - margin &&
         std::abs(p.y) < f.goal_area_width / 2 + margin;
}

// Bends `heading` so a robot at p does not drive into `side`'s goal area: near its edge the
// inward part of the heading is removed; inside, the robot heads straight out.
double guardArea(const sim::FieldModel& f, sim::Side side, Vec2 p, double heading, double margin) {
  const double s = sim::sign(side);
  const double front = f.halfLength() - f.goal_area_depth;  // |x| of the area's front edge
  const double half_w = f.goal_area_width / 2;
  const double depth_x = s * p.x - front;         // > 0: past the front edge
  const double depth_y = half_w - std::abs(p.y);  // > 0: between the side edges
  if (depth_x > -margin && depth_y > -margin) {
    // The nearer edge decides the way out.
    const Vec2 out = depth_x < depth_y ? Vec2{-s, 0.0} : Vec2{0.0, p.y >= 0 ? 1.0 : -1.0};
    if (depth_x > 0 && depth_y > 0) return sim::angleOf(out);
    Vec2 h = sim::unitFromAngle(heading);
    const double inward = -sim::dot(h, out);
    if (inward > 0) h += out * inward;
    return sim::norm(h) < 1e-6 ? sim::angleOf(Vec2{-out.y, out.x}) : sim::angleOf(h);
  }
  return heading;
}

bool isKeeper(Role r) {
  return r == Role::Goalkeeper || r == Role::PenaltyDefender;
}

// Distance from p to `side`'s goal area (0 inside), m.
double areaGap(const sim::FieldModel& f, sim::Side side, Vec2 p) {
  const double dx = std::max(0.0, (f.halfLength() - f.goal_area_depth) - sim::sign(side) * p.x);
  const double dy = std::max(0.0, std::abs(p.y) - f.goal_area_width / 2);
  return std::hypot(dx, dy);
}

// The speed from which a robot heading along `direction` (a unit vector) toward `side`'s area
// still stops short of it, braking at `brake` (m/s^2), m/s. No limit when it heads away or is
// already inside (it must be free to leave).
double areaSpeedLimit(const sim::FieldModel& f, sim::Side side, Vec2 p, Vec2 direction,
                      double brake) {
  const double gap = areaGap(f, side, p);
  if (gap <= 0.0) return 1e9;
  const Vec2 nearest{
      sim::sign(side) * std::max(sim::sign(side) * p.x, f.halfLength() - f.goal_area_depth),
      std::clamp(p.y, -f.goal_area_width / 2, f.goal_area_width / 2)};
  if (sim::dot(direction, nearest - p) <= 0.0) return 1e9;
  return std::sqrt(2.0 * brake * std::max(0.0, gap - 0.02)) + 0.05;
}

// The smallest gap between the robot's corners and the field's walls (goal pockets included), m,
// with the robot moved `shift` along its heading.
double wallGap(const sim::FieldModel& f, const sim::Pose& pose, double half, double shift) {
  const Vec2 axis = sim::unitFromAngle(pose.heading);
  const Vec2 side{-axis.y, axis.x};
  const Vec2 centre = pose.position + axis * shift;
  double gap = 1e9;
  for (double a : {-1.0, 1.0}) {
    for (double b : {-1.0, 1.0}) {
      gap = std::min(gap, f.signedDistanceInside(centre + axis * (a * half) + side * (b * half)));
    }
  }
  return gap;
}

// wallGap when it may be at most `enough`; otherwise possibly only a lower bound above `enough`,
// found from the centre alone (most calls: the robot is nowhere near a wall). The field holds the
// octagon of its walls and corner triangles, no corner is farther than half * sqrt(2) from the
// centre, and the 1e-9 m keeps the bound clear of rounding: comparisons with `enough` come out
// as with the exact gap.
double wallGapUpTo(const sim::FieldModel& f, const sim::Pose& pose, double half, double enough) {
  const double ax = std::abs(pose.position.x), ay = std::abs(pose.position.y);
  const double hx = f.halfLength(), hy = f.halfWidth();
  const double inside =
      std::min({hx - ax, hy - ay, (hx + hy - f.corner_leg - ax - ay) / std::sqrt(2.0)});
  const double bound = inside - half * std::sqrt(2.0);
  if (bound > enough + 1e-9) return bound;
  return wallGap(f, pose, half, 0.0);
}

// `p`, or the nearest point toward the field's centre where a robot's centre keeps `margin`
// from every wall (the field is convex, so the way to the centre stays inside it).
Vec2 insideField(const sim::FieldModel& f, Vec2 p, double margin) {
  Vec2 q{std::clamp(p.x, -(f.halfLength() - margin), f.halfLength() - margin),
         std::clamp(p.y, -(f.halfWidth() - margin), f.halfWidth() - margin)};
  for (int i = 0; i < 40 && !f.contains(q, margin); ++i) q = q * 0.98;
  return q;
}

// Radius of a golf ball (rulebook), m: the ball model is not part of the observation.
constexpr double kBallRadius = 0.02135;

}  // namespace

Vec2 Behaviours::keepOutOfOwnArea(Vec2 p, const sim::FieldModel& f) const {
  if (!inArea(f, sim::Side::Left, p, p_.area_clearance)) return p;
  return {-(f.halfLength() - f.goal_area_depth - p_.area_clearance), p.y};
}

Vec2 Behaviours::keepOutOfTheirArea(Vec2 p, const sim::FieldModel& f) const {
  if (!inArea(f, sim::Side::Right, p, p_.area_clearance)) return p;
  return {f.halfLength() - f.goal_area_depth - p_.area_clearance, p.y};
}

bool Behaviours::keeperSweeps(const Context& c) const {
  const auto& ball = c.obs.ball;
  if (sim::norm(ball.velocity) >= 0.3) return false;
  if (inArea(c.field, sim::Side::Left, ball.position, p_.keeper_ball_margin)) return false;
  if (!inArea(c.field, sim::Side::Left, ball.position, p_.keeper_sweep)) return false;
  for (const auto& r : c.obs.opponents) {
    if (sim::distance(r.pose.position, ball.position) < p_.sweep_contest) return false;
  }
  return true;
}

Vec2 Behaviours::clearOfSweep(const Context& c, Vec2 p) const {
  const Vec2 ball = c.obs.ball.position;
  const Vec2 goal = c.field.goalCentre(sim::Side::Left);
  Vec2 out = (ball - goal) / std::max(1e-6, sim::distance(ball, goal));
  if (!keeperSweeps(c)) {
    // Just swept: a slow ball rolling away from our area keeps its lane clear too (the heavy
    // firasim robots push it only softly, and a robot waiting in front sends it back).
    const Vec2 v = c.obs.ball.velocity;
    const double speed = sim::norm(v);
    if (speed > p_.sweep_roll_speed || sim::dot(v, out) < 0.03 ||
        !inArea(c.field, sim::Side::Left, ball, p_.sweep_roll_margin)) {
      return p;
    }
    for (const auto& r : c.obs.opponents) {
      if (sim::distance(r.pose.position, ball) < p_.sweep_contest) return p;
    }
    out = v / speed;
  }
  const Vec2 across{-out.y, out.x};
  const double ahead = sim::dot(p - ball, out), aside = sim::dot(p - ball, across);
  if (ahead < -0.05 || std::abs(aside) >= p_.sweep_lane) return p;
  // Step aside toward the middle of the field when in doubt.
  const double side = std::abs(aside) > 0.02 ? (aside > 0 ? 1.0 : -1.0)
                                             : (sim::dot(across, -ball) >= 0 ? 1.0 : -1.0);
  return ball + out * std::max(ahead, 0.05) + across * (side * p_.sweep_lane);
}

RobotAction Behaviours::goTo(const Context& c, Vec2 target, std::optional<double> approach,
                             double speed, bool avoid, bool may_enter_their_area) {
  const Vec2 here = c.me.pose.position;
  const double gap = sim::distance(here, target);
  RobotAction a{{}, target};
  if (gap < 0.01 && !approach) return a;
  double heading =
      approach ? moveToGoal(here, target, *approach, p_.univector) : sim::angleOf(target - here);
  if (avoid) {
    std::array<Obstacle, 2 * sim::kRobotsPerTeam - 1> obstacles;
    std::size_t n = 0;
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      if (i != c.id) obstacles[n++] = {c.obs.own[i].pose.position, c.obs.own[i].velocity};
      obstacles[n++] = {c.obs.opponents[i].pose.position, c.obs.opponents[i].velocity};
    }
    const double goal_heading = heading;
    heading = avoidObstacles(here, c.me.velocity, heading, obstacles, p_.univector);
    // Never turn more than 90 degrees from the goal heading to avoid: go round the obstacle,
    // on one side, instead of oscillating between the goal and away from it.
    const double bend = sim::wrapAngle(heading - goal_heading);
    double& side = pass_side_[c.id];
    if (std::abs(bend) < sim::kPi / 3) side = 0.0;
    if (std::abs(bend) > sim::kPi / 2) {
      if (side == 0.0) side = bend > 0 ? 1.0 : -1.0;
      heading = sim::wrapAngle(goal_heading + side * sim::kPi / 2);
    }
  }
  // The heading's unit vector, recomputed only when the heading changes.
  Vec2 direction = sim::unitFromAngle(heading);
  auto turnTo = [&](double h) {
    if (h == heading) return;
    heading = h;
    direction = sim::unitFromAngle(h);
  };
  if (!isKeeper(c.roles[c.id])) {
    turnTo(guardArea(c.field, sim::Side::Left, here, heading, p_.area_guard));
    speed = std::min(speed, areaSpeedLimit(c.field, sim::Side::Left, here, direction, p_.brake));
    if (!may_enter_their_area) {
      turnTo(guardArea(c.field, sim::Side::Right, here, heading, p_.area_guard));
      speed = std::min(speed, areaSpeedLimit(c.field, sim::Side::Right, here, direction, p_.brake));
    }
  }
  Steer& steer = steer_[c.id];
  const double smoothing = p_.steer_smoothing * c.robot.command_latency;  // s
  if (smoothing > 0 && steer.time >= 0 && c.obs.time - steer.time < 0.1 &&
      sim::norm(steer.direction) > 0) {
    const double keep = std::exp(-(c.obs.time - steer.time) / smoothing);
    const Vec2 mixed = steer.direction * keep + direction * (1 - keep);
    if (sim::norm(mixed) > 1e-3) turnTo(sim::angleOf(mixed));
  }
  steer.direction = direction;
  steer.time = c.obs.time;
  const double arrive = approach ? 1.0 : std::min(1.0, gap / p_.drive.arrive_radius);
  a.wheels = drive_[c.id].followHeading(c.me, heading, speed * arrive, c.robot);
  return a;
}

std::optional<RobotAction> Behaviours::spinKick(const Context& c, Vec2 direction) {
  const Vec2 to_ball = c.obs.ball.position - c.me.pose.position;
  if (sim::norm(to_ball) > p_.kick_distance) return std::nullopt;
  // Only when the ball is beside the robot: straight ahead (or behind) the robot just pushes.
  const Vec2 local = sim::rotate(to_ball, -c.me.pose.heading);
  if (std::abs(local.y) < 0.6 * std::abs(local.x)) return std::nullopt;
  // Spinning counter-clockwise moves the robot's surface at the ball along (-y, x).
  const Vec2 sweep_ccw = sim::rotate({-local.y, local.x}, c.me.pose.heading);
  const double along = sim::dot(sweep_ccw, direction) / sim::norm(sweep_ccw);
  if (std::abs(along) < 0.3) return std::nullopt;
  const double spin = c.robot.max_wheel_speed * (along > 0 ? 1.0 : -1.0);
  return RobotAction{{-spin, spin}, c.obs.ball.position};
}

std::optional<double> Behaviours::shotCrossing(const Context& c, double line_x) const {
  const auto& ball = c.obs.ball;
  const Vec2 v = ball.velocity;
  if (v.x > -p_.keeper_shot_speed || ball.position.x <= line_x) return std::nullopt;
  // Where the ball's straight path, banked off the side walls, is at x.
  const double wall = c.field.halfWidth() - kBallRadius;
  const auto at = [&](double x) {
    double y = ball.position.y + v.y * (x - ball.position.x) / v.x;
    for (int i = 0; i < 3; ++i) {
      if (y > wall) y = 2 * wall - y;
      if (y < -wall) y = -2 * wall - y;
    }
    return y;
  };
  if ((line_x - ball.position.x) / v.x > p_.keeper_shot_horizon) return std::nullopt;
  const double goal_x = c.field.goalCentre(sim::Side::Left).x;
  if (std::abs(at(goal_x)) > c.field.goal_width / 2 + p_.keeper_shot_margin) return std::nullopt;
  return at(line_x);
}

RobotAction Behaviours::goalkeeper(const Context& c, double line_x) {
  const auto& ball = c.obs.ball;
  const Vec2 goal = c.field.goalCentre(sim::Side::Left);
  const bool sweep = keeperSweeps(c);
  if (sweep || inArea(c.field, sim::Side::Left, ball.position, p_.keeper_ball_margin)) {
    // The ball is in (or at the edge of) our area, where the field robots leave it to the
    // keeper: clear it when it is within reach. A slow ball just outside it that no opponent
    // contests is the keeper's too (sweep): nobody else can get behind it.
    const Vec2 away = ball.position - goal;
    if (auto kick = spinKick(c, away)) return *kick;
    // A slow ball left in the area is called stuck after 5 s: push it out, or, with an
    // attacker on it, block it.
    bool contested = false;
    for (const auto& r : c.obs.opponents) {
      contested = contested || sim::distance(r.pose.position, ball.position) < p_.keeper_contest;
    }
    if (sim::norm(ball.velocity) < 0.3) {
      const Vec2 out = away / std::max(1e-6, sim::norm(away));
      // Within the robot's reach: beside a wall the goal side of the ball can be behind it.
      const double reach_x = c.field.halfLength() - c.robot.size / 2 - 0.003;
      const double reach_y = c.field.width / 2 - c.robot.size / 2 - 0.003;
      const auto reachable = [&](Vec2 p) {
        return Vec2{std::clamp(p.x, -reach_x, reach_x), std::clamp(p.y, -reach_y, reach_y)};
      };
      const Vec2 goal_side = reachable(ball.position - out * 0.07);
      // An attacker is on it: block from the goal side. Being near the ball also turns the
      // referee's stuck-ball call from a penalty against us into a goal kick for us.
      if (contested) return goTo(c, goal_side, std::nullopt, c.top_speed, false, false);
      if (auto back = unstick(c, false)) return *back;
      // From the goal side of the ball, drive through it; from elsewhere, get there first.
      const bool ready = sim::dot(c.me.pose.position - ball.position, out) < -0.03;
      Vec2 target = ready ? reachable(ball.position + out * 0.05) : goal_side;
      if (!c.field.inGoalArea(sim::Side::Left, ball.position)) {
        // For a ball outside the area (at its edge, or swept) the keeper's centre stays inside
        // it, reaching the ball from there. It brakes only to stop at the area's edge, so it
        // meets the ball at speed.
        const double limit = sweep ? -0.005 : -0.015;
        const double front = -(c.field.halfLength() - c.field.goal_area_depth) + limit;
        const double side = c.field.goal_area_width / 2 + limit;
        target = {std::min(target.x, front), std::clamp(target.y, -side, side)};
        const double to = sim::distance(c.me.pose.position, target);
        if (to < 0.01) return {drive_[c.id].face(c.me, sim::angleOf(out), c.robot), target};
        return {drive_[c.id].followHeading(
                    c.me, sim::angleOf(target - c.me.pose.position),
                    std::min(c.top_speed * 0.6, 0.1 + std::sqrt(2.0 * p_.brake * to)), c.robot),
                target};
      }
      return goTo(c, target, std::nullopt, c.top_speed * 0.6, false, false);
    }
  }
  // Stand on the bisector of the angle the goal's posts make at the ball, which leaves equal
  // gaps either side; aim at where the ball will be keeper_lead ahead, to make up for the
  // keeper's own lag.
  // A ball leaving our goal (after a save) is tracked where it is going, so the keeper leaves
  // the post as the ball leaves.
  const double lead = ball.velocity.x > 0.1 ? 0.3 : p_.keeper_lead;
  const Vec2 seen = ball.position + ball.velocity * lead;
  double y = seen.y;
  const std::optional<double> crossing = shotCrossing(c, line_x);
  if (crossing) {
    y = *crossing;
  } else if (seen.x > line_x + 0.01) {
    const Vec2 post_a{goal.x, c.field.goal_width / 2}, post_b{goal.x, -c.field.goal_width / 2};
    const Vec2 d = (post_a - seen) / sim::distance(post_a, seen) +
                   (post_b - seen) / sim::distance(post_b, seen);
    if (d.x < -1e-6) y = seen.y + d.y * (line_x - seen.x) / d.x;
  }
  y = std::clamp(y, -p_.keeper_reach_y, p_.keeper_reach_y);
  const Vec2 target{line_x, y};
  // Slide along the line, never turning across it: head along it while steering back onto it
  // (at most 45 degrees off it until 4 cm from the target), slowing over the last 6 cm.
  const double dy = y - c.me.pose.position.y, dx = line_x - c.me.pose.position.x;
  if (std::abs(dy) < 0.01 && std::abs(dx) < 0.015) {
    return {drive_[c.id].face(c.me, sim::kPi / 2, c.robot), target};
  }
  const double along = std::max(std::abs(dy), 0.04) * (dy >= 0 ? 1.0 : -1.0);
  double speed = c.top_speed * std::min(1.0, (std::abs(dy) + std::abs(dx)) / 0.06);
  // Coming back to the line from in front of it, brake in time not to run past it into the
  // goal: only the part of the speed across the line is limited.
  if (std::abs(dx) > 0.005) {
    const double across = std::abs(dx) / std::hypot(along, dx);
    speed = std::min(speed, (std::sqrt(2.0 * p_.brake * std::abs(dx)) + 0.05) / across);
  }
  return {drive_[c.id].followHeading(c.me, std::atan2(along, dx), speed, c.robot), target};
}

std::optional<RobotAction> Behaviours::unstick(const Context& c, bool may_enter_their_area) {
  const Vec2 ball = c.obs.ball.position, here = c.me.pose.position;
  const double to_ball = sim::distance(here, ball);
  Stall& stall = stall_[c.id];
  const double now = c.obs.time;
  const bool pinned =
      to_ball < 0.10 && sim::norm(c.obs.ball.velocity) < 0.05 && sim::norm(c.me.velocity) < 0.05;
  if (!pinned) stall.since = -1.0;
  if (pinned && stall.since < 0) stall.since = now;
  if (stall.since >= 0 && now - stall.since > p_.stall_time) {
    stall.backoff_until = now + p_.backoff_time;
    // A heavy robot behind the ball does not yield (FIRASim's robots weigh 2.4 kg): push the
    // ball past it, turned away from the nearest other robot.
    stall.detour_until = stall.backoff_until + p_.detour_time;
    const Vec2 push = (ball - here) / std::max(1e-6, to_ball);
    double nearest = 1e9;
    Vec2 blocker = ball + push;
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      for (const auto* r : {&c.obs.opponents[i], i != c.id ? &c.obs.own[i] : nullptr}) {
        if (r && sim::distance(r->pose.position, ball) < nearest) {
          nearest = sim::distance(r->pose.position, ball);
          blocker = r->pose.position;
        }
      }
    }
    const Vec2 across{-push.y, push.x};
    stall.detour_side = sim::dot(blocker - ball, across) > 0 ? -1.0 : 1.0;
    stall.since = -1.0;
  }
  if (now >= stall.backoff_until) return std::nullopt;
  // Back away from the ball (toward the middle of the field if that is blocked), then retry.
  Vec2 away = here - (ball - here) / std::max(1e-6, to_ball) * 0.15;
  if (!c.field.contains(away, c.robot.size / 2)) away = here * 0.8;
  return goTo(c, away, std::nullopt, c.top_speed * 0.7, false, may_enter_their_area);
}

RobotAction Behaviours::pushBallTo(const Context& c, Vec2 aim, bool may_enter_their_area) {
  const Vec2 ball = c.obs.ball.position;
  if (c.obs.time < stall_[c.id].detour_until) {
    aim = ball + sim::rotate(aim - ball, stall_[c.id].detour_side * p_.detour_angle);
  }
  if (keeperSweeps(c) || inArea(c.field, sim::Side::Left, c.ball, p_.keeper_ball_margin)) {
    // The ball is the keeper's: contesting it at the edge of our area gets a field robot pushed
    // in (a penalty). Wait clear of the area, between the ball and the middle, out of the
    // keeper's way.
    const Vec2 wait =
        clearOfSweep(c, {-(c.field.halfLength() - c.field.goal_area_depth) + p_.area_wait,
                         std::clamp(c.ball.y, -0.30, 0.30)});
    return goTo(c, wait, std::nullopt, c.top_speed, true, may_enter_their_area);
  }
  if (auto kick = spinKick(c, aim - ball)) {
    if (ball.x > c.me.pose.position.x - 0.02) return *kick;
  }
  const Vec2 here = c.me.pose.position;
  const double to_ball = sim::distance(here, ball);
  if (auto back = unstick(c, may_enter_their_area)) return *back;
  if (c.field.signedDistanceInside(c.ball) < p_.wall_zone || reachStalled(c)) {
    return straightApproach(c, aim, may_enter_their_area);
  }
  const double misalignment =
      std::abs(sim::wrapAngle(sim::angleOf(ball - here) - sim::angleOf(aim - ball)));
  Vec2 target = keepOutOfOwnArea(c.ball, c.field);
  if (!may_enter_their_area) target = keepOutOfTheirArea(target, c.field);
  if (to_ball < p_.push_distance && misalignment < p_.push_alignment) {
    // Lined up behind the ball: drive through it.
    return goTo(c, target + (aim - ball) / std::max(1e-6, sim::distance(aim, ball)) * 0.10,
                std::nullopt, c.top_speed, false, may_enter_their_area);
  }
  const double slow = std::clamp(to_ball / p_.approach_slowdown, p_.approach_min_speed, 1.0);
  return goTo(c, target, sim::angleOf(aim - c.ball), c.top_speed * slow, true,
              may_enter_their_area);
}

bool Behaviours::reachStalled(const Context& c) {
  Reach& r = reach_[c.id];
  const double now = c.obs.time;
  const bool fresh = r.last >= 0 && now - r.last < 0.1;  // pushBallTo ran on the last ticks
  r.last = now;
  if (fresh && now < r.direct_until) return true;
  const double d = sim::distance(c.me.pose.position, c.obs.ball.position);
  const bool still = sim::norm(c.obs.ball.velocity) < 0.05;
  if (!fresh || !still || d > p_.reach_radius || d < p_.kick_distance + 0.01) {
    r.best = d;
    r.best_at = now;
    r.direct_until = -1.0;
    return false;
  }
  if (d < r.best - p_.reach_progress) {
    r.best = d;
    r.best_at = now;
    return false;
  }
  if (now - r.best_at < p_.reach_patience) return false;
  r.direct_until = now + p_.reach_direct_time;
  r.best = d;
  r.best_at = now;
  return true;
}

RobotAction Behaviours::straightApproach(const Context& c, Vec2 aim, bool may_enter_their_area) {
  const Vec2 ball = c.ball, here = c.me.pose.position;
  const double margin = c.robot.size / 2 + 0.008;  // m kept between a target and the walls
  // The push direction nearest the aim whose point behind the ball the robot can reach: by a
  // wall that is along it (and a little into it, for a ball that touches it). Of two such turns
  // equally far from the aim, the one that sends the ball farther from our goal.
  const Vec2 base = (aim - ball) / std::max(1e-6, sim::distance(aim, ball));
  const Vec2 from_goal = ball - c.field.goalCentre(sim::Side::Left);
  Vec2 dir = base;
  for (int k = 1; k <= 20 && !c.field.contains(ball - dir * p_.behind_gap, margin); ++k) {
    bool found = false;
    for (double turn : {0.15 * k, -0.15 * k}) {
      const Vec2 d = sim::rotate(base, turn);
      if (!c.field.contains(ball - d * p_.behind_gap, margin)) continue;
      if (!found || sim::dot(d, from_goal) > sim::dot(dir, from_goal)) dir = d;
      found = true;
    }
    if (found) break;
  }
  const Vec2 across{-dir.y, dir.x};
  const double behind = -sim::dot(here - ball, dir);     // > 0: on our side of the ball
  const double lateral = sim::dot(here - ball, across);  // off the push line
  const auto place = [&](Vec2 p) {
    p = keepOutOfOwnArea(insideField(c.field, p, margin), c.field);
    return may_enter_their_area ? p : keepOutOfTheirArea(p, c.field);
  };
  // Against a wall, turn in place before driving: driving while turning swings a corner into
  // the wall, which stops the turn.
  const auto drive = [&](Vec2 target, bool avoid) {
    const double heading = sim::angleOf(target - here);
    double error = std::abs(sim::wrapAngle(heading - c.me.pose.heading));
    error = std::min(error, sim::kPi - error);  // either end may lead
    if (error > 0.5 && wallGapUpTo(c.field, c.me.pose, c.robot.size / 2, 0.015) < 0.015) {
      return RobotAction{drive_[c.id].face(c.me, heading, c.robot), target};
    }
    return goTo(c, target, std::nullopt, c.top_speed, avoid, may_enter_their_area);
  };
  const Vec2 behind_point = place(ball - dir * p_.behind_gap);
  if (behind > 0.02 &&
      (std::abs(lateral) < p_.line_up + 0.1 * behind || sim::distance(here, behind_point) < 0.02)) {
    // Behind it and nearly lined up: through the ball (a point past it, which steers the
    // last centimetres onto the line).
    return drive(place(ball + dir * 0.10), false);
  }
  if (behind > 0.02) return drive(behind_point, true);
  // Beside or in front of it: past it on the robot's side (the other if that side is a wall).
  double side = lateral >= 0 ? 1.0 : -1.0;
  Vec2 pass = ball + across * (side * p_.side_gap) - dir * 0.03;
  if (!c.field.contains(pass, margin)) {
    const Vec2 other = ball - across * (side * p_.side_gap) - dir * 0.03;
    if (c.field.contains(other, margin)) pass = other;
  }
  return drive(place(pass), true);
}

Vec2 Behaviours::openSide(const Context& c) const {
  const Vec2 goal = c.their_goal;
  // Their keeper: the opponent nearest their goal centre, if it stands near the goal mouth.
  const sim::RobotState* keeper = nullptr;
  for (const auto& r : c.obs.opponents) {
    if (sim::distance(r.pose.position, goal) < 0.30 &&
        (!keeper ||
         sim::distance(r.pose.position, goal) < sim::distance(keeper->pose.position, goal))) {
      keeper = &r;
    }
  }
  const double ramp =
      std::clamp((p_.aim_range - (goal.x - c.obs.ball.position.x)) / 0.15, 0.0, 1.0);
  if (!keeper || ramp <= 0.0) return goal;
  const double post = c.field.goal_width / 2, half = c.robot.size / 2;
  const double ky = keeper->pose.position.y;
  const double upper = post - (ky + half), lower = (ky - half) + post;  // gaps beside it, m
  const double y = upper >= lower ? (ky + half + post) / 2 : (ky - half - post) / 2;
  const double limit = post - p_.aim_post_margin;
  return {goal.x, ramp * std::clamp(y, -limit, limit)};
}

Vec2 Behaviours::clearOfBall(const Context& c, Vec2 p) const {
  const Vec2 ball = c.obs.ball.position;
  if (sim::norm(c.obs.ball.velocity) > 0.3) return p;
  const double d = sim::distance(p, ball);
  if (d >= p_.ball_clearance) return p;
  Vec2 out = d > 1e-6 ? (p - ball) / d : (c.me.pose.position - ball);
  out = out / std::max(1e-6, sim::norm(out));
  return insideField(c.field, ball + out * p_.ball_clearance, c.robot.size / 2 + 0.008);
}

RobotAction Behaviours::striker(const Context& c, bool may_enter_their_area) {
  return pushBallTo(c, openSide(c), may_enter_their_area);
}

RobotAction Behaviours::assistant(const Context& c) {
  const Vec2 ball = c.ball;
  const double side = ball.y > 0 ? -1.0 : 1.0;  // toward the middle
  Vec2 target{std::clamp(ball.x - p_.assistant_back, -0.45, 0.45),
              std::clamp(ball.y + side * p_.assistant_side, -0.50, 0.50)};
  target = keepOutOfTheirArea(keepOutOfOwnArea(clearOfBall(c, target), c.field), c.field);
  if (sim::distance(c.me.pose.position, target) < 0.02) {
    return {drive_[c.id].face(c.me, sim::angleOf(ball - c.me.pose.position), c.robot), target};
  }
  return goTo(c, target, std::nullopt, c.top_speed);
}

RobotAction Behaviours::fullback(const Context& c) {
  const Vec2 goal = c.field.goalCentre(sim::Side::Left);
  const Vec2 ball = c.ball;
  // Clear a ball that comes within reach in front of it.
  if (sim::distance(c.me.pose.position, ball) < 0.12 && ball.x > c.me.pose.position.x) {
    return pushBallTo(c, c.their_goal, false);
  }
  const Vec2 dir = (ball - goal) / std::max(1e-6, sim::distance(ball, goal));
  Vec2 target =
      keepOutOfOwnArea(clearOfBall(c, clearOfSweep(c, goal + dir * p_.fullback_radius)), c.field);
  target.y = std::clamp(target.y, -0.45, 0.45);
  if (sim::distance(c.me.pose.position, target) < 0.02) {
    return {drive_[c.id].face(c.me, sim::angleOf(ball - c.me.pose.position), c.robot), target};
  }
  return goTo(c, target, std::nullopt, c.top_speed);
}

RobotAction Behaviours::wingback(const Context& c) {
  const Vec2 ball = c.ball;
  if (ball.x > 0.25) {  // the ball is up the field: wait on its flank for the counter-attack
    const Vec2 target = clearOfBall(c, {0.0, ball.y >= 0 ? 0.35 : -0.35});
    return goTo(c, target, std::nullopt, c.top_speed);
  }
  // Press from our side and push the ball up the flank it is on.
  const Vec2 aim{c.their_goal.x, std::clamp(ball.y * 1.5, -0.45, 0.45)};
  return pushBallTo(c, aim, false);
}

RobotAction Behaviours::penaltyKicker(const Context& c) {
  // Shoot through the ball at the goal corner away from their goalkeeper.
  int keeper = 0;
  for (int i = 1; i < sim::kRobotsPerTeam; ++i) {
    if (c.obs.opponents[i].pose.position.x > c.obs.opponents[keeper].pose.position.x) keeper = i;
  }
  const double corner = c.field.goal_width / 2 - 0.07;
  const Vec2 aim{c.their_goal.x, c.obs.opponents[keeper].pose.position.y > 0 ? -corner : corner};
  return goTo(c, c.obs.ball.position, sim::angleOf(aim - c.obs.ball.position), c.top_speed, false,
              true);
}

RobotAction Behaviours::unwedge(const Context& c, const RobotAction& wanted) {
  Wedge& w = wedge_[c.id];
  const double now = c.obs.time;
  const double half = c.robot.size / 2;
  // Free once a corner is clear of the wall by twice the contact distance.
  if (now < w.free_until &&
      wallGapUpTo(c.field, c.me.pose, half, 2 * p_.wedge_contact) > 2 * p_.wedge_contact) {
    w.free_until = -1.0;
  }
  if (now < w.free_until) {
    const double v = w.direction * 0.5 * c.robot.max_wheel_speed;
    return {{v, v}, wanted.target};
  }
  const double turn = (wanted.wheels.right - wanted.wheels.left) * c.robot.wheel_radius /
                      c.robot.wheel_track;  // rad/s asked for
  const bool stuck = std::abs(turn) > 2.0 && std::abs(c.me.angular_velocity) < 1.0 &&
                     sim::norm(c.me.velocity) < 0.06 &&
                     wallGapUpTo(c.field, c.me.pose, half, p_.wedge_contact) < p_.wedge_contact;
  if (!stuck) {
    w.since = -1.0;
    return wanted;
  }
  if (w.since < 0) w.since = now;
  if (now - w.since < p_.wedge_time) return wanted;
  // Off the wall along whichever end gains more room.
  w.direction = wallGap(c.field, c.me.pose, half, 0.01) >= wallGap(c.field, c.me.pose, half, -0.01)
                    ? 1.0
                    : -1.0;
  w.free_until = now + p_.wedge_free_time;
  w.since = -1.0;
  const double v = w.direction * 0.5 * c.robot.max_wheel_speed;
  return {{v, v}, wanted.target};
}

RobotAction Behaviours::unjam(const Context& c, const RobotAction& wanted) {
  Jam& j = jam_[c.id];
  const double now = c.obs.time;
  if (now < j.backoff_until) {
    const double v = j.direction * 0.6 * c.robot.max_wheel_speed;
    return {{v, v}, wanted.target};
  }
  const double forward = (wanted.wheels.left + wanted.wheels.right) / 2;  // rad/s asked for
  // Told to drive or turn, and doing neither.
  const bool pushing = std::max(std::abs(wanted.wheels.left), std::abs(wanted.wheels.right)) >
                           0.25 * c.robot.max_wheel_speed &&
                       sim::norm(c.me.velocity) < 0.03 && std::abs(c.me.angular_velocity) < 0.5;
  bool touching = false;
  if (pushing) {
    touching = wallGapUpTo(c.field, c.me.pose, c.robot.size / 2, p_.jam_contact) < p_.jam_contact;
    // Two cubes touch between face to face (one size apart) and corner to corner (size x 1.41).
    const double near = c.robot.size * 1.2 + p_.jam_contact;
    for (int i = 0; i < sim::kRobotsPerTeam && !touching; ++i) {
      touching =
          (i != c.id && sim::distance(c.obs.own[i].pose.position, c.me.pose.position) < near) ||
          sim::distance(c.obs.opponents[i].pose.position, c.me.pose.position) < near;
    }
  }
  if (!(pushing && touching)) {
    j.since = -1.0;
    return wanted;
  }
  if (j.since < 0) j.since = now;
  if (now - j.since < p_.jam_time) return wanted;
  j.since = -1.0;
  j.backoff_until = now + p_.jam_backoff_time;
  // Back the way it was not going; when it was only turning, along whichever end gains room
  // from the walls.
  const double half = c.robot.size / 2;
  const bool driving = std::abs(forward) > 0.1 * c.robot.max_wheel_speed;
  j.direction =
      driving ? (forward > 0 ? -1.0 : 1.0)
      : wallGap(c.field, c.me.pose, half, 0.01) >= wallGap(c.field, c.me.pose, half, -0.01) ? 1.0
                                                                                            : -1.0;
  const double v = j.direction * 0.6 * c.robot.max_wheel_speed;
  return {{v, v}, wanted.target};
}

sim::TeamCommands Behaviours::act(const sim::Observation& obs, const RoleAssignment& roles) {
  sim::TeamCommands out{};
  targets_ = {};
  if (!obs.playing) return out;
  const Vec2 ball_soon = obs.ball.position + obs.ball.velocity * p_.ball_lookahead;
  // Only one of us may be in the opponent's area: the striker (or kicker) has the right of way.
  bool teammate_in_their_area = false;
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    if (roles[i] != Role::Striker && roles[i] != Role::PenaltyKicker &&
        obs.field->inGoalArea(sim::Side::Right, obs.own[i].pose.position)) {
      teammate_in_their_area = true;
    }
  }
  int strikers_seen = 0;
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    const Context c{obs,
                    roles,
                    i,
                    obs.own[i],
                    *obs.field,
                    *obs.robot,
                    ball_soon,
                    obs.field->goalCentre(sim::Side::Right),
                    obs.robot->max_wheel_speed * obs.robot->wheel_radius};
    RobotAction a;
    switch (roles[i]) {
      case Role::Goalkeeper:
        a = goalkeeper(c, p_.keeper_line_x);
        break;
      case Role::PenaltyDefender:
        a = goalkeeper(c, p_.penalty_line_x);
        break;
      case Role::Striker:
        // With two strikers, only the first may enter the opponent's area.
        a = striker(c, strikers_seen++ == 0 && !teammate_in_their_area);
        break;
      case Role::Assistant:
        a = assistant(c);
        break;
      case Role::Fullback:
        a = fullback(c);
        break;
      case Role::Wingback:
        a = wingback(c);
        break;
      case Role::PenaltyKicker:
        a = penaltyKicker(c);
        break;
    }
    a = unwedge(c, a);
    if (!isKeeper(roles[i])) a = unjam(c, a);
    out[i] = a.wheels;
    targets_[i] = a.target;
  }
  return out;
}

}  // namespace vsss::strategy
