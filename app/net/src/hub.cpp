#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "vsss/net/server.h"
#include "vsss/sim/team_frame.h"

namespace vsss::net {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

bool finite(double v) {
  return std::isfinite(v);
}

const char* name(sim::Team t) {
  return t == sim::Team::Blue ? "blue" : "yellow";
}

}  // namespace

Hub::Hub(const ServeOptions& options, std::array<bool, sim::kTeams> remote,
         const sim::FieldModel& field, std::ostream& log)
    : options_(options),
      field_(field),
      log_(log),
      commands_(UdpSocket::listen(checkListen(options.commands, options.reach, "--commands"),
                                  "--commands")),
      placements_(UdpSocket::listen(checkListen(options.placements, options.reach, "--placements"),
                                    "--placements")),
      out_(UdpSocket::sender(options.reach.other_hosts || options.reach.multicast)) {
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    links_[index(t)].remote = remote[index(t)];
    if (!remote[index(t)]) continue;
    const std::string team = name(t);
    checkReach(options.vision[index(t)], options.reach, "--" + team + "-vision");
    checkReach(options.referee[index(t)], options.reach, "--" + team + "-referee");
  }
  for (const Endpoint& e : options.spectators) checkReach(e, options.reach, "--vision");
  // Both teams remote with one vision destination: one program drives both (as a FIRASim client
  // may), over one stream of untagged frames (two programs cannot listen on one unicast port).
  one_client_ = oneClient(options, remote);
  if (one_client_ && options.referee[0] != options.referee[1]) {
    throw std::invalid_argument(
        "--blue-vision and --yellow-vision are both " + options.vision[0].str() +
        " (one client drives both teams) but --blue-referee and --yellow-referee differ: give "
        "them the same port, or each team its own vision port");
  }
  if (remote[0] && remote[1] && !one_client_) {
    if (options.referee[0] == options.referee[1] && !options.referee[0].multicast()) {
      throw std::invalid_argument("--blue-referee and --yellow-referee are both " +
                                  options.referee[0].str() +
                                  ": give each remote team its own port");
    }
  }
}

bool Hub::oneClient(const ServeOptions& options, std::array<bool, sim::kTeams> remote) {
  return remote[0] && remote[1] && options.vision[0] == options.vision[1] &&
         !options.vision[0].multicast();
}

sim::Team Hub::leftTeam() const {
  return match_ ? match_->world().state().left_team : options_.first_left;
}

void Hub::send(const Endpoint& to, const std::string& bytes) {
  out_.sendTo(to, bytes);
}

void Hub::note(const std::string& text) {
  if (logged_ < options_.log_limit) {
    log_ << "vsss serve: " << text << "\n";
  } else if (logged_ == options_.log_limit) {
    log_ << "vsss serve: further drops and timeouts are counted, not printed\n";
  }
  ++logged_;
}

void Hub::drop(const std::string& what, std::int64_t& counter) {
  ++counter;
  note("dropped " + what);
}

bool Hub::waitForTeams(const sim::WorldState& before) {
  const auto start = Clock::now();
  constexpr double kFramePeriod = 1.0 / 60.0;  // s of wall time between frames while waiting
  const WireFrame frame = frameOf(before, sim::Score{}, kFramePeriod);
  const std::string spectator = encodeVision(frame, field_, std::nullopt);
  std::array<std::string, sim::kTeams> tagged;
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    tagged[index(t)] = encodeVision(frame, field_, VisionTag{0, before.left_team, 0, t, true});
  }
  double next_frame = 0.0;
  for (;;) {
    bool all = true;
    for (const Link& l : links_) all = all && (!l.remote || l.heard);
    if (all) return true;
    const double waited = since(start);
    const double left = options_.connect_timeout - waited;
    if (left <= 0) break;
    if (waited >= next_frame) {  // FIRASim streams from the start: listen-first clients work
      for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
        if (one_client_ && t == sim::Team::Yellow) break;  // one stream for both teams
        if (links_[index(t)].remote) {
          send(options_.vision[index(t)], one_client_ ? spectator : tagged[index(t)]);
        }
      }
      for (const Endpoint& e : options_.spectators) send(e, spectator);
      next_frame += kFramePeriod;
    }
    pump(std::max(0.0, std::min(left, next_frame - waited)));
  }
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    if (links_[index(t)].remote && !links_[index(t)].heard) {
      log_ << "vsss serve: nothing heard from the " << name(t) << " team in "
           << options_.connect_timeout << " s; starting anyway\n";
    }
  }
  return false;
}

void Hub::attach(const sim::Match* match) {
  match_ = match;
  for (Link& l : links_) {
    l.last_heard = match ? match->world().state().time : 0.0;
    l.waited = 0.0;
  }
}

