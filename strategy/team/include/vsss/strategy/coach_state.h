#pragma once
// What both coaches share: the role assignment with its bookkeeping, and the transition
// functions that change it. The BT coach's action nodes and the FSM coach's transition
// functions call these same functions, so the two differ only in control architecture.
#include <array>
#include <limits>

#include "vsss/sim/team_policy.h"
#include "vsss/strategy/roles.h"

namespace vsss::strategy {

enum class SwapKind { StrikerAssistant = 0, FullbackWingback = 1, GoalkeeperWingback = 2 };

struct CoachState {
  RoleAssignment roles{Role::Goalkeeper, Role::Fullback, Role::Wingback};
  double now = 0.0;           // s, match time of the latest observation
  double play_started = 0.0;  // s, when the current GAME_ON began
  bool playing = false;
  sim::RefereeView restart;  // the latest restart (kickoff, penalty, goal kick, free ball)
  sim::Vec2 restart_ball;    // own frame, the ball's spot at that restart
  std::array<double, 3> last_swap{-1e9, -1e9, -1e9};  // s, by SwapKind
  double last_group_change = -1e9;  // s, when the team last went from attack to defense or back
  int role_changes = 0;             // robots that changed role, all told
};

// The robot playing `r`, or -1.
int robotWith(const RoleAssignment& roles, Role r);
int countOf(const RoleAssignment& roles, Role r);

// How far a robot is from pushing the ball toward the opponent's goal: the distance to a point
// just behind the ball, plus a detour when the robot is in front of it (m, own frame).
double approachCost(const sim::RobotState& robot, sim::Vec2 ball);

// Transition functions. Each changes `s.roles` and counts the changes.
void setRoles(CoachState& s, const RoleAssignment& roles);
// Exchanges the robots playing `a` and `b` (both must be present; returns false if not).
bool swapRoles(CoachState& s, Role a, Role b, SwapKind kind);
// Two Strikers -> Striker + Assistant: the striker farther from the ball assists.
bool leaveTwoStrikers(CoachState& s, const sim::Observation& obs);
bool penaltyKickerToStriker(CoachState& s);
bool penaltyDefenderToGoalkeeper(CoachState& s);
// Attack group -> defense group along the inter-group compatibilities (docs/TEAM.md).
void toDefenseRoles(CoachState& s, const sim::Observation& obs);
void toAttackRoles(CoachState& s);

}  // namespace vsss::strategy
