#include <chrono>
#include <cmath>

#include "vsss/net/client.h"

namespace vsss::net {
namespace {

using Clock = std::chrono::steady_clock;

double wallNow() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

bool sameCommand(const sim::RefereeCommand& a, const sim::RefereeCommand& b) {
  return a.foul == b.foul && a.team == b.team && a.quadrant == b.quadrant && a.half == b.half;
}

}  // namespace

bool swappedHalf(sim::Half h) {
  return h == sim::Half::Second || h == sim::Half::OvertimeSecond;
}

bool lastHalf(sim::Half h) {
  return h == sim::Half::Second || h == sim::Half::OvertimeSecond ||
         h == sim::Half::PenaltyShootouts;
}

PlayClient::PlayClient(const PlayOptions& options, std::unique_ptr<sim::TeamPolicy> policy,
                       std::ostream& log)
    : options_(options),
      policy_(std::move(policy)),
      log_(log),
      vision_(
          UdpSocket::listen(checkListen(options.vision, options.reach, "--vision"), "--vision")),
      referee_(
          UdpSocket::listen(checkListen(options.referee, options.reach, "--referee"), "--referee")),
      out_(UdpSocket::sender(options.reach.other_hosts || options.reach.multicast)) {
  checkReach(options.commands, options.reach, "--commands");
  checkReach(options.placements, options.reach, "--placements");
}

void PlayClient::note(const std::string& text) {
  if (logged_ < options_.log_limit) log_ << "vsss play: " << text << "\n";
  if (logged_ == options_.log_limit) log_ << "vsss play: further notes are not printed\n";
  ++logged_;
}

void PlayClient::sendCommands(const sim::TeamCommands& c, std::optional<CommandTag> tag) {
  WirePacket p;
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    p.commands.push_back({static_cast<std::uint32_t>(i), options_.team, c[i].left, c[i].right});
  }
  p.tag = tag;
  last_answer_ = encodePacket(p);
  out_.sendTo(options_.commands, last_answer_);
}

sim::Team PlayClient::leagueLeftTeam() const {
  sim::Team kickoff_left = sim::Team::Blue;  // SideRule::Auto
  if (options_.side == SideRule::Left) kickoff_left = options_.team;
  if (options_.side == SideRule::Right) kickoff_left = other(options_.team);
  const bool swapped = options_.swap_at_half && swappedHalf(last_command_.half);
  return swapped ? other(kickoff_left) : kickoff_left;
}

void PlayClient::noteSender(const Endpoint& from, std::optional<Endpoint>& first,
                            const char* what) {
  if (!first) {
    first = from;
    note(std::string(what) + " from " + from.str());
  } else if (from != *first) {
    if (counters_.strangers == 0) {
      note(std::string(what) + " also from " + from.str() + " (first from " + first->str() +
           "): another program sends to this port");
    }
    ++counters_.strangers;
  }
}

void PlayClient::answerPlacement(const sim::RestartView& view, const sim::Observation& obs,
                                 sim::Team left, std::optional<std::uint32_t> index) {
  const auto proposal = policy_->proposePlacement(view, obs);
  WirePlacement p;
  if (proposal) {
    p = placementOf(*proposal, options_.team, left, index);
  } else {  // no robots: the referee's default
    p.team = options_.team;
    p.answers_index = index;
  }
  const std::string bytes = encodePlacement(p);
  out_.sendTo(options_.placements, bytes);
  if (index) placement_replies_[*index] = bytes;
  ++counters_.placements_sent;
}

void PlayClient::processTagged(const RefereeMessage& m) {
  const RefereeTag& tag = *m.tag;
  last_command_ = m.command;
  referee_heard_ = true;
  const Seen& seen = *tag.seen;
  const sim::Observation obs =
      observationFromSeen(seen, options_.team, options_.dt, &options_.field, &options_.robot);
  policy_->onReferee(viewOf(m.command, options_.team, seen.left_team), obs);
  ++counters_.referee_commands;
  if (tag.placement) {
    const PlacementRequest& r = *tag.placement;
    sim::RefereeCommand restart;
    restart.foul = r.foul;
    restart.team = r.ours ? options_.team : other(options_.team);
    const sim::RestartView view =
        sim::restartView(restart, options_.team, r.seen.left_team, r.ball);
    answerPlacement(
        view,
        observationFromSeen(r.seen, options_.team, options_.dt, &options_.field, &options_.robot),
        r.seen.left_team, tag.index);
  }
  if (tag.game_over) game_over_ = true;
}

