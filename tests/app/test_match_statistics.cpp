// The game statistics recorder: shots on target, saves, possession, thirds, speeds.
#include <catch2/catch.hpp>

#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/match.h"
#include "vsss/sim/match_statistics.h"

using namespace vsss::sim;

namespace {

// Blue defends -x; every robot parked off the x axis, at rest.
WorldState parked() {
  WorldState s;
  s.left_team = Team::Blue;
  for (int t = 0; t < kTeams; ++t) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      s.robots[t][i].pose.position = {t == 0 ? -0.6 : 0.6, i == 0 ? -0.55 : (i == 1 ? 0.3 : 0.55)};
    }
  }
  return s;
}

struct Run {
  MatchStatisticsRecorder rec{FieldModel{}, SimConfig{}};
  WorldState s = parked();
  void tick(bool playing = true) {
    s.ball.position = s.ball.position + s.ball.velocity * (1.0 / 60);
    rec.add(s, playing);
  }
};

}  // namespace

TEST_CASE("a shot on target counts once, and a defender's touch makes it a save") {
  Run r;
  // A yellow robot touches the ball at the centre, which then rolls at 0.8 m/s at blue's goal.
  RobotState& shooter = r.s.robots[1][1];
  shooter.pose.position = {0.05, 0.0};
  r.s.ball.position = {0.0, 0.0};
  r.tick();  // yellow touches
  shooter.pose.position = {0.5, 0.5};
  r.s.ball.velocity = {-0.8, 0.05};
  for (int i = 0; i < 45; ++i) r.tick();  // 0.75 s, to x = -0.6, on target all the way
  const MatchStatistics& m = r.rec.statistics();
  CHECK(m.team[1].shots_on_target == 1);
  CHECK(m.team[0].shots_on_target == 0);
  CHECK(m.team[0].saves == 0);
  // The blue keeper meets it: a save.
  RobotState& keeper = r.s.robots[0][0];
  keeper.pose.position = r.s.ball.position + Vec2{-0.055, 0.0};
  r.tick();
  CHECK(r.rec.statistics().team[0].saves == 1);
  CHECK(r.rec.statistics().team[1].shots_on_target == 1);
}

TEST_CASE("a ball that will miss the goal or is too slow is no shot") {
  Run r;
  r.s.robots[1][1].pose.position = {0.05, 0.0};
  r.tick();
  r.s.robots[1][1].pose.position = {0.5, 0.5};
  r.s.ball.velocity = {-0.8, 0.5};  // wide of the posts
  for (int i = 0; i < 30; ++i) r.tick();
  r.s.ball.velocity = {-0.1, 0.0};  // slow
  for (int i = 0; i < 30; ++i) r.tick();
  CHECK(r.rec.statistics().team[1].shots_on_target == 0);
}

TEST_CASE("possession, thirds, in-play fraction and speeds") {
  Run r;
  r.s.ball.position = {-0.5, 0.0};                // blue's defensive third
  r.s.robots[0][1].pose.position = {-0.55, 0.0};  // blue touches
  r.s.robots[0][1].velocity = {0.3, 0.0};
  for (int i = 0; i < 60; ++i) r.tick();
  r.s.robots[0][1].pose.position = {-0.2, 0.4};
  r.s.ball.position = {0.0, 0.0};  // the middle
  for (int i = 0; i < 60; ++i) r.tick();
  for (int i = 0; i < 120; ++i) r.tick(false);  // a stoppage
  const MatchStatistics& m = r.rec.statistics();
  CHECK(m.ticks == 240);
  CHECK(m.play_ticks == 120);
  CHECK(m.inPlayFraction() == Approx(0.5));
  CHECK(m.team[0].own_third == Approx(1.0));
  CHECK(m.middle_third == Approx(1.0));
  CHECK(m.team[1].own_third == 0.0);
  CHECK(m.possessionShare(Team::Blue) == Approx(1.0));
  CHECK(m.meanRobotSpeed(Team::Blue) == Approx(0.1));  // one robot of three at 0.3 m/s
  CHECK(m.meanRobotSpeed(Team::Yellow) == 0.0);
}

TEST_CASE("a match carries its statistics, and they do not change the game") {
  MatchConfig c;
  c.seed = 5;
  c.referee.half_duration = 20;
  Match m(c, std::make_unique<ChaserPolicy>(), std::make_unique<ChaserPolicy>());
  const MatchResult r = m.run();
  CHECK(r.statistics.ticks == r.ticks);
  CHECK(r.statistics.play_ticks > 0);
  CHECK(r.statistics.play_ticks < r.ticks);
  CHECK(r.statistics.meanBallSpeed() > 0.0);
  CHECK(r.statistics.team[0].possession + r.statistics.team[1].possession > 0.0);
}
