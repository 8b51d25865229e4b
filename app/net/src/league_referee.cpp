#include "vsss/net/league_referee.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "vsss/sim/placement_rules.h"

namespace vsss::net {
namespace {

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// FIRASim's `step` (ms of simulated time) as control ticks: the nearest tick of `dt` s.
std::int64_t tickOf(std::uint32_t step_ms, double dt) {
  return std::llround(static_cast<double>(step_ms) * 1e-3 / dt);
}

}  // namespace

LeagueReferee::LeagueReferee(const LeagueRefereeOptions& options, std::ostream& log)
    : options_(options),
      log_(log),
      vision_(
          UdpSocket::listen(checkListen(options.vision, options.reach, "--vision"), "--vision")),
      placements_(UdpSocket::listen(checkListen(options.placements, options.reach, "--placements"),
                                    "--placements")),
      out_(UdpSocket::sender(options.reach.other_hosts || options.reach.multicast)),
      world_(options.sim, options.field),
      referee_(options.rules, options.field, options.first_kickoff) {
  for (const Endpoint& e : options.referee) checkReach(e, options.reach, "--referee");
  checkReach(options.commands, options.reach, "--commands");
  world_.setLeftTeam(options.first_left);
}

void LeagueReferee::note(const std::string& text) {
  if (logged_ < 20) log_ << "vsss referee: " << text << "\n";
  if (logged_ == 20) log_ << "vsss referee: further notes are not printed\n";
  ++logged_;
}

bool LeagueReferee::run() {
  double last_frame_wall = wallNow();
  while (!referee_.finished()) {
    waitReadable({&vision_, &placements_}, 0.1);
    Endpoint from;
    while (auto d = placements_.receive(&from)) takePlacement(*d);
    bool framed = false;
    while (auto d = vision_.receive(&from)) {
      const auto v = decodeVision(*d);
      if (!v) {
        ++counters_.malformed;
        note("dropped a datagram on " + options_.vision.str() + " from " + from.str() +
             " that is not a FIRASim Environment");
        continue;
      }
      framed = true;
      takeFrame(v->frame);
      if (referee_.finished()) break;
    }
    if (framed) last_frame_wall = wallNow();
    if (options_.idle_exit > 0 && wallNow() - last_frame_wall > options_.idle_exit) return false;
  }
  return true;
}

void LeagueReferee::takeFrame(const WireFrame& f) {
  const double dt = world_.config().dt;
  const std::int64_t tick = tickOf(f.step_ms, dt);
  if (!started_) {
    started_ = true;
    first_tick_ = tick;
    last_tick_ = 0;
    mirror(f);
    goalOf(f);  // a ball already in a goal is not a goal
    apply(referee_.start(world_.state(), true));
    ++counters_.frames;
    return;
  }
  const std::int64_t target = tick - first_tick_;
  if (target <= last_tick_) {
    ++counters_.old_frames;
    return;
  }
  // Frames lost between: the referee still sees every tick (with the last frame's bodies).
  while (last_tick_ < target) {
    world_.step({});
    ++last_tick_;
    sim::StepEvents events;
    if (last_tick_ == target) {
      mirror(f);
      events.goal = goalOf(f);
    }
    apply(referee_.update(world_, events));
    if (referee_.finished()) break;
  }
  ++counters_.frames;
  submitIfReady(world_.state().time + 1e-9 >= awaiting_until_);
  if (!decisions_.empty() && world_.state().time - last_sent_at_ + 1e-9 >= options_.resend_every &&
      !referee_.finished()) {
    sendCommand(referee_.lastCommand());  // VSSReferee repeats its command
  }
}

void LeagueReferee::mirror(const WireFrame& f) {
  sim::Placement all;
  if (f.has_ball) all.ball = f.ball;
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      if (f.present[index(t)][i]) all.robot(t, i) = f.robots[index(t)][i].pose;
    }
  }
  try {
    world_.place(all);
    return;
  } catch (const std::invalid_argument&) {
    // The placement check is conservative (robots in contact may "overlap"): body by body.
  }
  ++counters_.unmirrored;
  const auto placeOne = [&](const sim::Placement& one, const std::string& what) {
    try {
      world_.place(one);
    } catch (const std::invalid_argument& e) {
      note("a frame's " + what + " could not be mirrored (" + e.what() +
           "): the referee sees where it was");
    }
  };
  if (all.ball) {
    sim::Placement ball;
    ball.ball = all.ball;
    placeOne(ball, "ball");
  }
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      if (!all.robot(t, i)) continue;
      sim::Placement robot;
      robot.robot(t, i) = all.robot(t, i);
      placeOne(robot, std::string(sim::toString(t)) + " robot " + std::to_string(i));
    }
  }
}

