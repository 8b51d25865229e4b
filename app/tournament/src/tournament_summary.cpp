// A tournament's statistics, from the first policy's point of view.
#include <algorithm>
#include <cmath>

#include "vsss/app/tournament.h"

namespace vsss::app {

namespace {

TeamGoals teamGoals(const std::vector<double>& per_game) {
  TeamGoals t;
  for (double g : per_game) {
    t.total += static_cast<int>(g);
    t.max_in_game = std::max(t.max_in_game, static_cast<int>(g));
  }
  t.mean = mean(per_game);
  t.sd = sampleSd(per_game);
  t.sd_pop = populationSd(per_game);
  return t;
}

// Adds a game's restarts, re-indexed from colours to [first, second].
void addFouls(FoulCounts& to, const FoulCounts& from, sim::Team first_colour) {
  const int f = sim::index(first_colour);
  for (int k = 0; k < 2; ++k) {
    const int c = k == 0 ? f : 1 - f;
    to.penalty_kicks[k] += from.penalty_kicks[c];
    to.goal_kicks[k] += from.goal_kicks[c];
  }
  to.free_balls += from.free_balls;
}

Moments moments(const std::vector<double>& x) {
  return {mean(x), sampleSd(x)};
}

// Per-game values, from the first policy's point of view.
GameStatistics gameStatistics(const std::vector<GameRecord>& games) {
  std::vector<double> goals, free_balls, penalties, goal_kicks, in_play, play_time, ball_speed;
  std::array<std::vector<double>, 2> team_goals, shots, saves, possession, robot_speed;
  std::array<std::vector<double>, 3> thirds;
  for (const auto& g : games) {
    const sim::MatchStatistics& m = g.stats;
    const sim::Team f = g.plan.first_colour, o = sim::other(f);
    goals.push_back(g.firstGoals() + g.secondGoals());
    free_balls.push_back(g.fouls.free_balls);
    penalties.push_back(g.fouls.penalty_kicks[0] + g.fouls.penalty_kicks[1]);
    goal_kicks.push_back(g.fouls.goal_kicks[0] + g.fouls.goal_kicks[1]);
    in_play.push_back(m.inPlayFraction());
    play_time.push_back(m.playTime());
    ball_speed.push_back(m.meanBallSpeed());
    for (int k = 0; k < 2; ++k) {
      const sim::Team t = k == 0 ? f : o;
      team_goals[k].push_back(k == 0 ? g.firstGoals() : g.secondGoals());
      shots[k].push_back(m.team[sim::index(t)].shots_on_target);
      saves[k].push_back(m.team[sim::index(t)].saves);
      possession[k].push_back(m.possessionShare(t));
      robot_speed[k].push_back(m.meanRobotSpeed(t));
    }
    thirds[0].push_back(m.team[sim::index(f)].own_third);
    thirds[1].push_back(m.middle_third);
    thirds[2].push_back(m.team[sim::index(o)].own_third);
  }
  GameStatistics s;
  s.goals = moments(goals);
  s.free_balls = moments(free_balls);
  s.penalty_kicks = moments(penalties);
  s.goal_kicks = moments(goal_kicks);
  s.ball_in_play = moments(in_play);
  s.play_time = moments(play_time);
  s.ball_speed = moments(ball_speed);
  for (int k = 0; k < 2; ++k) {
    s.team_goals[k] = moments(team_goals[k]);
    s.shots_on_target[k] = moments(shots[k]);
    s.saves[k] = moments(saves[k]);
    s.possession[k] = moments(possession[k]);
    s.robot_speed[k] = moments(robot_speed[k]);
  }
  for (int k = 0; k < 3; ++k) s.ball_in_third[k] = moments(thirds[k]);
  return s;
}

PowerAnalysis powerAnalysis(double mean_difference, double sd, int games) {
  PowerAnalysis p;
  p.sd = sd;
  if (games < 2) return p;
  p.detectable = detectableEffect(sd, games);
  p.rows.push_back({std::fabs(mean_difference), true, valuesNeeded(mean_difference, sd)});
  for (double e : {0.1, 0.2, 0.5}) p.rows.push_back({e, false, valuesNeeded(e, sd)});
  return p;
}

}  // namespace

TournamentSummary summarize(const std::vector<GameRecord>& games) {
  TournamentSummary s;
  s.games = static_cast<int>(games.size());
  std::vector<double> first, second, difference;
  std::array<double, sim::kTeams> colour_sum{};
  std::array<double, 2> side_sum{};
  for (const auto& g : games) {
    const int d = g.difference();
    s.wins += d > 0;
    s.ties += d == 0;
    s.losses += d < 0;
    first.push_back(g.firstGoals());
    second.push_back(g.secondGoals());
    difference.push_back(d);
    ++s.histogram[d];
    const int c = sim::index(g.plan.first_colour);
    colour_sum[c] += d;
    ++s.games_by_colour[c];
    const int side = g.plan.first_left == g.plan.first_colour ? 0 : 1;
    side_sum[side] += d;
    ++s.games_by_side[side];
    for (const auto& goal : g.goals) s.annulled_goals += goal.annulled;
    s.unfinished += !g.finished;
    addFouls(s.fouls, g.fouls, g.plan.first_colour);
  }
  for (int k = 0; k < 2; ++k) {
    s.difference_by_colour[k] = s.games_by_colour[k] ? colour_sum[k] / s.games_by_colour[k] : 0.0;
    s.difference_by_side[k] = s.games_by_side[k] ? side_sum[k] / s.games_by_side[k] : 0.0;
  }
  s.first = teamGoals(first);
  s.second = teamGoals(second);
  s.difference_mean = mean(difference);
  s.difference_sd = sampleSd(difference);
  s.difference_sd_pop = populationSd(difference);
  if (s.games > 0) {
    const auto n = static_cast<std::size_t>(s.games);
    s.wins_ci = wilsonInterval(static_cast<std::size_t>(s.wins), n);
    s.ties_ci = wilsonInterval(static_cast<std::size_t>(s.ties), n);
    s.losses_ci = wilsonInterval(static_cast<std::size_t>(s.losses), n);
  }
  if (s.games >= 2) s.ttest = oneSampleTTest(difference);
  s.stats = gameStatistics(games);
  s.power = powerAnalysis(s.difference_mean, s.difference_sd, s.games);
  return s;
}

}  // namespace vsss::app
