#include "vsss/strategy/coach_state.h"

#include <algorithm>

namespace vsss::strategy {

int robotWith(const RoleAssignment& roles, Role r) {
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    if (roles[i] == r) return i;
  }
  return -1;
}

int countOf(const RoleAssignment& roles, Role r) {
  return static_cast<int>(std::count(roles.begin(), roles.end(), r));
}

double approachCost(const sim::RobotState& robot, sim::Vec2 ball) {
  const sim::Vec2 behind{ball.x - 0.05, ball.y};
  const double detour = robot.pose.position.x > ball.x ? 0.15 : 0.0;
  return sim::distance(robot.pose.position, behind) + detour;
}

void setRoles(CoachState& s, const RoleAssignment& roles) {
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) s.role_changes += s.roles[i] != roles[i] ? 1 : 0;
  s.roles = roles;
}

bool swapRoles(CoachState& s, Role a, Role b, SwapKind kind) {
  const int i = robotWith(s.roles, a), j = robotWith(s.roles, b);
  if (i < 0 || j < 0) return false;
  RoleAssignment next = s.roles;
  std::swap(next[i], next[j]);
  setRoles(s, next);
  s.last_swap[static_cast<int>(kind)] = s.now;
  return true;
}

bool leaveTwoStrikers(CoachState& s, const sim::Observation& obs) {
  int first = -1, second = -1;
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    if (s.roles[i] != Role::Striker) continue;
    (first < 0 ? first : second) = i;
  }
  if (second < 0) return false;
  const double a = approachCost(obs.own[first], obs.ball.position);
  const double b = approachCost(obs.own[second], obs.ball.position);
  RoleAssignment next = s.roles;
  next[b < a ? first : second] = Role::Assistant;
  setRoles(s, next);
  return true;
}

namespace {
bool replace(CoachState& s, Role from, Role to) {
  const int i = robotWith(s.roles, from);
  if (i < 0) return false;
  RoleAssignment next = s.roles;
  next[i] = to;
  setRoles(s, next);
  return true;
}
}  // namespace

bool penaltyKickerToStriker(CoachState& s) {
  return replace(s, Role::PenaltyKicker, Role::Striker);
}
bool penaltyDefenderToGoalkeeper(CoachState& s) {
  return replace(s, Role::PenaltyDefender, Role::Goalkeeper);
}

void toDefenseRoles(CoachState& s, const sim::Observation& obs) {
  RoleAssignment next = s.roles;
  if (countOf(s.roles, Role::Striker) == 2) {
    // Two strikers: the one nearer our goal falls back as the Fullback.
    int nearer = -1;
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      if (s.roles[i] != Role::Striker) continue;
      if (nearer < 0 || obs.own[i].pose.position.x < obs.own[nearer].pose.position.x) nearer = i;
    }
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      if (s.roles[i] == Role::Striker) next[i] = i == nearer ? Role::Fullback : Role::Wingback;
    }
  } else {
    for (auto& r : next) {
      if (r == Role::Striker || r == Role::PenaltyKicker) r = Role::Wingback;
      if (r == Role::Assistant) r = Role::Fullback;
    }
  }
  setRoles(s, next);
  s.last_group_change = s.now;
}

void toAttackRoles(CoachState& s) {
  RoleAssignment next = s.roles;
  for (auto& r : next) {
    if (r == Role::Wingback) r = Role::Striker;
    if (r == Role::Fullback) r = Role::Assistant;
    if (r == Role::PenaltyDefender) r = Role::Goalkeeper;
  }
  setRoles(s, next);
  s.last_group_change = s.now;
}

}  // namespace vsss::strategy
