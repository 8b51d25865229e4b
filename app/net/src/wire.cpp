#include "vsss/net/wire.h"

#include <cmath>

#include "packet.pb.h"
#include "vssref_command.pb.h"
#include "vssref_placement.pb.h"
#include "vsss_lockstep.pb.h"

namespace vsss::net {
namespace {

namespace fm = fira_message;
namespace fs = fira_message::sim_to_ref;
namespace lk = vsss_bt::lockstep;

constexpr double kDegPerRad = 180.0 / sim::kPi;
constexpr std::uint32_t kTagVersion = 1;

VSSRef::Color colorOf(std::optional<sim::Team> t) {
  if (!t) return VSSRef::NONE;
  return *t == sim::Team::Blue ? VSSRef::BLUE : VSSRef::YELLOW;
}
std::optional<sim::Team> teamOfColor(int c) {
  if (c == VSSRef::BLUE) return sim::Team::Blue;
  if (c == VSSRef::YELLOW) return sim::Team::Yellow;
  return std::nullopt;
}
bool isYellow(sim::Team t) {
  return t == sim::Team::Yellow;
}
sim::Team teamOf(bool yellow) {
  return yellow ? sim::Team::Yellow : sim::Team::Blue;
}
sim::Team leftOf(bool blue_on_left) {
  return blue_on_left ? sim::Team::Blue : sim::Team::Yellow;
}

void toProto(const sim::RefereeCommand& c, VSSRef::ref_to_team::VSSRef_Command& m) {
  m.set_foul(static_cast<VSSRef::Foul>(c.foul));
  m.set_teamcolor(colorOf(c.team));
  m.set_foulquadrant(static_cast<VSSRef::Quadrant>(c.quadrant));
  m.set_timestamp(c.half_time);
  m.set_gamehalf(static_cast<VSSRef::Half>(c.half));
}

// False for enum values this side does not know (a newer or broken sender).
bool fromProto(const VSSRef::ref_to_team::VSSRef_Command& m, sim::RefereeCommand& c) {
  if (m.foul() < 0 || m.foul() > 7 || m.foulquadrant() < 0 || m.foulquadrant() > 4 ||
      m.gamehalf() < 0 || m.gamehalf() > 5 || m.teamcolor() < 0 || m.teamcolor() > 2) {
    return false;
  }
  c.foul = static_cast<sim::Foul>(m.foul());
  c.team = teamOfColor(m.teamcolor());
  c.quadrant = static_cast<sim::Quadrant>(m.foulquadrant());
  c.half = static_cast<sim::Half>(m.gamehalf());
  c.half_time = m.timestamp();
  return true;
}

void toProto(const WireFrame& f, const sim::FieldModel& field, fs::Environment& env) {
  env.set_step(f.step_ms);
  fm::Frame* frame = env.mutable_frame();
  if (f.has_ball) {
    fm::Ball* b = frame->mutable_ball();
    b->set_x(f.ball.position.x);
    b->set_y(f.ball.position.y);
    b->set_z(0.0);
    b->set_vx(f.ball.velocity.x);
    b->set_vy(f.ball.velocity.y);
    b->set_vz(0.0);
  }
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      if (!f.present[index(t)][i]) continue;
      const sim::RobotState& r = f.robots[index(t)][i];
      fm::Robot* m = t == sim::Team::Blue ? frame->add_robots_blue() : frame->add_robots_yellow();
      m->set_robot_id(static_cast<std::uint32_t>(i));
      m->set_x(r.pose.position.x);
      m->set_y(r.pose.position.y);
      m->set_orientation(r.pose.heading);
      m->set_vx(r.velocity.x);
      m->set_vy(r.velocity.y);
      m->set_vorientation(r.angular_velocity);
    }
  }
  fm::Field* fld = env.mutable_field();
  fld->set_width(field.width);
  fld->set_length(field.length);
  fld->set_goal_width(field.goal_width);
  fld->set_goal_depth(field.goal_depth);
  fld->set_center_radius(field.centre_circle_radius);
  fld->set_penalty_width(field.goal_area_width);
  fld->set_penalty_depth(field.goal_area_depth);
  fld->set_penalty_point(field.penalty_mark_distance);
  env.set_goals_blue(static_cast<std::uint32_t>(f.goals.blue));
  env.set_goals_yellow(static_cast<std::uint32_t>(f.goals.yellow));
}