double Hub::silence(const Link& l) const {
  return std::max(now_ - l.last_heard, l.waited);
}

bool Hub::fromPeer(sim::Team t, const Endpoint& from, const char* what) {
  TeamLinkCounters& c = counters_.team[index(t)];
  if (!c.peer) {
    c.peer = from;
    log_ << "vsss serve: the " << name(t) << " team is " << from.str() << " (its first " << what
         << "); packets for it from other addresses are dropped\n";
    return true;
  }
  const bool placement = std::string_view(what) == "placement";
  if (from == *c.peer) {
    if (placement && !c.placement_peer) c.placement_peer = from;  // it places from here too
    return true;
  }
  // Team software may answer the referee from another socket than it commands from: unless the
  // team has placed from its own address, the first placement from another address is taken as
  // the team's, and from then on only that one.
  if (placement) {
    if (!c.placement_peer) {
      c.placement_peer = from;
      log_ << "vsss serve: the " << name(t) << " team places from " << from.str()
           << " (it commands from " << c.peer->str() << ")\n";
      return true;
    }
    if (from == *c.placement_peer) return true;
  }
  if (!c.first_stranger) {
    c.first_stranger = from;
    log_ << "vsss serve: dropped a " << what << " for the " << name(t) << " team from "
         << from.str() << ": the team is " << c.peer->str()
         << " (another program on these ports?); later ones are counted\n";
  }
  ++c.strangers;
  return false;
}

void Hub::pump(double timeout_s) {
  const auto ready = waitReadable({&commands_, &placements_}, timeout_s);
  if (ready.empty()) return;
  Endpoint from;
  while (auto d = commands_.receive(&from)) takePacket(*d, from);
  while (auto d = placements_.receive(&from)) takePlacement(*d, from);
}

void Hub::takePacket(const std::string& bytes, const Endpoint& from) {
  ++counters_.datagrams;
  const auto packet = decodePacket(bytes);
  if (!packet) {
    drop("a datagram on " + options_.commands.str() + " from " + from.str() + " that is not a " +
             "FIRASim Packet (" + std::to_string(bytes.size()) + " bytes)",
         counters_.malformed);
    return;
  }
  std::array<std::vector<WireCommand>, sim::kTeams> valid;
  for (const WireCommand& c : packet->commands) {
    const std::string who = std::string(name(c.team)) + " robot " + std::to_string(c.id);
    if (c.id >= sim::kRobotsPerTeam) {
      drop("a command for " + who + ": robot ids are 0-2", counters_.unknown_robot);
    } else if (!links_[index(c.team)].remote) {
      drop("a command for " + who + ": the " + name(c.team) + " team is not remote",
           counters_.wrong_team);
    } else if (!finite(c.left) || !finite(c.right) || std::fabs(c.left) > kMaxWheelCommand ||
               std::fabs(c.right) > kMaxWheelCommand) {
      drop("a command for " + who + ": wheel speeds " + std::to_string(c.left) + ", " +
               std::to_string(c.right) + " rad/s are not finite numbers within +-" +
               std::to_string(static_cast<int>(kMaxWheelCommand)),
           counters_.bad_wheel_speed);
    } else {
      valid[index(c.team)].push_back(c);
    }
  }
  if (one_client_) {
    takeOneClientPacket(*packet, valid, from);
    return;
  }
  for (int t = 0; t < sim::kTeams; ++t) {
    if (valid[t].empty()) continue;
    if (!fromPeer(static_cast<sim::Team>(t), from, "packet")) continue;
    Link& l = links_[t];
    l.heard = true;
    l.waited = 0.0;
    if (!match_ || (packet->tag && packet->tag->hello)) continue;  // before the game
    if (packet->tag && l.last_answer_tick >= 0 && packet->tag->answers_tick <= l.last_answer_tick) {
      if (packet->tag->answers_tick < l.last_answer_tick) ++counters_.team[t].stale_packets;
      continue;  // a duplicate, or overtaken by a newer answer
    }
    for (const WireCommand& c : valid[t]) l.in_force[c.id] = {c.left, c.right};
    ++counters_.team[t].command_packets;
    l.last_heard = now_;
    l.stopped = false;
    if (packet->tag) l.last_answer_tick = packet->tag->answers_tick;
    if (l.waiting_tick >= 0 && (!packet->tag || packet->tag->answers_tick == l.waiting_tick)) {
      l.answered = true;
    }
  }
  if (packet->replace) replacements_.push_back(*packet->replace);
}

