#include <catch2/catch.hpp>

#include "vsss/render/frame.h"

using namespace vsss::render;
using vsss::sim::Team;

namespace {

// Ten seconds at 60 Hz: the ball rolls along +x at 0.1 m/s, blue 0 along +y; the blue team's
// labels change at tick 300.
vsss::sim::Recording rolling() {
  vsss::sim::Recording rec;
  for (int k = 0; k < 600; ++k) {
    vsss::sim::Snapshot s;
    s.world.tick = k;
    s.world.time = k / 60.0;
    s.world.ball.position = {-0.5 + 0.1 * s.world.time, 0.0};
    s.world.robot(Team::Blue, 0).pose.position = {0.0, -0.5 + 0.05 * s.world.time};
    rec.snapshots.push_back(s);
  }
  vsss::sim::TeamLabels early{{"a", "b", "c"}, "waiting", "Root"};
  vsss::sim::TeamLabels late{{"goalkeeper", "supporter", "attacker"}, "attacking", "Root > Go"};
  rec.label_changes.push_back({0, Team::Blue, early});
  rec.label_changes.push_back({300, Team::Blue, late});
  return rec;
}

}  // namespace

TEST_CASE("a frame from a recording has that tick's snapshot and the labels in force") {
  const auto rec = rolling();
  const FrameInput before = frameInput(rec, 299, 0.0);
  CHECK(before.snapshot == rec.snapshots[299]);
  CHECK(before.labels[0].team_state == "waiting");
  const FrameInput after = frameInput(rec, 450, 0.0);
  CHECK(after.labels[0].robots[2] == "attacker");
  CHECK(after.labels[0].active_path == "Root > Go");
  CHECK(after.labels[1].team_state.empty());
  CHECK(after.trails.ball.empty());
}

TEST_CASE("trails cover the last seconds, oldest first, ending at the present") {
  const auto rec = rolling();
  const FrameInput in = frameInput(rec, 300, 2.0);
  REQUIRE(in.trails.ball.size() >= 100);
  CHECK(in.trails.ball.size() <= 240);
  CHECK(in.trails.ball.back() == rec.snapshots[300].world.ball.position);
  CHECK(in.trails.ball.front().x == Approx(-0.5 + 0.1 * 3.0).margin(0.002));  // 2 s back
  CHECK(in.trails.robots[0][0].size() == in.trails.ball.size());
  for (std::size_t i = 1; i < in.trails.ball.size(); ++i) {
    CHECK(in.trails.ball[i].x > in.trails.ball[i - 1].x);
  }
  // A long window is subsampled; the start of the recording bounds it.
  const FrameInput all = frameInput(rec, 599, 60.0);
  CHECK(all.trails.ball.size() <= 240);
  CHECK(all.trails.ball.back() == rec.snapshots[599].world.ball.position);
  CHECK(all.trails.ball.front().x == Approx(-0.5).margin(0.01));
}

TEST_CASE("an index past the end is clamped and an empty recording is bad input") {
  const auto rec = rolling();
  CHECK(frameInput(rec, 100000, 1.0).snapshot.world.tick == 599);
  CHECK_THROWS_AS(frameInput(vsss::sim::Recording{}, 0), std::invalid_argument);
}

TEST_CASE("the half's clock runs in GAME_ON only and each command's age counts from its tick") {
  auto rec = rolling();
  // STOP at tick 120 (half time 2.0 s), GAME_ON again at tick 240.
  using vsss::sim::Foul;
  for (std::size_t k = 0; k < rec.snapshots.size(); ++k) {
    auto& c = rec.snapshots[k].command;
    c.half = vsss::sim::Half::First;
    if (k < 120) {
      c.foul = Foul::GameOn;
    } else if (k < 240) {
      c.foul = Foul::Stop;
      c.half_time = 2.0;
    } else {
      c.foul = Foul::GameOn;
      c.half_time = 2.0;
    }
  }
  rec.events.push_back({120, vsss::sim::EventKind::Referee, std::nullopt, "STOP"});
  rec.events.push_back({150, vsss::sim::EventKind::Note, Team::Blue, "bt Coach: RUNNING"});
  rec.events.push_back({240, vsss::sim::EventKind::Referee, std::nullopt, "GAME_ON"});
  const FrameInput start = frameInput(rec, 60, 0.0);
  CHECK(start.command_age == Approx(1.0));  // no event yet: in force since the start
  CHECK(start.half_clock == Approx(1.0));
  const FrameInput stopped = frameInput(rec, 200, 0.0);
  CHECK(stopped.command_age == Approx(80 / 60.0));
  CHECK(stopped.half_clock == Approx(2.0));  // the clock stands still in STOP
  const auto ticks = refereeTicks(rec);
  CHECK(ticks == std::vector<std::int64_t>{120, 240});
  const FrameInput playing = frameInput(rec, 300, 0.0, &ticks);
  CHECK(playing.command_age == Approx(1.0));
  CHECK(playing.half_clock == Approx(3.0));
}