// The rule the simulator's world applies (sim/src/world.cpp): a goal when the whole ball is past
// a goal line between the posts, once until the ball is back on the field.
std::optional<sim::Side> LeagueReferee::goalOf(const WireFrame& f) {
  if (!f.has_ball) return std::nullopt;
  const sim::Vec2 p = f.ball.position;
  const double past_line = std::abs(p.x) - options_.field.halfLength();
  if (past_line < 0.0) goal_latched_ = false;
  const bool whole_ball_in =
      past_line > options_.sim.ball.radius && std::abs(p.y) < options_.field.goal_width / 2;
  if (!whole_ball_in || goal_latched_) return std::nullopt;
  goal_latched_ = true;
  return p.x < 0 ? sim::Side::Left : sim::Side::Right;
}

void LeagueReferee::apply(const sim::RefereeStep& step) {
  if (step.swap_sides && options_.swap_at_half) world_.setLeftTeam(other(world_.state().left_team));
  if (step.place) {
    WirePacket packet;
    WireReplacement r;
    r.ball = step.place->ball;
    for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
      for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
        const auto& pose = step.place->robot(t, i);
        if (pose) r.robots.push_back({static_cast<std::uint32_t>(i), t, *pose, true});
      }
    }
    packet.replace = r;
    out_.sendTo(options_.commands, encodePacket(packet));
    ++counters_.replacements;
    try {
      world_.place(*step.place);
    } catch (const std::invalid_argument&) {
      ++counters_.unmirrored;  // the next frame says where the bodies are
    }
  }
  if (world_.state().score != referee_.score()) world_.setScore(referee_.score());
  for (const sim::RefereeCommand& c : step.commands) {
    decisions_.push_back({world_.state().tick, c});
    sendCommand(c);
  }
  if (step.wants_placements) {
    awaiting_ = true;
    awaiting_until_ = world_.state().time + options_.placement_wait;
    proposals_ = {};
    answered_ = {};
  }
}

void LeagueReferee::sendCommand(const sim::RefereeCommand& c) {
  const std::string bytes = encodeReferee(RefereeMessage{c, std::nullopt}, options_.field);
  for (const Endpoint& e : options_.referee) out_.sendTo(e, bytes);
  ++counters_.commands_sent;
  last_sent_at_ = world_.state().time;
}

void LeagueReferee::takePlacement(const std::string& bytes) {
  const auto p = decodePlacement(bytes);
  if (!p) {
    ++counters_.malformed;
    note("dropped a datagram on " + options_.placements.str() + " that is not a VSSRef_Placement");
    return;
  }
  if (!awaiting_ || !p->team_known || answered_[index(p->team)]) {
    ++counters_.late_placements;
    return;
  }
  const sim::Team t = p->team;
  const sim::WorldState& s = world_.state();
  const sim::RefereeCommand& restart = referee_.currentRestart();
  const sim::RestartView view =
      sim::restartView(restart, t, s.left_team,
                       sim::restartBallSpot(restart, options_.field, s.left_team, s.ball.position));
  std::string error;
  proposals_[index(t)] = ownPlacement(*p, t, s.left_team, view, options_.field, &error);
  if (!error.empty()) {
    ++counters_.bad_placements;
    note(std::string("a placement from the ") + std::string(sim::toString(t)) + " team: " + error +
         " (the referee's default is used)");
  }
  answered_[index(t)] = true;
  ++counters_.placements;
  submitIfReady(false);
}

void LeagueReferee::submitIfReady(bool deadline_passed) {
  if (!awaiting_) return;
  if (!deadline_passed && !(answered_[0] && answered_[1])) return;
  awaiting_ = false;
  // Too late once the referee has placed (it used its default placement then).
  if (referee_.phase() == sim::Phase::Placing) referee_.submitPlacements(world_, proposals_);
}

}  // namespace vsss::net