WireFrame fromProto(const fs::Environment& env) {
  WireFrame f;
  f.step_ms = env.step();
  const fm::Frame& frame = env.frame();
  f.has_ball = frame.has_ball();
  f.ball.position = {frame.ball().x(), frame.ball().y()};
  f.ball.velocity = {frame.ball().vx(), frame.ball().vy()};
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    const auto& robots = t == sim::Team::Blue ? frame.robots_blue() : frame.robots_yellow();
    for (const fm::Robot& m : robots) {
      if (m.robot_id() >= sim::kRobotsPerTeam) continue;  // a bigger league's robots
      sim::RobotState& r = f.robots[index(t)][m.robot_id()];
      r.pose = {{m.x(), m.y()}, m.orientation()};
      r.velocity = {m.vx(), m.vy()};
      r.angular_velocity = m.vorientation();
      f.present[index(t)][m.robot_id()] = true;
    }
  }
  f.goals.blue = static_cast<int>(env.goals_blue());
  f.goals.yellow = static_cast<int>(env.goals_yellow());
  return f;
}

void toProto(const Seen& s, const sim::FieldModel& field, lk::Seen& m) {
  m.set_tick(static_cast<std::uint64_t>(s.tick));
  m.set_blue_on_left(s.left_team == sim::Team::Blue);
  toProto(s.frame, field, *m.mutable_frame());
  toProto(s.last_command, *m.mutable_last_command());
  m.set_playing(s.playing);
}

bool fromProto(const lk::Seen& m, Seen& s) {
  s.tick = static_cast<std::int64_t>(m.tick());
  s.left_team = leftOf(m.blue_on_left());
  s.frame = fromProto(m.frame());
  s.playing = m.playing();
  return fromProto(m.last_command(), s.last_command);
}

// The bytes of a league message followed by its extension.
template <class League, class Tag>
std::string concat(const League& league, const Tag* tag) {
  std::string out = league.SerializeAsString();
  if (tag) out += tag->SerializeAsString();
  return out;
}

template <class Message>
bool parse(Message& m, const std::string& bytes) {
  return m.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()));
}

}  // namespace

std::optional<double> headingPreimage(const sim::TeamFrame& frame, double target) {
  if (!frame.turned()) return target;
  const double step = 0x1p-53 * 4.0;  // a quarter of ulp(pi) = 2^-51 / 4
  const double candidates[] = {frame.heading(target),
                               target > 0.0 ? target - sim::kPi : target + sim::kPi};
  for (double c : candidates) {
    if (frame.heading(c) == target) return c;
  }
  for (double c : candidates) {
    for (int k = 1; k <= 8; ++k) {
      for (double s : {-1.0, 1.0}) {
        const double x = c + s * k * step;
        if (frame.heading(x) == target) return x;
      }
    }
  }
  return std::nullopt;
}

sim::RefereeView viewOf(const sim::RefereeCommand& c, sim::Team team, sim::Team left_team) {
  const sim::TeamFrame frame(team, left_team);
  const sim::Whose whose = !c.team           ? sim::Whose::Nobody
                           : *c.team == team ? sim::Whose::Us
                                             : sim::Whose::Them;
  return {c.foul, whose, frame.quadrant(c.quadrant), c.half, c.half_time};
}

sim::RefereeCommand commandOf(const sim::RefereeView& v, sim::Team team, sim::Team left_team) {
  const sim::TeamFrame frame(team, left_team);
  sim::RefereeCommand c;
  c.foul = v.foul;
  if (v.team == sim::Whose::Us) c.team = team;
  if (v.team == sim::Whose::Them) c.team = other(team);
  c.quadrant = frame.quadrant(v.quadrant);  // a half turn of quadrants is its own inverse
  c.half = v.half;
  c.half_time = v.half_time;
  return c;
}

std::uint32_t stepMs(std::int64_t tick, double dt) {
  return static_cast<std::uint32_t>(std::floor(static_cast<double>(tick) * dt * 1000.0 + 1e-6));
}