void Hub::takeOneClientPacket(const WirePacket& packet,
                              const std::array<std::vector<WireCommand>, sim::kTeams>& valid,
                              const Endpoint& from) {
  // One program for both teams: any packet from it (commands for either team, a replacement)
  // says it is there and answers the frame both teams wait for.
  if (!fromPeer(sim::Team::Blue, from, "packet") || !fromPeer(sim::Team::Yellow, from, "packet")) {
    return;
  }
  for (int t = 0; t < sim::kTeams; ++t) {
    Link& l = links_[t];
    l.heard = true;
    l.waited = 0.0;
    if (!match_) continue;  // before the game
    for (const WireCommand& c : valid[t]) l.in_force[c.id] = {c.left, c.right};
    if (!valid[t].empty()) ++counters_.team[t].command_packets;
    l.last_heard = now_;
    l.stopped = false;
    if (l.waiting_tick >= 0) l.answered = true;
  }
  if (packet.replace) replacements_.push_back(*packet.replace);
}

void Hub::takePlacement(const std::string& bytes, const Endpoint& from) {
  ++counters_.datagrams;
  const auto p = decodePlacement(bytes);
  if (!p) {
    drop("a datagram on " + options_.placements.str() + " from " + from.str() +
             " that is not a VSSRef_Placement (" + std::to_string(bytes.size()) + " bytes)",
         counters_.malformed);
    return;
  }
  if (!p->team_known || !links_[index(p->team)].remote) {
    drop("a placement from " + from.str() + " for " +
             (p->team_known ? std::string("the ") + name(p->team) + " team, which is not remote"
                            : std::string("teamColor NONE")),
         counters_.wrong_team);
    return;
  }
  if (!fromPeer(p->team, from, "placement")) return;
  Link& l = links_[index(p->team)];
  l.heard = true;
  l.waited = 0.0;
  if (!l.awaiting_placement || (p->answers_index && *p->answers_index != l.placement_index)) {
    ++counters_.team[index(p->team)].late_placements;
    return;
  }
  l.placement_reply = *p;
}

void Hub::onReferee(sim::Team t, const sim::RefereeView& view, const sim::Observation& obs) {
  now_ = obs.time;
  const sim::Team left = leftTeam();
  links_[index(t)].queue.push_back(
      {commandOf(view, t, left), seenFromObservation(obs, t, left, &counters_.inexact_headings)});
}

void Hub::flushReferee(sim::Team t, const std::optional<PlacementRequest>& request,
                       bool game_over) {
  Link& l = links_[index(t)];
  if (l.queue.empty()) {
    if (!(request || game_over) || !l.last_sent) return;
    l.queue.push_back(*l.last_sent);  // the request rides on a copy of the last command
  }
  if (one_client_) {  // league datagrams, once for both teams (blue's queue sends them)
    if (t == sim::Team::Blue) {
      for (const Queued& q : l.queue) {
        const std::string bytes = encodeReferee(RefereeMessage{q.command, std::nullopt}, field_);
        send(options_.referee[index(t)], bytes);
        l.unacked.push_back(bytes);
      }
    }
    l.last_sent = l.queue.back();
    l.queue.clear();
    return;
  }
  for (std::size_t i = 0; i < l.queue.size(); ++i) {
    const bool last = i + 1 == l.queue.size();
    RefereeMessage m{l.queue[i].command, RefereeTag{}};
    m.tag->index = l.referee_sent++;
    m.tag->team = t;
    m.tag->seen = l.queue[i].seen;
    if (last && request) {
      m.tag->placement = request;
      l.placement_index = m.tag->index;
    }
    m.tag->game_over = last && game_over;
    const std::string bytes = encodeReferee(m, field_);
    send(options_.referee[index(t)], bytes);
    l.unacked.push_back(bytes);
  }
  l.last_sent = l.queue.back();
  l.queue.clear();
}

void Hub::resend(sim::Team t, bool with_vision) {
  Link& l = links_[index(t)];
  for (const std::string& d : l.unacked) send(options_.referee[index(t)], d);
  if (with_vision && !l.last_vision.empty()) send(options_.vision[index(t)], l.last_vision);
  ++counters_.team[index(t)].resends;
}

