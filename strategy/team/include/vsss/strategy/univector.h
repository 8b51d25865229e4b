#pragma once
// Univector field navigation (Lim et al., IFAC 2008; parameters in docs/SOURCES.md): a heading
// for every point that brings a robot to a target arriving along a chosen direction, bent away
// from obstacles. All in metres and radians, in the team's own frame.
#include <span>

#include "vsss/sim/geometry.h"

namespace vsss::strategy {

struct UnivectorParams {
  double de = 0.0537;     // m, radius of the spirals' circles
  double kr = 0.0415;     // m, how tightly the spirals wind
  double k0 = 0.12;       // s, how far ahead a moving obstacle is pictured
  double d_min = 0.0348;  // m, clearance below which only avoidance counts
  double delta = 0.0457;  // m, width of the avoidance blend
  // The published d_min is a distance between small robots' edges; robots here are 7.5 cm
  // cubes, so clearance is measured from the obstacle's centre minus this (docs/TEAM.md).
  double obstacle_radius = 0.075;  // m
};

struct Obstacle {
  sim::Vec2 position;  // m
  sim::Vec2 velocity;  // m/s
};

// Heading of a hyperbolic spiral around the origin at p, counter-clockwise or clockwise.
double hyperbolicSpiral(sim::Vec2 p, bool ccw, const UnivectorParams& u);
// Heading at p toward `target`, arriving along `approach` (rad).
double moveToGoal(sim::Vec2 p, sim::Vec2 target, double approach, const UnivectorParams& u);
// The move-to-goal heading bent away from the nearest obstacle (robot at p moving at `own_v`).
double avoidObstacles(sim::Vec2 p, sim::Vec2 own_v, double goal_heading,
                      std::span<const Obstacle> obstacles, const UnivectorParams& u);

}  // namespace vsss::strategy
