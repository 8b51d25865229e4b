#include "vsss/sim/match.h"

#include <stdexcept>

#include "vsss/sim/physics_profiles.h"
#include "vsss/sim/team_frame.h"

namespace vsss::sim {
namespace {

// Independent streams from one seed: vision noise per team, the kickoff draw.
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  return seed * 0x9e3779b97f4a7c15ULL + stream * 0xbf58476d1ce4e5b9ULL + 1;
}

bool isStill(const TeamCommands& c) {
  for (const auto& w : c) {
    if (w.left != 0.0 || w.right != 0.0) return false;
  }
  return true;
}

// Wraps an angle to (-pi, pi] with one add when it is within 3 pi (a heading turned by pi plus
// any sane noise), where wrapAngle's fmod would cost more than the rest of a robot's observation.
double wrapNear(double a) {
  if (a > kPi) {
    a -= 2.0 * kPi;
  } else if (a <= -kPi) {
    a += 2.0 * kPi;
  }
  return wrapAngle(a);  // returns at once unless the noise was larger than pi
}

}  // namespace

Team drawFirstKickoff(std::uint64_t seed) {
  Rng rng(streamSeed(seed, 3));
  return rng.next() % 2 == 0 ? Team::Blue : Team::Yellow;
}

Match::Match(const MatchConfig& config, std::unique_ptr<TeamPolicy> blue,
             std::unique_ptr<TeamPolicy> yellow)
    : config_(config),
      world_(config.sim, config.field),
      referee_(config.referee, config.field,
               config.first_kickoff ? *config.first_kickoff : drawFirstKickoff(config.seed)),
      policies_{std::move(blue), std::move(yellow)},
      vision_rng_{Rng(streamSeed(config.seed, 1)), Rng(streamSeed(config.seed, 2))},
      record_(config.record),
      statistics_(config.field, config.sim) {
  if (!policies_[0] || !policies_[1]) throw std::invalid_argument("a match needs two policies");
  if (config.vision.latency_ticks < 0 || config.vision.position_sd < 0 ||
      config.vision.heading_sd < 0) {
    throw std::invalid_argument("vision noise and latency must be >= 0");
  }
  world_.setLeftTeam(config.first_left);
  world_.place(config.start ? *config.start : kickoffLineup(config.field, config.first_left));
  for (auto& p : policies_) p->keepNotes(record_);
  recording_.info = {config.seed,          config.sim.dt,      policies_[0]->name(),
                     policies_[1]->name(), config.description, describePhysics(config.sim),
                     config.build};
  seen_.push_back(world_.state());
  apply(referee_.start(world_.state(), config.begin_with_kickoff));
  recordTick();
}

RefereeView Match::viewFor(Team team, const RefereeCommand& c) const {
  const TeamFrame frame(team, world_.state().left_team);
  const Whose whose = !c.team ? Whose::Nobody : *c.team == team ? Whose::Us : Whose::Them;
  return {c.foul, whose, frame.quadrant(c.quadrant), c.half, c.half_time};
}

Observation Match::observe(Team team) {
  const WorldState& s = seen_.front();
  const TeamFrame frame(team, world_.state().left_team);
  const VisionNoise& noise = config_.vision;
  Rng& rng = vision_rng_[index(team)];
  auto blur = [&](Vec2 p) {
    if (noise.position_sd == 0.0) return p;
    return Vec2{p.x + noise.position_sd * rng.normal(), p.y + noise.position_sd * rng.normal()};
  };

  Observation o;
  o.tick = world_.state().tick;
  o.time = world_.state().time;
  o.dt = config_.sim.dt;
  o.ball = {frame.point(blur(s.ball.position)), frame.vector(s.ball.velocity)};
  // Headings get their noise in the world frame, then turn into the own frame with
  // TeamFrame::heading: the conversion a remote team (app/net) applies to the world headings it
  // is sent, so that its observations are these, bit for bit.
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    for (Team t : {team, other(team)}) {
      RobotState r = s.robot(t, i);
      r.pose.position = frame.point(blur(r.pose.position));
      r.velocity = frame.vector(r.velocity);
      double heading = r.pose.heading;
      if (noise.heading_sd != 0.0) heading = wrapNear(heading + noise.heading_sd * rng.normal());
      r.pose.heading = frame.heading(heading);
      (t == team ? o.own : o.opponents)[i] = r;
    }
  }
  o.referee = viewFor(team, referee_.lastCommand());
  o.playing = referee_.phase() == Phase::Playing;
  o.goals_for = referee_.score().of(team);
  o.goals_against = referee_.score().of(other(team));
  o.field = &world_.field();
  o.robot = &world_.config().robot;
  return o;
}