std::optional<sim::TeamPlacement> Hub::placement(sim::Team t, const sim::RestartView& restart,
                                                 const sim::Observation& obs) {
  now_ = obs.time;
  Link& l = links_[index(t)];
  const sim::Team left = leftTeam();
  const sim::TeamFrame frame(t, left);
  PlacementRequest request{seenFromObservation(obs, t, left, &counters_.inexact_headings),
                           restart.foul, restart.ours, frame.point(restart.ball)};
  // One client for both teams: blue's request was yellow's too, and yellow's answer may be here.
  const bool shared = one_client_ && t == sim::Team::Yellow && shared_request_tick_ == obs.tick;
  if (!shared) {
    pump(0);  // anything already waiting is not the answer to this request
    l.awaiting_placement = true;
    l.placement_reply.reset();
    if (one_client_) {
      Link& y = links_[index(sim::Team::Yellow)];
      y.awaiting_placement = true;
      y.placement_reply.reset();
      shared_request_tick_ = obs.tick;
      flushReferee(sim::Team::Blue, request, false);
      links_[index(sim::Team::Yellow)].queue.clear();
    } else {
      flushReferee(t, request, false);
    }
  }

  // A silent team costs at most its command timeout, placements included: a stopped team is
  // not waited for (the request is sent: a team that comes back answers the next one).
  double budget = l.stopped ? 0.0 : options_.placement_timeout;
  if (options_.command_timeout) {
    budget = std::min(budget, std::max(0.0, *options_.command_timeout - silence(l)));
  }
  const auto start = Clock::now();
  double next_resend = options_.resend_interval;
  while (!l.placement_reply) {
    const double waited = since(start);
    if (waited >= budget) break;
    if (waited >= next_resend) {
      resend(t, false);
      next_resend += options_.resend_interval;
    }
    pump(std::min(budget, next_resend) - waited);
  }
  if (budget < options_.placement_timeout) pump(0);  // an answer already here still counts
  l.awaiting_placement = false;
  if (!l.placement_reply) {
    l.waited += since(start);
    ++counters_.team[index(t)].placement_timeouts;
    note(std::string("no placement from the ") + name(t) + " team within " +
         std::to_string(budget) + " s: it gets the referee's default");
    return std::nullopt;
  }
  ++counters_.team[index(t)].placements_received;
  return ownPlacement(t, *l.placement_reply, restart);
}

std::optional<sim::TeamPlacement> Hub::ownPlacement(sim::Team t, const WirePlacement& p,
                                                    const sim::RestartView& restart) {
  std::string error;
  auto own = net::ownPlacement(p, t, leftTeam(), restart, field_, &error);
  if (!error.empty()) {
    drop(std::string("a placement from the ") + name(t) + " team: " + error,
         counters_.bad_placement);
  }
  return own;
}

sim::TeamCommands Hub::frame(sim::Team t, const sim::Observation& obs) {
  now_ = obs.time;
  Link& l = links_[index(t)];
  TeamLinkCounters& c = counters_.team[index(t)];
  const sim::Team left = leftTeam();
  flushReferee(t, std::nullopt, false);
  pump(0);  // late and stale datagrams first: they are not this frame's answer

  // One client: one untagged frame of the true state per tick (as FIRASim sends), sent and
  // waited for with blue's turn; yellow's turn only applies its commands.
  const bool shared_turn = one_client_ && t == sim::Team::Yellow;
  if (one_client_ && !shared_turn) {
    l.last_vision =
        encodeVision(match_ ? frameOf(match_->world().state(), match_->referee().score(), obs.dt)
                            : seenFromObservation(obs, t, left, &counters_.inexact_headings).frame,
                     field_, std::nullopt);
    send(options_.vision[index(t)], l.last_vision);
    ++c.frames_sent;
  } else if (!one_client_) {
    const Seen seen = seenFromObservation(obs, t, left, &counters_.inexact_headings);
    l.last_vision = encodeVision(seen.frame, field_, VisionTag{obs.tick, left, l.referee_sent, t});
    send(options_.vision[index(t)], l.last_vision);
    ++c.frames_sent;
  }
  const bool wait = one_client_ ? !shared_turn && !(l.stopped && links_[1].stopped) : !l.stopped;

  if (shared_turn) {
    pump(0);
  } else if (!options_.realtime && wait) {
    l.waiting_tick = obs.tick;
    l.answered = false;
    const auto start = Clock::now();
    // A silent team costs at most its command timeout in all, not a frame timeout per tick.
    double budget = options_.frame_timeout;
    if (options_.command_timeout) {
      budget = std::min(budget, std::max(0.0, *options_.command_timeout - silence(l)) + 1e-3);
    }
    double next_resend = options_.resend_interval;
    while (!l.answered) {
      const double waited = since(start);
      if (waited >= budget) break;
      if (waited >= next_resend) {
        resend(t, true);
        next_resend += options_.resend_interval;
      }
      pump(std::min(budget, next_resend) - waited);
    }
    l.waiting_tick = -1;
    if (!l.answered) {
      l.waited += since(start);
      ++c.frame_timeouts;
      note(std::string("no commands from the ") + name(t) + " team for tick " +
           std::to_string(obs.tick) + " within " + std::to_string(budget) +
           " s: its last commands stay in force");
    } else {
      l.unacked.clear();
    }
  } else {
    pump(0);
    l.unacked.clear();
  }

  const double quiet = silence(l);
  if (options_.give_up && quiet > *options_.give_up && !counters_.gave_up) {
    counters_.gave_up = t;
    counters_.gave_up_after = quiet;
    log_ << "vsss serve: the " << name(t) << " team has sent nothing for " << quiet
         << " s (--give-up " << *options_.give_up << "): the game is abandoned\n";
  }
  if (options_.command_timeout && quiet > *options_.command_timeout + 1e-9) {
    if (!l.stopped) {
      log_ << "vsss serve: the " << name(t) << " team has sent no commands for " << quiet
           << " s (--command-timeout " << *options_.command_timeout
           << "): its robots stop and the game goes on without waiting for it\n";
      ++c.stops;
    }
    l.stopped = true;
    ++c.stopped_ticks;
    return {};
  }
  return l.in_force;
}