Seen seenFromObservation(const sim::Observation& obs, sim::Team team, sim::Team left_team,
                         int* inexact) {
  const sim::TeamFrame frame(team, left_team);
  Seen s;
  s.tick = obs.tick;
  s.left_team = left_team;
  s.frame.step_ms = stepMs(obs.tick, obs.dt);
  s.frame.has_ball = true;
  s.frame.ball = {frame.point(obs.ball.position), frame.vector(obs.ball.velocity)};
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    for (sim::Team t : {team, other(team)}) {
      const sim::RobotState& own = (t == team ? obs.own : obs.opponents)[i];
      sim::RobotState& r = s.frame.robots[index(t)][i];
      r.pose.position = frame.point(own.pose.position);
      const auto h = headingPreimage(frame, own.pose.heading);
      if (!h && inexact) ++*inexact;
      r.pose.heading = h ? *h : frame.heading(own.pose.heading);
      r.velocity = frame.vector(own.velocity);
      r.angular_velocity = own.angular_velocity;
      s.frame.present[index(t)][i] = true;
    }
  }
  s.frame.goals.of(team) = obs.goals_for;
  s.frame.goals.of(other(team)) = obs.goals_against;
  s.last_command = commandOf(obs.referee, team, left_team);
  s.playing = obs.playing;
  return s;
}

sim::Observation observationFromSeen(const Seen& seen, sim::Team team, double dt,
                                     const sim::FieldModel* field, const sim::RobotModel* robot) {
  const sim::TeamFrame frame(team, seen.left_team);
  sim::Observation o;
  o.tick = seen.tick;
  o.time = static_cast<double>(seen.tick) * dt;  // as the world keeps time
  o.dt = dt;
  o.ball = {frame.point(seen.frame.ball.position), frame.vector(seen.frame.ball.velocity)};
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    for (sim::Team t : {team, other(team)}) {
      sim::RobotState r = seen.frame.robots[index(t)][i];
      r.pose = frame.pose(r.pose);
      r.velocity = frame.vector(r.velocity);
      (t == team ? o.own : o.opponents)[i] = r;
    }
  }
  o.referee = viewOf(seen.last_command, team, seen.left_team);
  o.playing = seen.playing;
  o.goals_for = seen.frame.goals.of(team);
  o.goals_against = seen.frame.goals.of(other(team));
  o.field = field;
  o.robot = robot;
  return o;
}

WireFrame frameOf(const sim::WorldState& s, const sim::Score& referee_score, double dt) {
  WireFrame f;
  f.step_ms = stepMs(s.tick, dt);
  f.has_ball = true;
  f.ball = s.ball;
  for (int t = 0; t < sim::kTeams; ++t) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      f.robots[t][i] = s.robots[t][i];
      f.present[t][i] = s.robots[t][i].enabled;  // FIRASim leaves switched-off robots out
    }
  }
  f.goals = referee_score;
  return f;
}

std::string encodeVision(const WireFrame& f, const sim::FieldModel& field,
                         const std::optional<VisionTag>& tag) {
  fs::Environment env;
  toProto(f, field, env);
  if (!tag) return concat<fs::Environment, lk::VisionTag>(env, nullptr);
  lk::VisionTag t;
  t.set_version(kTagVersion);
  t.set_tick(static_cast<std::uint64_t>(tag->tick));
  t.set_blue_on_left(tag->left_team == sim::Team::Blue);
  t.set_referee_commands(tag->referee_commands);
  t.set_yellow(isYellow(tag->observer));
  t.set_before_game(tag->before_game);
  return concat(env, &t);
}

std::optional<Vision> decodeVision(const std::string& bytes) {
  fs::Environment env;
  lk::VisionTag t;
  if (!parse(env, bytes) || !parse(t, bytes)) return std::nullopt;
  Vision v{fromProto(env), std::nullopt};
  if (t.version() != 0) {
    v.tag = VisionTag{static_cast<std::int64_t>(t.tick()), leftOf(t.blue_on_left()),
                      t.referee_commands(), teamOf(t.yellow()), t.before_game()};
  }
  return v;
}

