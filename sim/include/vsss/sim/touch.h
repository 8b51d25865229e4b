#pragma once
// When a robot touches the ball, for the game statistics (match_statistics.h) and for the same
// statistics of logged games (app's `vsss stats`): one definition for both.
#include "vsss/sim/geometry.h"

namespace vsss::sim {

// Distance (m) from point p to the square of side 2 * half centred on `robot`, 0 inside it.
double distanceToSquare(const Pose& robot, double half, Vec2 p);

}  // namespace vsss::sim
