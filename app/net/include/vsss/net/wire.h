#pragma once
// The league's messages <-> the simulator's types. Everything on the wire is in the world frame
// (FIRASim: field centre origin, metres, radians; VSSReferee placements in degrees); the
// simulator's policies see their own frame (sim/team_frame.h). Each decode returns nullopt for
// bytes that are not the message, and never throws.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsss/sim/field.h"
#include "vsss/sim/placement_rules.h"
#include "vsss/sim/referee_command.h"
#include "vsss/sim/team_frame.h"
#include "vsss/sim/team_policy.h"
#include "vsss/sim/world_state.h"

namespace vsss::net {

// One vision frame in the world frame, as an Environment carries it.
struct WireFrame {
  std::uint32_t step_ms = 0;  // FIRASim's `step`: ms of simulated time
  sim::BallState ball;
  std::array<sim::TeamRobots, sim::kTeams> robots{};  // [team][id]
  std::array<std::array<bool, sim::kRobotsPerTeam>, sim::kTeams> present{};
  bool has_ball = false;
  sim::Score goals;
};

// What one team saw at one moment: vsss-bt's lockstep extension (proto/vsss_lockstep.proto).
struct Seen {
  std::int64_t tick = 0;
  sim::Team left_team = sim::Team::Blue;
  WireFrame frame;
  sim::RefereeCommand last_command;
  bool playing = false;
};

// ---- observations <-> frames ----
// The world-frame frame an observation of `team` was made from. Headings are chosen so that
// turning them into the team's frame again gives the observation's bits exactly; `inexact`
// counts the headings for which no such value was found (none are expected).
Seen seenFromObservation(const sim::Observation& obs, sim::Team team, sim::Team left_team,
                         int* inexact = nullptr);
// The observation `team` makes of `seen`, exactly as sim::Match builds one (wheel speeds and
// switched-off robots are not on the wire: zero and on). `dt` is s per tick.
sim::Observation observationFromSeen(const Seen& seen, sim::Team team, double dt,
                                     const sim::FieldModel* field, const sim::RobotModel* robot);
// A heading h with frame.heading(h) == target bit for bit, when one is found near the obvious
// candidate (TeamFrame's half turn is its own inverse only up to rounding).
std::optional<double> headingPreimage(const sim::TeamFrame& frame, double target);
// The referee view of a world-frame command for `team`, as sim::Match gives it.
sim::RefereeView viewOf(const sim::RefereeCommand& c, sim::Team team, sim::Team left_team);
sim::RefereeCommand commandOf(const sim::RefereeView& v, sim::Team team, sim::Team left_team);

// ---- vision: Environment (+ VisionTag) ----
struct VisionTag {
  std::int64_t tick = 0;
  sim::Team left_team = sim::Team::Blue;
  std::uint32_t referee_commands = 0;
  sim::Team observer = sim::Team::Blue;
  bool before_game = false;  // the server waits for the teams (answer with a hello)
};
struct Vision {
  WireFrame frame;
  std::optional<VisionTag> tag;
};
std::uint32_t stepMs(std::int64_t tick, double dt);
WireFrame frameOf(const sim::WorldState& s, const sim::Score& referee_score, double dt);
std::string encodeVision(const WireFrame& f, const sim::FieldModel& field,
                         const std::optional<VisionTag>& tag);
std::optional<Vision> decodeVision(const std::string& bytes);

// ---- referee: VSSRef_Command (+ RefereeTag) ----
struct PlacementRequest {
  Seen seen;
  sim::Foul foul = sim::Foul::Kickoff;
  bool ours = false;
  sim::Vec2 ball;  // world frame
};
struct RefereeTag {
  std::uint32_t index = 0;
  sim::Team team = sim::Team::Blue;
  std::optional<Seen> seen;
  std::optional<PlacementRequest> placement;
  bool game_over = false;
};
struct RefereeMessage {
  sim::RefereeCommand command;
  std::optional<RefereeTag> tag;
};
std::string encodeReferee(const RefereeMessage& m, const sim::FieldModel& field);
std::optional<RefereeMessage> decodeReferee(const std::string& bytes);

// ---- commands: Packet (+ CommandTag) ----
struct WireCommand {
  std::uint32_t id = 0;
  sim::Team team = sim::Team::Blue;
  double left = 0.0;   // rad/s
  double right = 0.0;  // rad/s
};
struct WireRobotReplacement {
  std::uint32_t id = 0;
  sim::Team team = sim::Team::Blue;
  sim::Pose pose;  // world frame, heading converted from degrees
  bool turn_on = true;
};
struct WireReplacement {
  std::optional<sim::BallState> ball;
  std::vector<WireRobotReplacement> robots;
};
struct CommandTag {
  std::int64_t answers_tick = 0;
  bool hello = false;
};
struct WirePacket {
  std::vector<WireCommand> commands;
  std::optional<WireReplacement> replace;
  std::optional<CommandTag> tag;
};
std::string encodePacket(const WirePacket& p);
std::optional<WirePacket> decodePacket(const std::string& bytes);

// ---- placements: VSSRef_Placement (+ PlacementTag) ----
struct WirePlacedRobot {
  std::uint32_t id = 0;
  sim::Vec2 position;  // world frame
  double degrees = 0.0;
  std::optional<double> radians;  // the tag's unrounded orientation, when sent
};
struct WirePlacement {
  sim::Team team = sim::Team::Blue;
  bool team_known = true;  // false for Color NONE
  std::vector<WirePlacedRobot> robots;
  std::optional<std::uint32_t> answers_index;
};
// A team's own-frame proposal as a placement message (world frame, degrees, tagged radians).
WirePlacement placementOf(const sim::TeamPlacement& own, sim::Team team, sim::Team left_team,
                          std::optional<std::uint32_t> answers_index);
std::string encodePlacement(const WirePlacement& p);
// A placement message as `team`'s own-frame proposal for `restart`: robots it does not name get
// the referee's default; nullopt when it names none (the team asks for the default) or when a
// robot is unknown, named twice or not finite (then `error` says which).
std::optional<sim::TeamPlacement> ownPlacement(const WirePlacement& p, sim::Team team,
                                               sim::Team left_team, const sim::RestartView& restart,
                                               const sim::FieldModel& field, std::string* error);
std::optional<WirePlacement> decodePlacement(const std::string& bytes);

}  // namespace vsss::net
