#include "vsss/strategy/univector.h"

#include <cmath>
#include <limits>

namespace vsss::strategy {

using sim::dot;
using sim::kPi;
using sim::Vec2;

namespace {

// How far a spiral's heading turns from the radial direction at distance rho from its centre.
double spiralBend(double rho, const UnivectorParams& u) {
  return rho > u.de ? (kPi / 2) * (2 - (u.de + u.kr) / (rho + u.kr))
                    : (kPi / 2) * std::sqrt(rho / u.de);
}

// hyperbolicSpiral's heading as a unit vector: the radial direction turned by the bend, for
// blending without an atan2 and cos/sin round trip.
Vec2 spiralDirection(Vec2 p, bool ccw, const UnivectorParams& u) {
  const double rho = sim::norm(p);
  const Vec2 radial = rho > 0.0 ? p / rho : Vec2{1.0, 0.0};  // atan2(0, 0) is 0
  const double bend = spiralBend(rho, u);
  return sim::rotate(radial, ccw ? bend : -bend);
}

}  // namespace

double hyperbolicSpiral(Vec2 p, bool ccw, const UnivectorParams& u) {
  const double theta = sim::angleOf(p);
  const double bend = spiralBend(sim::norm(p), u);
  return sim::wrapAngle(ccw ? theta + bend : theta - bend);
}

double moveToGoal(Vec2 p, Vec2 target, double approach, const UnivectorParams& u) {
  // In the target's frame (target at the origin, approach along +x): a counter-clockwise
  // spiral round (0, +de) and a clockwise one round (0, -de) both arrive heading +x.
  const Vec2 q = sim::rotate(p - target, -approach);
  const Vec2 upper{q.x, q.y - u.de}, lower{q.x, q.y + u.de};
  double local;
  // In front of the target the two spirals point opposite ways and their blend would lead
  // straight back onto the target from the wrong side: there, take the spiral on the robot's
  // side instead.
  if (q.y >= u.de || (q.x > 0 && q.y >= 0)) {
    local = hyperbolicSpiral(upper, true, u);
  } else if (q.y <= -u.de || q.x > 0) {
    local = hyperbolicSpiral(lower, false, u);
  } else {
    // Between the circles: the two spirals' headings blended as unit vectors.
    const double w_upper = (q.y + u.de) / (2 * u.de);
    local = sim::angleOf(spiralDirection(upper, true, u) * w_upper +
                         spiralDirection(lower, false, u) * (1 - w_upper));
  }
  return sim::wrapAngle(local + approach);
}

double avoidObstacles(Vec2 p, Vec2 own_v, double goal_heading, std::span<const Obstacle> obstacles,
                      const UnivectorParams& u) {
  // Squared distances while searching (one square root at the end, not three per obstacle).
  double nearest2 = std::numeric_limits<double>::infinity();
  Vec2 virtual_obstacle;
  for (const Obstacle& o : obstacles) {
    // Picture a moving obstacle where it will be, unless that is past the robot.
    const Vec2 shift = (o.velocity - own_v) * u.k0;
    const Vec2 to_robot = p - o.position;
    const Vec2 at = dot(shift, shift) < dot(to_robot, to_robot) ? o.position + shift : o.position;
    const Vec2 off = p - at;
    const double d2 = dot(off, off);
    if (d2 < nearest2) {
      nearest2 = d2;
      virtual_obstacle = at;
    }
  }
  if (!std::isfinite(nearest2)) return goal_heading;
  const Vec2 off = p - virtual_obstacle;
  const double nearest = std::sqrt(nearest2);
  const double clearance = nearest - u.obstacle_radius;
  if (clearance <= u.d_min) return sim::angleOf(off);
  const double r = clearance - u.d_min;
  const double g = std::exp(-r * r / (2 * u.delta * u.delta));
  // The blend of the two headings as unit vectors; away from the obstacle is off / nearest
  // as it stands (no atan2 and cos/sin round trip).
  return sim::angleOf(off * (g / nearest) + sim::unitFromAngle(goal_heading) * (1 - g));
}

}  // namespace vsss::strategy
