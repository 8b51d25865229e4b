#pragma once
// A team's own frame: the world turned so that the team's goal is at -x and it attacks +x.
// Turning by 180 degrees (not mirroring) keeps left and right wheels where they are, so a policy
// never needs to know its colour or side. Quadrants turn with the frame (Q1 <-> Q3, Q2 <-> Q4).
#include "vsss/sim/field.h"
#include "vsss/sim/geometry.h"
#include "vsss/sim/world_state.h"

namespace vsss::sim {

class TeamFrame {
 public:
  TeamFrame(Team team, Team left_team) : turned_(team != left_team) {}
  bool turned() const { return turned_; }  // the team defends +x in the world
  Side ownGoal() const { return turned_ ? Side::Right : Side::Left; }

  // Own frame <-> world frame are the same map (a half turn is its own inverse).
  Vec2 point(Vec2 p) const { return turned_ ? -p : p; }
  Vec2 vector(Vec2 v) const { return turned_ ? -v : v; }
  double heading(double h) const {
    if (!turned_) return h;
    double a = h + kPi;  // one step wraps a heading in (-pi, pi] without fmod
    if (a > kPi) a -= 2.0 * kPi;
    return wrapAngle(a);
  }
  Pose pose(const Pose& p) const { return {point(p.position), heading(p.heading)}; }
  Quadrant quadrant(Quadrant q) const;

 private:
  bool turned_;
};

inline Quadrant TeamFrame::quadrant(Quadrant q) const {
  if (!turned_ || q == Quadrant::None) return q;
  return static_cast<Quadrant>((static_cast<int>(q) + 1) % 4 + 1);  // 1<->3, 2<->4
}

}  // namespace vsss::sim