std::string encodeReferee(const RefereeMessage& m, const sim::FieldModel& field) {
  VSSRef::ref_to_team::VSSRef_Command c;
  toProto(m.command, c);
  if (!m.tag) return concat<VSSRef::ref_to_team::VSSRef_Command, lk::RefereeTag>(c, nullptr);
  lk::RefereeTag t;
  t.set_version(kTagVersion);
  t.set_index(m.tag->index);
  t.set_yellow(isYellow(m.tag->team));
  if (m.tag->seen) toProto(*m.tag->seen, field, *t.mutable_seen());
  if (m.tag->placement) {
    lk::PlacementRequest* p = t.mutable_placement();
    toProto(m.tag->placement->seen, field, *p->mutable_seen());
    p->set_ours(m.tag->placement->ours);
    p->set_ball_x(m.tag->placement->ball.x);
    p->set_ball_y(m.tag->placement->ball.y);
    p->set_foul(static_cast<VSSRef::Foul>(m.tag->placement->foul));
  }
  t.set_game_over(m.tag->game_over);
  return concat(c, &t);
}

std::optional<RefereeMessage> decodeReferee(const std::string& bytes) {
  VSSRef::ref_to_team::VSSRef_Command c;
  lk::RefereeTag t;
  if (!parse(c, bytes) || !parse(t, bytes)) return std::nullopt;
  RefereeMessage m;
  if (!fromProto(c, m.command)) return std::nullopt;
  if (t.version() == 0 || !t.has_seen()) return m;  // a league referee: no extension
  RefereeTag tag;
  tag.index = t.index();
  tag.team = teamOf(t.yellow());
  Seen seen;
  if (!fromProto(t.seen(), seen)) return std::nullopt;
  tag.seen = seen;
  if (t.has_placement()) {
    PlacementRequest p;
    if (!fromProto(t.placement().seen(), p.seen)) return std::nullopt;
    if (t.placement().foul() < 0 || t.placement().foul() > 7) return std::nullopt;
    p.foul = static_cast<sim::Foul>(t.placement().foul());
    p.ours = t.placement().ours();
    p.ball = {t.placement().ball_x(), t.placement().ball_y()};
    tag.placement = p;
  }
  tag.game_over = t.game_over();
  m.tag = tag;
  return m;
}

std::string encodePacket(const WirePacket& p) {
  fs::Packet m;
  if (!p.commands.empty()) {
    fs::Commands* cmds = m.mutable_cmd();
    for (const WireCommand& c : p.commands) {
      fs::Command* x = cmds->add_robot_commands();
      x->set_id(c.id);
      x->set_yellowteam(isYellow(c.team));
      x->set_wheel_left(c.left);
      x->set_wheel_right(c.right);
    }
  }
  if (p.replace) {
    fs::Replacement* r = m.mutable_replace();
    if (p.replace->ball) {
      fs::BallReplacement* b = r->mutable_ball();
      b->set_x(p.replace->ball->position.x);
      b->set_y(p.replace->ball->position.y);
      b->set_vx(p.replace->ball->velocity.x);
      b->set_vy(p.replace->ball->velocity.y);
    }
    for (const WireRobotReplacement& rr : p.replace->robots) {
      fs::RobotReplacement* x = r->add_robots();
      x->mutable_position()->set_robot_id(rr.id);
      x->mutable_position()->set_x(rr.pose.position.x);
      x->mutable_position()->set_y(rr.pose.position.y);
      x->mutable_position()->set_orientation(rr.pose.heading * kDegPerRad);
      x->set_yellowteam(isYellow(rr.team));
      x->set_turnon(rr.turn_on);
    }
  }
  if (!p.tag) return concat<fs::Packet, lk::CommandTag>(m, nullptr);
  lk::CommandTag t;
  t.set_version(kTagVersion);
  t.set_answers_tick(static_cast<std::uint64_t>(p.tag->answers_tick));
  t.set_hello(p.tag->hello);
  return concat(m, &t);
}

std::optional<WirePacket> decodePacket(const std::string& bytes) {
  fs::Packet m;
  lk::CommandTag t;
  if (!parse(m, bytes) || !parse(t, bytes)) return std::nullopt;
  WirePacket p;
  for (const fs::Command& c : m.cmd().robot_commands()) {
    p.commands.push_back({c.id(), teamOf(c.yellowteam()), c.wheel_left(), c.wheel_right()});
  }
  if (m.has_replace()) {
    WireReplacement r;
    if (m.replace().has_ball()) {
      const auto& b = m.replace().ball();
      r.ball = sim::BallState{{b.x(), b.y()}, {b.vx(), b.vy()}};
    }
    for (const fs::RobotReplacement& x : m.replace().robots()) {
      const fm::Robot& pos = x.position();
      r.robots.push_back({pos.robot_id(),
                          teamOf(x.yellowteam()),
                          {{pos.x(), pos.y()}, pos.orientation() / kDegPerRad},
                          x.turnon()});
    }
    p.replace = r;
  }
  if (t.version() != 0) {
    p.tag = CommandTag{static_cast<std::int64_t>(t.answers_tick()), t.hello()};
  }
  return p;
}

