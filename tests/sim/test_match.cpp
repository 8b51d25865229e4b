#include <catch2/catch.hpp>

#include <cstdio>

#include "match_fixtures.h"

using namespace vsss::sim;
using namespace vsss::sim::testing;

namespace {

// Proposes every robot on the ball for every restart: always invalid.
class CrowdingPolicy : public ChaserPolicy {
 public:
  std::optional<TeamPlacement> proposePlacement(const RestartView& r, const Observation&) override {
    return TeamPlacement{Pose{r.ball, 0.0}, Pose{r.ball, 0.0}, Pose{r.ball, 0.0}};
  }
};

// Proposes a legal kickoff line-up of its own.
class OwnKickoffPolicy : public IdlePolicy {
 public:
  std::optional<TeamPlacement> proposePlacement(const RestartView& r, const Observation&) override {
    if (r.foul != Foul::Kickoff) return std::nullopt;
    return TeamPlacement{Pose{{-0.70, 0.0}, 0.0}, Pose{{-0.30, 0.30}, 0.0},
                         Pose{{-0.30, -0.30}, 0.0}};
  }
};

}  // namespace

TEST_CASE("robots stand still outside GAME_ON and each attempt to move is counted") {
  MatchConfig config;
  config.first_kickoff = Team::Blue;
  Match m(config, std::make_unique<ChaserPolicy>(), std::make_unique<IdlePolicy>());
  untilStop(m);  // 4 s of placing: robots frozen, then placed
  const WorldState at_stop = m.world().state();
  for (int k = 0; k < 3 * 60; ++k) m.step();  // most of the 4 s of STOP
  REQUIRE(m.referee().phase() == Phase::Stopped);
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    CHECK(m.world().state().robot(Team::Blue, i).pose == at_stop.robot(Team::Blue, i).pose);
  }
  CHECK(m.result().counters[0].moves_while_stopped == at_stop.tick + 3 * 60);
  CHECK(m.result().counters[1].moves_while_stopped == 0);
  for (int k = 0; k < 2 * 60; ++k) m.step();  // GAME_ON at 8 s: now the chasers move
  CHECK(m.referee().phase() == Phase::Playing);
  CHECK(distance(m.world().state().robot(Team::Blue, 1).pose.position,
                 at_stop.robot(Team::Blue, 1).pose.position) > 0.05);
}

TEST_CASE("an invalid proposal is replaced by the default placement and the reason recorded") {
  MatchConfig config;
  config.first_kickoff = Team::Blue;
  config.record = true;
  Match m(config, std::make_unique<CrowdingPolicy>(), std::make_unique<OwnKickoffPolicy>());
  untilStop(m);
  const MatchResult r = m.result();
  CHECK(r.counters[0].placements_proposed == 1);
  CHECK(r.counters[0].placements_rejected == 1);
  CHECK(r.counters[1].placements_rejected == 0);
  REQUIRE(r.rejections.size() == 1);
  CHECK(r.rejections[0].team == Team::Blue);
  CHECK(r.rejections[0].reason == "ball at (0.000, 0.000) overlaps blue robot 0 at (0.000, 0.000)");
  // Blue got the default line-up; yellow its own (turned into the world frame).
  const WorldState& s = m.world().state();
  CHECK(s.robot(Team::Blue, 0).pose.position.x == Approx(-0.675));
  CHECK(s.robot(Team::Yellow, 1).pose.position.x == Approx(0.30));
  CHECK(s.robot(Team::Yellow, 1).pose.position.y == Approx(-0.30));
  bool recorded = false;
  for (const Event& e : m.recording()->events)
    recorded = recorded || e.kind == EventKind::Placement;
  CHECK(recorded);
}

TEST_CASE("a full chaser-vs-chaser game is deterministic and its recording loads back equal") {
  MatchConfig config;
  config.seed = 11;
  config.record = true;
  Match a(config, std::make_unique<ChaserPolicy>(), std::make_unique<ChaserPolicy>());
  Match b(config, std::make_unique<ChaserPolicy>(), std::make_unique<ChaserPolicy>());
  const MatchResult ra = a.run();
  const MatchResult rb = b.run();
  CHECK(ra.finished);
  CHECK(ra.final_hash == rb.final_hash);
  CHECK(ra.commands == rb.commands);
  CHECK(ra.score == rb.score);
  CHECK(ra.commands.size() > 4);  // a game with restarts, not an idle one

  const std::string path = VSSS_BINARY_DIR "/test_match_chasers.rec";
  a.recording()->save(path);
  const Recording loaded = Recording::load(path);
  CHECK(loaded == *a.recording());
  CHECK(loaded.snapshots.size() == static_cast<std::size_t>(ra.ticks + 1));
  CHECK(hashState(loaded.snapshots.back().world) == ra.final_hash);
}

TEST_CASE("vision noise and latency are seeded: same seed, same observations") {
  MatchConfig config;
  config.vision = {0.005, 0.02, 3};
  config.seed = 4;
  auto observeRun = [&](std::uint64_t seed) {
    config.seed = seed;
    Match m(config, std::make_unique<ChaserPolicy>(), std::make_unique<ChaserPolicy>());
    for (int k = 0; k < 600; ++k) m.step();
    return m.observe(Team::Blue);
  };
  const Observation a = observeRun(4), b = observeRun(4), c = observeRun(5);
  CHECK(a.ball.position == b.ball.position);
  CHECK(a.own[1].pose == b.own[1].pose);
  CHECK_FALSE(a.own[1].pose == c.own[1].pose);
}

TEST_CASE("a team sees the world in its own frame, its goal at -x") {
  MatchConfig config;
  Placement p = parkedLineup();
  p.ball = BallState{{0.3, 0.2}, {0.0, 0.0}};
  config.start = p;
  Match m(config, std::make_unique<IdlePolicy>(), std::make_unique<IdlePolicy>());
  const Observation blue = m.observe(Team::Blue), yellow = m.observe(Team::Yellow);
  CHECK(blue.ball.position == Vec2{0.3, 0.2});
  CHECK(yellow.ball.position == Vec2{-0.3, -0.2});
  CHECK(yellow.own[0].pose.position == -m.world().state().robot(Team::Yellow, 0).pose.position);
}
