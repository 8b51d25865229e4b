#pragma once
// The constant geometry of an IEEE VSSS 3v3 field (docs/SOURCES.md). Origin at the centre, x
// along the length. "Left" is the -x half and its goal, "Right" the +x half.
#include <cstdint>
#include <string_view>
#include <vector>

#include "vsss/sim/geometry.h"

namespace vsss::sim {

enum class Side : std::uint8_t { Left, Right };
constexpr Side opposite(Side s) {
  return s == Side::Left ? Side::Right : Side::Left;
}
// -1 for the left (-x) side, +1 for the right.
constexpr double sign(Side s) {
  return s == Side::Left ? -1.0 : 1.0;
}

// Quadrants as VSSReferee numbers them: Q1 x>0,y>0; Q2 x<0,y>0; Q3 x<0,y<0; Q4 x>0,y<0.
enum class Quadrant : std::uint8_t { None = 0, Q1 = 1, Q2 = 2, Q3 = 3, Q4 = 4 };
std::string_view toString(Quadrant q);

struct FieldModel {
  double length = 1.50;                    // m, goal line to goal line, > 0
  double width = 1.30;                     // m, side wall to side wall, > 0
  double goal_width = 0.40;                // m, between the posts
  double goal_depth = 0.10;                // m, behind the goal line
  double goal_area_depth = 0.15;           // m, in front of the goal line
  double goal_area_width = 0.70;           // m
  double centre_circle_radius = 0.20;      // m
  double penalty_mark_distance = 0.375;    // m from the goal line, on the x axis
  double free_ball_mark_distance = 0.375;  // m from the goal line
  double free_ball_mark_wall_gap = 0.25;   // m from the side wall
  double corner_leg = 0.07;                // m, legs of the 45-degree corner triangles (rulebook)
  double wall_thickness = 0.025;           // m, for drawing only (FIRASim)

  double halfLength() const { return length / 2; }
  double halfWidth() const { return width / 2; }

  // Inner faces of the walls as one closed polygon, clockwise, including both goal pockets and
  // the corner triangles. Bodies move inside it.
  std::vector<Vec2> boundary() const;
  // Signed distance from p to the boundary: > 0 inside the field (goals included), < 0 outside.
  double signedDistanceInside(Vec2 p) const;
  bool contains(Vec2 p, double margin = 0.0) const { return signedDistanceInside(p) >= margin; }

  // The goal area in front of `side`'s goal (the goal pocket behind it counts too).
  bool inGoalArea(Side side, Vec2 p) const;
  // Strictly behind the goal line of `side`, between the posts.
  bool inGoal(Side side, Vec2 p) const;
  Vec2 goalCentre(Side side) const { return {sign(side) * halfLength(), 0.0}; }
  Vec2 penaltyMark(Side side) const;  // the mark in front of `side`'s goal
  Vec2 freeBallMark(Quadrant q) const;
  Quadrant quadrantOf(Vec2 p) const;
};

}  // namespace vsss::sim
