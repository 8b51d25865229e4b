#include "vsss/sim/field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vsss::sim {

std::string_view toString(Quadrant q) {
  switch (q) {
    case Quadrant::Q1:
      return "Q1";
    case Quadrant::Q2:
      return "Q2";
    case Quadrant::Q3:
      return "Q3";
    case Quadrant::Q4:
      return "Q4";
    case Quadrant::None:
      break;
  }
  return "none";
}

namespace {

// The boundary's 16 corners, clockwise from the bottom-left corner triangle.
std::array<Vec2, 16> boundaryCorners(const FieldModel& f) {
  const double hx = f.halfLength(), hy = f.halfWidth(), c = f.corner_leg;
  const double gy = f.goal_width / 2, gx = hx + f.goal_depth;
  return {{{-hx, -hy + c},
           {-hx, -gy},
           {-gx, -gy},
           {-gx, gy},
           {-hx, gy},
           {-hx, hy - c},
           {-hx + c, hy},
           {hx - c, hy},
           {hx, hy - c},
           {hx, gy},
           {gx, gy},
           {gx, -gy},
           {hx, -gy},
           {hx, -hy + c},
           {hx - c, -hy},
           {-hx + c, -hy}}};
}

}  // namespace

std::vector<Vec2> FieldModel::boundary() const {
  const auto corners = boundaryCorners(*this);
  return {corners.begin(), corners.end()};
}

double FieldModel::signedDistanceInside(Vec2 p) const {
  // Called for every robot corner by the behaviours: no allocation, one square root (the
  // smallest squared distance gives the smallest distance, the root being monotonic).
  const auto poly = boundaryCorners(*this);
  double best_squared = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[j], b = poly[i];
    const Vec2 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    const Vec2 off = p - (a + ab * t);
    best_squared = std::min(best_squared, dot(off, off));
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * ab.x / ab.y) inside = !inside;
  }
  const double best = std::sqrt(best_squared);
  return inside ? best : -best;
}

bool FieldModel::inGoalArea(Side side, Vec2 p) const {
  const double x = sign(side) * p.x;
  return x > halfLength() - goal_area_depth && x <= halfLength() + goal_depth &&
         std::abs(p.y) < goal_area_width / 2;
}

bool FieldModel::inGoal(Side side, Vec2 p) const {
  return sign(side) * p.x > halfLength() && std::abs(p.y) < goal_width / 2;
}

Vec2 FieldModel::penaltyMark(Side side) const {
  return {sign(side) * (halfLength() - penalty_mark_distance), 0.0};
}

Vec2 FieldModel::freeBallMark(Quadrant q) const {
  const double x = halfLength() - free_ball_mark_distance;
  const double y = halfWidth() - free_ball_mark_wall_gap;
  switch (q) {
    case Quadrant::Q1:
      return {x, y};
    case Quadrant::Q2:
      return {-x, y};
    case Quadrant::Q3:
      return {-x, -y};
    case Quadrant::Q4:
      return {x, -y};
    case Quadrant::None:
      break;
  }
  return {0.0, 0.0};
}

Quadrant FieldModel::quadrantOf(Vec2 p) const {
  if (p.x >= 0) return p.y >= 0 ? Quadrant::Q1 : Quadrant::Q4;
  return p.y >= 0 ? Quadrant::Q2 : Quadrant::Q3;
}

}  // namespace vsss::sim
