// How scenario regions and conditions read, for people and for reports.
#include <cstdio>

#include "vsss/app/scenario.h"
#include "vsss/strategy/roles_spec.h"

namespace vsss::app {

bool Region::contains(sim::Vec2 p, const sim::FieldModel& f, sim::Team left_team) const {
  const sim::Side side = team == left_team ? sim::Side::Left : sim::Side::Right;
  switch (kind) {
    case Kind::Box:
      return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
    case Kind::GoalArea:
      return f.inGoalArea(side, p);
    case Kind::Goal:
      return f.inGoal(side, p);
    case Kind::Half:
      return sim::sign(side) * p.x > 0;
  }
  return false;
}

std::string Region::describe() const {
  const std::string t(sim::toString(team));
  switch (kind) {
    case Kind::Box: {
      char buf[96];
      std::snprintf(buf, sizeof buf, "x in [%.3f, %.3f], y in [%.3f, %.3f]", x0, x1, y0, y1);
      return buf;
    }
    case Kind::GoalArea:
      return t + "'s goal area";
    case Kind::Goal:
      return t + "'s goal";
    case Kind::Half:
      return t + "'s half";
  }
  return "?";
}

std::string Condition::describe() const {
  const std::string t(sim::toString(team));
  switch (kind) {
    case Kind::Roles:
      if (robot >= 0) {
        return t + " robot " + std::to_string(robot) + " plays " +
               std::string(strategy::toString(roles.front()));
      } else {
        strategy::RoleAssignment a{};
        for (int i = 0; i < 3; ++i) a[i] = roles[i];
        return t + " plays the roles " + strategy::describe(a);
      }
    case Kind::TeamState:
      return t + " is " + value;
    case Kind::Blackboard:
      return t + "'s blackboard " + key + " == " + value;
    case Kind::Goal:
      return "a goal by " + t;
    case Kind::Foul: {
      std::string s = "the referee calls " + std::string(sim::toString(foul));
      if (foul_team) s += " for " + std::string(sim::toString(*foul_team));
      if (quadrant != sim::Quadrant::None) s += " in " + std::string(sim::toString(quadrant));
      return s;
    }
    case Kind::BallIn:
      return "the ball is in " + region.describe();
    case Kind::RobotIn:
      return t + " robot " + std::to_string(robot) + " is in " + region.describe();
    case Kind::ValidRoles:
      return t + "'s roles follow the roles spec";
    case Kind::InsideField:
      return "every body stays inside the field";
    case Kind::RoleChangeRate:
      return t + " changes at most " + std::to_string(max_changes) + " roles per second";
    case Kind::StillDuringStop:
      return t + " never asks to move outside GAME_ON";
  }
  return "?";
}

}  // namespace vsss::app