void Hub::applyReplacement(sim::Match& match, const WireReplacement& r) {
  if (!options_.replacement_free) {
    drop("a replacement: the automatic referee places the bodies (placements go to " +
             options_.placements.str() + "); run with --referee none to move them",
         counters_.replacements_refused);
    return;
  }
  sim::Placement p;
  if (r.ball) {
    const sim::BallState& b = *r.ball;
    if (!finite(b.position.x) || !finite(b.position.y) || !finite(b.velocity.x) ||
        !finite(b.velocity.y)) {
      drop("a replacement: the ball's values are not finite", counters_.replacements_invalid);
      return;
    }
    p.ball = b;
  }
  for (const WireRobotReplacement& x : r.robots) {
    if (x.id >= sim::kRobotsPerTeam || !finite(x.pose.position.x) || !finite(x.pose.position.y) ||
        !finite(x.pose.heading)) {
      drop("a replacement: robot " + std::to_string(x.id) + " is unknown or not finite",
           counters_.replacements_invalid);
      return;
    }
    p.robot(x.team, static_cast<int>(x.id)) =
        sim::Pose{x.pose.position, sim::wrapAngle(x.pose.heading)};
  }
  if (const auto why = match.world().checkPlacement(p)) {
    drop("a replacement: " + *why, counters_.replacements_invalid);
    return;
  }
  match.world().place(p);
  for (const WireRobotReplacement& x : r.robots) {
    match.world().setRobotEnabled(x.team, static_cast<int>(x.id), x.turn_on);
  }
  ++counters_.replacements_applied;
}

void Hub::beforeStep(sim::Match& match) {
  pump(0);
  for (const WireReplacement& r : replacements_) applyReplacement(match, r);
  replacements_.clear();
  if (options_.spectators.empty()) return;
  const std::string bytes =
      encodeVision(frameOf(match.world().state(), match.referee().score(), match.config().sim.dt),
                   field_, std::nullopt);
  for (const Endpoint& e : options_.spectators) send(e, bytes);
}

void Hub::finish() {
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    if (!links_[index(t)].remote) continue;
    links_[index(t)].unacked.clear();
    flushReferee(t, std::nullopt, true);
  }
  // Twice more, in case one was lost: clients leave on the first they get.
  for (int k = 0; k < 2; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
      if (links_[index(t)].remote) resend(t, false);
    }
  }
}

ServeRun serveMatch(sim::Match& match, Hub& hub) {
  hub.attach(&match);
  ServeRun run;
  const double dt = match.config().sim.dt;
  const auto begin = Clock::now();
  auto origin = begin;  // wall time of frame 0 (moved on after a long stall)
  const auto frameTime = [&](std::int64_t k) {
    return origin + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(static_cast<double>(k) * dt));
  };
  while (!match.finished() && !hub.gaveUp()) {
    if (hub.options().realtime) {
      const auto due = frameTime(run.frames);
      const auto now = Clock::now();
      if (now < due) {
        std::this_thread::sleep_until(due);
      } else if (now - due > std::chrono::duration<double>(dt)) {
        ++run.late_frames;
        // Far behind (a long wait for a placement): start the count again from now rather
        // than sending a burst of frames.
        if (now - due > std::chrono::milliseconds(250)) {
          origin += std::chrono::duration_cast<Clock::duration>(now - due);
        }
      }
    }
    hub.beforeStep(match);
    match.step();
    ++run.frames;
  }
  hub.finish();
  run.wall_s = since(begin);
  run.result = match.result();
  return run;
}

}  // namespace vsss::net