void Match::step() {
  if (finished()) return;
  const bool playing = referee_.phase() == Phase::Playing;  // this tick's play, for statistics
  Commands commands{};
  for (Team t : {Team::Blue, Team::Yellow}) {
    mark(TickPhase::Observation);
    const Observation obs = observe(t);
    mark(TickPhase::Policy);
    TeamCommands c = policies_[index(t)]->tick(obs);
    if (!obs.playing) {
      if (!isStill(c)) ++counters_[index(t)].moves_while_stopped;
      c = {};
    }
    commands[index(t)] = c;
  }
  mark(TickPhase::Physics);
  const StepEvents events = world_.step(commands);
  statistics_.add(world_.state(), playing);
  mark(TickPhase::Observation);
  seen_.push_back(world_.state());
  while (static_cast<int>(seen_.size()) > config_.vision.latency_ticks + 1) seen_.pop_front();
  mark(TickPhase::Referee);
  apply(referee_.update(world_, events));
  mark(TickPhase::Recording);
  recordTick();
  mark(TickPhase::Done);
}

void Match::order(const RefereeCommand& command) {
  apply(referee_.order(command, world_));
}

void Match::apply(const RefereeStep& step) {
  if (step.swap_sides) world_.setLeftTeam(other(world_.state().left_team));
  if (step.place) world_.place(*step.place);
  if (world_.state().score != referee_.score()) world_.setScore(referee_.score());
  const std::int64_t tick = world_.state().tick;

  if (step.goal && record_) {
    const std::string scorer(toString(step.goal->scorer));
    recording_.events.push_back({tick, EventKind::Goal, step.goal->scorer,
                                 step.goal->annulled ? "annulled " + scorer : scorer});
  }
  for (const RefereeCommand& c : step.commands) {
    commands_.push_back({tick, c});
    if ((c.foul == Foul::PenaltyKick || c.foul == Foul::GoalKick) && c.team) {
      ++counters_[index(other(*c.team))].fouls_conceded;
    }
    if (record_) {
      std::string text(toString(c.foul));
      if (c.team) text += " " + std::string(toString(*c.team));
      if (c.quadrant != Quadrant::None) text += " " + std::string(toString(c.quadrant));
      recording_.events.push_back({tick, EventKind::Referee, c.team, text});
    }
    for (Team t : {Team::Blue, Team::Yellow}) {
      policies_[index(t)]->onReferee(viewFor(t, c), observe(t));
    }
  }
  if (!step.wants_placements) return;

  const std::size_t rejected_before = referee_.rejections().size();
  std::array<std::optional<TeamPlacement>, kTeams> proposals;
  for (Team t : {Team::Blue, Team::Yellow}) {
    const RestartView view =
        restartView(referee_.currentRestart(), t, world_.state().left_team,
                    restartBallSpot(referee_.currentRestart(), world_.field(),
                                    world_.state().left_team, world_.state().ball.position));
    proposals[index(t)] = policies_[index(t)]->proposePlacement(view, observe(t));
    if (proposals[index(t)]) ++counters_[index(t)].placements_proposed;
  }
  referee_.submitPlacements(world_, proposals);
  for (std::size_t i = rejected_before; i < referee_.rejections().size(); ++i) {
    const PlacementRejection& r = referee_.rejections()[i];
    ++counters_[index(r.team)].placements_rejected;
    if (record_) recording_.events.push_back({tick, EventKind::Placement, r.team, r.reason});
  }
}

void Match::recordTick() {
  if (!record_) return;
  const WorldState& s = world_.state();
  Snapshot snap{s, referee_.lastCommand(), {}};
  for (Team t : {Team::Blue, Team::Yellow}) {
    TeamPolicy& p = *policies_[index(t)];
    const TeamFrame frame(t, s.left_team);
    const auto targets = p.targets();
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (targets[i]) snap.targets[index(t)][i] = frame.point(*targets[i]);
    }
    TeamLabels labels = p.labels();
    if (labels != last_labels_[index(t)]) {
      recording_.label_changes.push_back({s.tick, t, labels});
      recording_.events.push_back({s.tick, EventKind::Labels, t, ""});
      last_labels_[index(t)] = std::move(labels);
    }
    notes_.clear();
    p.takeNotes(notes_);
    for (auto& n : notes_) recording_.events.push_back({s.tick, EventKind::Note, t, std::move(n)});
  }
  recording_.snapshots.push_back(std::move(snap));
}

MatchResult Match::run(std::optional<double> until) {
  while (!finished() && (!until || world_.state().time + 1e-9 < *until)) step();
  return result();
}

MatchResult Match::result() const {
  MatchResult r;
  r.score = referee_.score();
  r.goals = referee_.goals();
  r.commands = commands_;
  r.counters = counters_;
  r.rejections = referee_.rejections();
  r.ticks = world_.state().tick;
  r.time = world_.state().time;
  r.finished = finished();
  r.final_hash = hashState(world_.state());
  r.statistics = statistics_.statistics();
  return r;
}

}  // namespace vsss::sim
