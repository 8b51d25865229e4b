#pragma once
// Where bodies go for each restart: the ball's spot, VSSReferee's default placement of each team
// (docs/SOURCES.md), and the constraints a team's own proposal must meet. docs/REFEREE.md
// lists the constraints; the ones VSSReferee leaves open are this project's reading of the rules.
#include <array>
#include <optional>
#include <string>

#include "vsss/sim/field.h"
#include "vsss/sim/referee_command.h"
#include "vsss/sim/world_state.h"

namespace vsss::sim {

// Robot poses in the proposing team's own frame (its goal at -x), indexed by robot id.
using TeamPlacement = std::array<Pose, kRobotsPerTeam>;

// A restart as one team sees it: which restart, whether it is for this team, and the ball's spot,
// all in the team's own frame.
struct RestartView {
  Foul foul = Foul::Kickoff;
  bool ours = false;  // the restart is for this team (kicker); false for the other team
  Vec2 ball;          // m, own frame
  // VSSReferee's tables mirror x between the sides but keep y; the own frame turns both. So a
  // table's y appears as world_y_sign * y in the own frame (+1, or -1 for a team defending +x).
  double world_y_sign = 1.0;
};

// The ball's spot for a restart, in the world frame. `ball_now` picks the goal-kick corner.
Vec2 restartBallSpot(const RefereeCommand& cmd, const FieldModel& field, Team left_team,
                     Vec2 ball_now);

RestartView restartView(const RefereeCommand& cmd, Team team, Team left_team, Vec2 ball_spot);

// VSSReferee's default placement for `view` (own frame).
TeamPlacement defaultPlacement(const RestartView& view, const FieldModel& field);

// Why `placement` (own frame) breaks the restart's constraints, or nullopt if it keeps them.
// Overlaps and the field boundary are checked by World::checkPlacement.
std::optional<std::string> checkRestartConstraints(const RestartView& view,
                                                   const TeamPlacement& placement,
                                                   const FieldModel& field);

}  // namespace vsss::sim