void PlayClient::processLeague(const sim::RefereeCommand& c) {
  if (referee_heard_ && sameCommand(c, last_command_)) {
    ++counters_.duplicate_referee;  // VSSReferee repeats its command
    return;
  }
  if (!referee_heard_) note("referee heard");
  referee_heard_ = true;
  last_command_ = c;
  const sim::Team left = leagueLeftTeam();
  sim::Observation obs;
  if (last_obs_) {
    obs = *last_obs_;
    obs.referee = viewOf(c, options_.team, left);
    obs.playing = c.foul == sim::Foul::GameOn;
  } else {
    obs.field = &options_.field;
    obs.robot = &options_.robot;
  }
  policy_->onReferee(viewOf(c, options_.team, left), obs);
  ++counters_.referee_commands;
  if (c.foul == sim::Foul::Halt && lastHalf(c.half)) {
    note("HALT in the " + std::string(sim::toString(c.half)) + ": the game is over");
    counters_.halted = true;
    game_over_ = true;
    return;
  }
  if (sim::needsPlacement(c.foul)) {
    const sim::Vec2 spot = sim::restartBallSpot(c, options_.field, left, last_frame_.ball.position);
    answerPlacement(sim::restartView(c, options_.team, left, spot), obs, left, std::nullopt);
  }
}

void PlayClient::takeReferee(const std::string& bytes) {
  const auto m = decodeReferee(bytes);
  if (!m) {
    ++counters_.malformed;
    note("dropped a datagram on " + options_.referee.str() + " that is not a VSSRef_Command");
    return;
  }
  if (!m->tag) {
    processLeague(m->command);
    return;
  }
  if (m->tag->team != options_.team) {
    ++counters_.malformed;
    note("dropped a referee datagram meant for the other team");
    return;
  }
  const std::uint32_t i = m->tag->index;
  if (i < next_referee_) {  // a resend: the answer may have been lost
    ++counters_.duplicate_referee;
    const auto reply = placement_replies_.find(i);
    if (reply != placement_replies_.end()) out_.sendTo(options_.placements, reply->second);
    if (m->tag->game_over) game_over_ = true;
    return;
  }
  early_referee_.emplace(i, *m);
  for (auto it = early_referee_.find(next_referee_); it != early_referee_.end();
       it = early_referee_.find(next_referee_)) {
    processTagged(it->second);
    early_referee_.erase(it);
    ++next_referee_;
  }
}

void PlayClient::tickTagged(const Vision& v) {
  const VisionTag& tag = *v.tag;
  if (last_tick_ >= 0 && tag.tick > last_tick_ + 1)
    counters_.lost_frames += tag.tick - last_tick_ - 1;
  Seen seen{tag.tick, tag.left_team, v.frame, last_command_,
            last_command_.foul == sim::Foul::GameOn};
  const sim::Observation obs =
      observationFromSeen(seen, options_.team, options_.dt, &options_.field, &options_.robot);
  sendCommands(policy_->tick(obs), CommandTag{tag.tick, false});
  last_tick_ = tag.tick;
  ++counters_.frames;
}

void PlayClient::tickLeague(const WireFrame& f) {
  const sim::Team left = leagueLeftTeam();
  if (!referee_heard_ && league_ticks_ == 0) {
    note("no referee heard: playing as if the referee had said GAME_ON");
    last_command_ = sim::RefereeCommand{sim::Foul::GameOn};
  }
  // FIRASim leaves switched-off robots and a vanished ball out: keep where they were last seen.
  WireFrame merged = f;
  for (int t = 0; t < sim::kTeams; ++t) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      if (!f.present[t][i]) merged.robots[t][i] = last_frame_.robots[t][i];
    }
  }
  if (!f.has_ball) merged.ball = last_frame_.ball;
  const double dt = last_step_ >= 0
                        ? (static_cast<double>(f.step_ms) - static_cast<double>(last_step_)) * 1e-3
                        : options_.dt;
  Seen seen{league_ticks_, left, merged, last_command_, last_command_.foul == sim::Foul::GameOn};
  sim::Observation obs =
      observationFromSeen(seen, options_.team, dt, &options_.field, &options_.robot);
  obs.time = static_cast<double>(f.step_ms) * 1e-3;  // FIRASim's clock: ms of simulated time
  if (league_ticks_ == 0 && !referee_heard_) {
    policy_->onReferee(viewOf(last_command_, options_.team, left), obs);
  }
  last_frame_ = merged;
  last_obs_ = obs;
  last_step_ = f.step_ms;
  ++league_ticks_;
  // FIRASim obeys whatever it gets: keep still outside GAME_ON, as vsss-bt's match enforces
  // (vsss serve gets the policy's own commands, zeroes and counts them itself).
  const sim::TeamCommands c = policy_->tick(obs);
  sendCommands(obs.playing ? c : sim::TeamCommands{}, std::nullopt);
  ++counters_.frames;
}

