#include "vsss/app/game_stats.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "vsss/app/stats.h"
#include "vsss/sim/touch.h"

namespace vsss::app {

BallPlace ballPlace(const sim::FieldModel& field, double ball_radius, sim::Vec2 ball) {
  const double to_side = field.halfWidth() - std::fabs(ball.y);
  const double to_end = field.halfLength() - std::fabs(ball.x);
  if (to_side < kCornerZone && to_end < kCornerZone) return BallPlace::Corner;
  const double inside = field.signedDistanceInside(ball);
  if (inside > kNearWall) return BallPlace::Open;
  if (inside > ball_radius + kWallGap) return BallPlace::NearWall;
  return to_side < to_end ? BallPlace::SideWall : BallPlace::EndWall;
}

GameStats gameStats(const GameLog& log, const sim::SimConfig& config) {
  const sim::FieldModel field;
  sim::SimConfig sizes = config;
  sizes.dt = log.dt;
  sim::MatchStatisticsRecorder recorder(field, sizes);
  const double half = config.robot.size / 2, radius = config.ball.radius, dt = log.dt;
  const double touch = radius + sim::MatchStatisticsRecorder::kTouchGap;
  GameStats g;
  g.source = log.source;
  sim::Half half_now = sim::Half::None;  // of the last command; None: not known yet
  for (std::size_t i = 0; i < log.states.size(); ++i) {
    const sim::WorldState& s = log.states[i];
    if (i > 0) recorder.add(s, log.playing[i]);  // state 0 is the start, before any tick
    if (const auto& c = log.restarts[i]) {
      if (c->foul == sim::Foul::FreeBall) {
        ++g.free_balls;
        // Where play stalled: the last state in play before the call.
        std::size_t k = i;
        while (k > 0 && !log.playing[k]) --k;
        ++g.free_ball_places[static_cast<int>(
            ballPlace(field, radius, log.states[k].ball.position))];
      } else if (c->foul == sim::Foul::PenaltyKick && c->team) {
        ++g.penalty_kicks[sim::index(*c->team)];
      } else if (c->foul == sim::Foul::GoalKick && c->team) {
        ++g.goal_kicks[sim::index(*c->team)];
      } else if (c->foul == sim::Foul::Kickoff && c->team && log.playing[i] &&
                 (half_now == sim::Half::None || c->half == half_now)) {
        // A kickoff called in play, in the same half, follows a goal: the team that conceded
        // kicks off (the next half's kickoff may come straight from play too).
        ++g.goals[sim::index(sim::other(*c->team))];
      }
      half_now = c->half;
    }
    if (!log.playing[i]) continue;

    const double speed = norm(s.ball.velocity);
    std::size_t bin = 0;
    while (bin + 1 < kBallSpeedEdges.size() && speed >= kBallSpeedEdges[bin + 1]) ++bin;
    g.ball_speed_time[bin] += dt;
    if (speed < kStillSpeed) g.ball_still += dt;
    g.ball_place_time[static_cast<int>(ballPlace(field, radius, s.ball.position))] += dt;
    std::array<bool, sim::kTeams> touching{};
    bool contact = false;
    for (int t = 0; t < sim::kTeams; ++t) {
      for (const sim::RobotState& r : s.robots[t]) {
        if (sim::distanceToSquare(r.pose, half, s.ball.position) <= touch) touching[t] = true;
        if (norm(r.velocity) > 0.5) g.fast_robot_time += dt;
        for (const sim::RobotState& o : s.robots[1 - t]) {
          if (norm(o.pose.position - r.pose.position) < kRobotContact) contact = true;
        }
      }
    }
    if (touching[0] && touching[1]) g.contested += dt;
    if (contact) g.robots_in_contact += dt;
  }
  g.match = recorder.statistics();
  return g;
}

GameStats combine(const std::vector<GameStats>& games) {
  GameStats all;
  all.source = std::to_string(games.size()) + " games";
  if (games.empty()) return all;
  all.match.dt = games.front().match.dt;
  for (const GameStats& g : games) {
    if (std::fabs(g.match.dt - all.match.dt) > 1e-12) {
      throw std::invalid_argument(g.source + ": frames every " + std::to_string(g.match.dt) +
                                  " s, the others every " + std::to_string(all.match.dt) +
                                  " s: combine games of one world at a time");
    }
    sim::MatchStatistics& m = all.match;
    m.ticks += g.match.ticks;
    m.play_ticks += g.match.play_ticks;
    m.ball_speed_sum += g.match.ball_speed_sum;
    m.middle_third += g.match.middle_third;
    for (int t = 0; t < sim::kTeams; ++t) {
      sim::TeamStatistics& a = m.team[t];
      const sim::TeamStatistics& b = g.match.team[t];
      a.shots_on_target += b.shots_on_target;
      a.saves += b.saves;
      a.possession += b.possession;
      a.robot_speed_sum += b.robot_speed_sum;
      a.own_third += b.own_third;
      all.goals[t] += g.goals[t];
      all.penalty_kicks[t] += g.penalty_kicks[t];
      all.goal_kicks[t] += g.goal_kicks[t];
    }
    all.free_balls += g.free_balls;
    for (std::size_t k = 0; k < all.free_ball_places.size(); ++k) {
      all.free_ball_places[k] += g.free_ball_places[k];
      all.ball_place_time[k] += g.ball_place_time[k];
    }
    for (std::size_t k = 0; k < all.ball_speed_time.size(); ++k) {
      all.ball_speed_time[k] += g.ball_speed_time[k];
    }
    all.ball_still += g.ball_still;
    all.contested += g.contested;
    all.robots_in_contact += g.robots_in_contact;
    all.fast_robot_time += g.fast_robot_time;
  }
  return all;
}

Rate ratePerMinute(int count, double play_seconds) {
  Rate r;
  r.count = count;
  if (play_seconds <= 0.0) return r;
  const double minutes = play_seconds / 60.0;
  r.per_minute = count / minutes;
  const Interval ci = poissonRateInterval(static_cast<std::size_t>(count), minutes);
  r.low = ci.low;
  r.high = ci.high;
  return r;
}

namespace {

struct Named {
  const char* name;
  Rate rate;
};

std::vector<Named> rates(const GameStats& g) {
  const double play = g.match.playTime();
  const sim::MatchStatistics& m = g.match;
  return {{"goals", ratePerMinute(g.totalGoals(), play)},
          {"shots on target",
           ratePerMinute(m.team[0].shots_on_target + m.team[1].shots_on_target, play)},
          {"saves", ratePerMinute(m.team[0].saves + m.team[1].saves, play)},
          {"free balls", ratePerMinute(g.free_balls, play)},
          {"penalty kicks", ratePerMinute(g.penalty_kicks[0] + g.penalty_kicks[1], play)},
          {"goal kicks", ratePerMinute(g.goal_kicks[0] + g.goal_kicks[1], play)}};
}

double share(double part, double whole) {
  return whole > 0.0 ? part / whole : 0.0;
}

std::string format(const char* fmt, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

}  // namespace

std::string statsText(const std::vector<GameStats>& games, const GameStats& all) {
  std::string out =
      "game | play (min) | goals b-y | shots b-y | saves b-y | free balls | penalties b-y | goal "
      "kicks b-y | ball (m/s) | robots b/y (m/s)\n";
  for (const GameStats& g : games) {
    const sim::MatchStatistics& m = g.match;
    out += format("%s | %.2f | %d-%d | %d-%d | %d-%d | %d | %d-%d | %d-%d | %.3f | %.3f/%.3f\n",
                  g.source.c_str(), m.playTime() / 60.0, g.goals[0], g.goals[1],
                  m.team[0].shots_on_target, m.team[1].shots_on_target, m.team[0].saves,
                  m.team[1].saves, g.free_balls, g.penalty_kicks[0], g.penalty_kicks[1],
                  g.goal_kicks[0], g.goal_kicks[1], m.meanBallSpeed(),
                  m.meanRobotSpeed(sim::Team::Blue), m.meanRobotSpeed(sim::Team::Yellow));
  }
  const sim::MatchStatistics& m = all.match;
  const double play = m.playTime();
  out += format("\n%s, %.1f min of play (%.1f %% of the time)\n", all.source.c_str(), play / 60.0,
                100.0 * m.inPlayFraction());
  out += "per minute of play | count | rate | 95 % interval\n";
  for (const Named& r : rates(all)) {
    out += format("%s | %d | %.3f | [%.3f, %.3f]\n", r.name, r.rate.count, r.rate.per_minute,
                  r.rate.low, r.rate.high);
  }
  out += format("mean ball speed in play: %.3f m/s; mean robot speed: blue %.3f, yellow %.3f m/s\n",
                m.meanBallSpeed(), m.meanRobotSpeed(sim::Team::Blue),
                m.meanRobotSpeed(sim::Team::Yellow));
  out += format("robot time above 0.5 m/s: %.1f %%\n",
                100.0 * share(all.fast_robot_time, play * 2 * sim::kRobotsPerTeam));
  out += format(
      "possession: blue %.1f %%; ball in blue's third %.1f %%, middle %.1f %%, "
      "yellow's %.1f %%\n",
      100.0 * m.possessionShare(sim::Team::Blue), 100.0 * share(m.team[0].own_third, play),
      100.0 * share(m.middle_third, play), 100.0 * share(m.team[1].own_third, play));
  out += "free balls called with the ball at:";
  for (std::size_t k = 0; k < all.free_ball_places.size(); ++k) {
    out += format(" %s %d (%.0f %%)%s", kBallPlaceNames[k], all.free_ball_places[k],
                  100.0 * share(all.free_ball_places[k], all.free_balls),
                  k + 1 < all.free_ball_places.size() ? "," : "\n");
  }
  out += "ball in play at:";
  for (std::size_t k = 0; k < all.ball_place_time.size(); ++k) {
    out += format(" %s %.1f %%%s", kBallPlaceNames[k], 100.0 * share(all.ball_place_time[k], play),
                  k + 1 < all.ball_place_time.size() ? "," : "\n");
  }
  out += "ball speed in play (m/s):";
  for (std::size_t k = 0; k < kBallSpeedEdges.size(); ++k) {
    const double low = kBallSpeedEdges[k];
    out += k + 1 < kBallSpeedEdges.size()
               ? format(" %.2f-%.2f %.1f %%,", low, kBallSpeedEdges[k + 1],
                        100.0 * share(all.ball_speed_time[k], play))
               : format(" >= %.2f %.1f %%\n", low, 100.0 * share(all.ball_speed_time[k], play));
  }
  out += format(
      "ball still (< %.2f m/s) %.1f %%; contested (both teams touch it) %.1f %%; a robot "
      "against an opponent %.1f %% of play\n",
      kStillSpeed, 100.0 * share(all.ball_still, play), 100.0 * share(all.contested, play),
      100.0 * share(all.robots_in_contact, play));
  return out;
}

namespace {

nlohmann::json gameJson(const GameStats& g) {
  using nlohmann::json;
  const sim::MatchStatistics& m = g.match;
  const double play = m.playTime();
  json j;
  j["source"] = g.source;
  j["play_time_s"] = play;
  j["in_play_fraction"] = m.inPlayFraction();
  json per_minute = json::object();
  for (const Named& r : rates(g)) {
    per_minute[r.name] = {
        {"count", r.rate.count}, {"rate", r.rate.per_minute}, {"ci95", {r.rate.low, r.rate.high}}};
  }
  j["per_minute_of_play"] = per_minute;
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    const int k = sim::index(t);
    j[k == 0 ? "blue" : "yellow"] = {{"goals", g.goals[k]},
                                     {"shots_on_target", m.team[k].shots_on_target},
                                     {"saves", m.team[k].saves},
                                     {"possession", m.possessionShare(t)},
                                     {"robot_speed", m.meanRobotSpeed(t)},
                                     {"ball_in_own_third", share(m.team[k].own_third, play)},
                                     {"penalty_kicks", g.penalty_kicks[k]},
                                     {"goal_kicks", g.goal_kicks[k]}};
  }
  j["ball_speed"] = m.meanBallSpeed();
  j["ball_in_middle_third"] = share(m.middle_third, play);
  json places = json::object(), place_time = json::object(), speeds = json::array();
  for (std::size_t k = 0; k < kBallPlaceNames.size(); ++k) {
    places[kBallPlaceNames[k]] = g.free_ball_places[k];
    place_time[kBallPlaceNames[k]] = share(g.ball_place_time[k], play);
  }
  for (std::size_t k = 0; k < kBallSpeedEdges.size(); ++k) {
    speeds.push_back({{"from", kBallSpeedEdges[k]}, {"share", share(g.ball_speed_time[k], play)}});
  }
  j["free_balls_at"] = places;
  j["ball_at"] = place_time;
  j["ball_speed_bins"] = speeds;
  j["ball_still"] = share(g.ball_still, play);
  j["contested"] = share(g.contested, play);
  j["robots_in_contact"] = share(g.robots_in_contact, play);
  j["robot_time_above_0.5"] = share(g.fast_robot_time, play * 2 * sim::kRobotsPerTeam);
  return j;
}

}  // namespace

std::string statsJson(const std::vector<GameStats>& games, const GameStats& all) {
  nlohmann::json j;
  j["games"] = nlohmann::json::array();
  for (const GameStats& g : games) j["games"].push_back(gameJson(g));
  j["all"] = gameJson(all);
  return j.dump(2) + "\n";
}

}  // namespace vsss::app