WirePlacement placementOf(const sim::TeamPlacement& own, sim::Team team, sim::Team left_team,
                          std::optional<std::uint32_t> answers_index) {
  const sim::TeamFrame frame(team, left_team);
  WirePlacement p;
  p.team = team;
  p.answers_index = answers_index;
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    const sim::Pose world = frame.pose(own[i]);
    p.robots.push_back(
        {static_cast<std::uint32_t>(i), world.position, world.heading * kDegPerRad, world.heading});
  }
  return p;
}

std::string encodePlacement(const WirePlacement& p) {
  VSSRef::team_to_ref::VSSRef_Placement m;
  VSSRef::Frame* f = m.mutable_world();
  f->set_teamcolor(p.team_known ? colorOf(p.team) : VSSRef::NONE);
  bool all_radians = !p.robots.empty();
  for (const WirePlacedRobot& r : p.robots) {
    VSSRef::Robot* x = f->add_robots();
    x->set_robot_id(r.id);
    x->set_x(r.position.x);
    x->set_y(r.position.y);
    x->set_orientation(r.degrees);
    all_radians = all_radians && r.radians.has_value();
  }
  if (!p.answers_index && !all_radians) {
    return concat<VSSRef::team_to_ref::VSSRef_Placement, lk::PlacementTag>(m, nullptr);
  }
  lk::PlacementTag t;
  t.set_version(kTagVersion);
  t.set_answers_index(p.answers_index.value_or(0));
  if (all_radians) {
    for (const WirePlacedRobot& r : p.robots) t.add_orientation_rad(*r.radians);
  }
  return concat(m, &t);
}

std::optional<WirePlacement> decodePlacement(const std::string& bytes) {
  VSSRef::team_to_ref::VSSRef_Placement m;
  lk::PlacementTag t;
  if (!parse(m, bytes) || !parse(t, bytes)) return std::nullopt;
  WirePlacement p;
  const auto team = teamOfColor(m.world().teamcolor());
  p.team_known = team.has_value();
  p.team = team.value_or(sim::Team::Blue);
  const bool radians = t.version() != 0 && t.orientation_rad_size() == m.world().robots_size();
  for (int i = 0; i < m.world().robots_size(); ++i) {
    const VSSRef::Robot& r = m.world().robots(i);
    WirePlacedRobot x{r.robot_id(), {r.x(), r.y()}, r.orientation(), std::nullopt};
    if (radians) x.radians = t.orientation_rad(i);
    p.robots.push_back(x);
  }
  if (t.version() != 0) p.answers_index = t.answers_index();
  return p;
}

std::optional<sim::TeamPlacement> ownPlacement(const WirePlacement& p, sim::Team team,
                                               sim::Team left_team, const sim::RestartView& restart,
                                               const sim::FieldModel& field, std::string* error) {
  if (p.robots.empty()) return std::nullopt;  // the team asks for the referee's default
  const sim::TeamFrame frame(team, left_team);
  sim::TeamPlacement own = sim::defaultPlacement(restart, field);  // for robots not named
  std::array<bool, sim::kRobotsPerTeam> named{};
  for (const WirePlacedRobot& r : p.robots) {
    const bool values = std::isfinite(r.position.x) && std::isfinite(r.position.y) &&
                        std::isfinite(r.degrees) && (!r.radians || std::isfinite(*r.radians));
    if (r.id >= sim::kRobotsPerTeam || named[r.id] || !values) {
      if (error)
        *error = "robot " + std::to_string(r.id) + " is unknown, named twice or not finite";
      return std::nullopt;
    }
    named[r.id] = true;
    double world = sim::wrapAngle(r.degrees * sim::kPi / 180.0);
    // The tag's unrounded radians, when they say the same as the degrees.
    if (r.radians && std::fabs(sim::wrapAngle(*r.radians - world)) < 1e-6) world = *r.radians;
    const auto h = headingPreimage(frame, world);
    own[r.id] = {frame.point(r.position), h ? *h : frame.heading(world)};
  }
  return own;
}

}  // namespace vsss::net