bool PlayClient::takeVision(const Vision& v) {
  if (!v.tag) {
    if (last_step_ >= 0 && static_cast<std::int64_t>(v.frame.step_ms) <= last_step_) {
      if (static_cast<std::int64_t>(v.frame.step_ms) == last_step_) {
        ++counters_.duplicate_frames;
      } else {
        ++counters_.old_frames;
      }
      return true;
    }
    if (last_step_ >= 0) {  // FIRASim sends a frame every 16 ms of simulated time
      const double frames = std::round(static_cast<double>(v.frame.step_ms - last_step_) / 16.0);
      if (frames > 1) counters_.lost_frames += static_cast<std::int64_t>(frames) - 1;
    }
    tickLeague(v.frame);
    return true;
  }
  const VisionTag& tag = *v.tag;
  if (tag.observer != options_.team) {
    ++counters_.malformed;
    note("dropped a frame observed for the other team (check --vision)");
    return true;
  }
  if (tag.before_game) {  // the server streams while it waits for the teams: say we are here
    sendHello();
    return true;
  }
  if (tag.tick < last_tick_) {
    ++counters_.old_frames;
    return true;
  }
  if (tag.tick == last_tick_) {  // the server did not get our answer: send it again
    ++counters_.duplicate_frames;
    out_.sendTo(options_.commands, last_answer_);
    return true;
  }
  if (tag.referee_commands > next_referee_) return false;
  tickTagged(v);
  return true;
}

void PlayClient::sendHello() {
  WirePacket hello;
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    hello.commands.push_back({static_cast<std::uint32_t>(i), options_.team, 0.0, 0.0});
  }
  hello.tag = CommandTag{0, true};
  out_.sendTo(options_.commands, encodePacket(hello));
}

void PlayClient::drainReferee() {
  Endpoint from;
  while (!game_over_) {
    const auto d = referee_.receive(&from);
    if (!d) return;
    noteSender(from, counters_.referee_from, "referee commands");
    takeReferee(*d);
  }
}

bool PlayClient::run(const std::atomic<bool>* stop) {
  double last_heard = wallNow();
  double last_hello = 0.0;
  bool heard = false;
  while (!game_over_) {
    if (stop && stop->load()) return false;
    const double now = wallNow();
    if (!heard && now - last_hello >= 0.1) {  // say we are here until the server answers
      sendHello();
      last_hello = now;
    }
    if (options_.idle_exit > 0 && now - last_heard > options_.idle_exit) {
      note("nothing received for " + std::to_string(options_.idle_exit) + " s: leaving");
      return false;
    }
    const auto ready = waitReadable({&vision_, &referee_}, 0.05);
    if (ready.empty()) {
      if (held_frame_ && wallNow() - held_since_ > options_.referee_wait) {
        ++counters_.referee_waits;
        note("a frame waited " + std::to_string(options_.referee_wait) +
             " s for referee datagrams that did not come: playing on");
        next_referee_ = held_frame_->tag->referee_commands;
        const Vision v = *held_frame_;
        held_frame_.reset();
        tickTagged(v);
      }
      continue;
    }
    heard = true;
    last_heard = wallNow();
    drainReferee();
    if (held_frame_ && held_frame_->tag->referee_commands <= next_referee_) {
      const Vision v = *held_frame_;
      held_frame_.reset();
      if (v.tag->tick > last_tick_) tickTagged(v);
    }
    while (!game_over_) {
      Endpoint from;
      const auto d = vision_.receive(&from);
      if (!d) break;
      // Referee commands sent before this frame arrived before it: they come first.
      drainReferee();
      if (game_over_) break;
      noteSender(from, counters_.vision_from, "vision");
      const auto v = decodeVision(*d);
      if (!v) {
        ++counters_.malformed;
        note("dropped a datagram on " + options_.vision.str() + " that is not an Environment");
        continue;
      }
      if (!takeVision(*v)) {
        if (!held_frame_ || v->tag->tick > held_frame_->tag->tick) {
          held_frame_ = v;
          held_since_ = wallNow();
        }
      }
    }
  }
  return true;
}

}  // namespace vsss::net
