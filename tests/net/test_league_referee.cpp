// vsss referee's network side against hand-made FIRASim frames: time from the frames' `step`
// (lost frames still tick, duplicates dropped), the command cycle and its timings, a goal seen
// in the vision answered by the other team's kickoff, the placements sent as replacement
// packets. 127.0.0.1 only.
#include <catch2/catch.hpp>
#include <chrono>
#include <sstream>
#include <thread>

#include "net_fixtures.h"
#include "vsss/net/league_referee.h"

using namespace vsss;
using net::testing::loopback;

namespace {

net::WireFrame kickoffFrame(std::int64_t tick, sim::Vec2 ball) {
  net::WireFrame f;
  f.step_ms = net::stepMs(tick, 1.0 / 60.0);
  f.has_ball = true;
  f.ball.position = ball;
  const sim::Placement p = sim::kickoffLineup(sim::FieldModel{}, sim::Team::Blue);
  for (int t = 0; t < sim::kTeams; ++t) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      f.robots[t][i].pose = *p.robots[t][i];
      f.present[t][i] = true;
    }
  }
  return f;
}

}  // namespace

TEST_CASE("referee: the automatic referee over FIRASim frames, by the frames' time") {
  const net::UdpSocket replacements = net::UdpSocket::listen(loopback(0), "test commands");
  const net::UdpSocket commands_in = net::UdpSocket::listen(loopback(0), "test referee");
  net::LeagueRefereeOptions o;
  o.commands = replacements.local();
  o.referee = {commands_in.local()};
  o.rules.half_duration = 60.0;
  o.first_kickoff = sim::Team::Blue;
  o.idle_exit = 0.5;
  std::ostringstream log;
  auto referee = net::testing::retryOnPortClash([&] {
    o.vision = loopback(net::testing::freePort());
    o.placements = loopback(net::testing::freePort());
    return std::make_unique<net::LeagueReferee>(o, log);
  });
  bool over = true;
  std::thread run([&] { over = referee->run(); });

  const net::UdpSocket out = net::UdpSocket::sender();
  const sim::Vec2 centre{0.0, 0.0};
  const sim::Vec2 in_right_goal{0.75 + 0.05, 0.0};  // wholly past yellow's goal line
  for (std::int64_t tick = 0; tick <= 1200; ++tick) {
    if (tick > 700 && tick < 720) continue;  // lost frames: the referee still ticks
    const bool goal = tick >= 600 && tick < 1080;
    const std::string bytes =
        net::encodeVision(kickoffFrame(tick, goal ? in_right_goal : centre), {}, std::nullopt);
    out.sendTo(o.vision, bytes);
    if (tick == 100) out.sendTo(o.vision, bytes);  // a duplicate
    std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
  run.join();
  CHECK_FALSE(over);  // no full time: the frames stopped (--idle-exit)

  const auto& d = referee->decisions();
  std::vector<std::pair<std::int64_t, std::string>> got;
  for (const auto& x : d) {
    got.push_back(
        {x.tick, std::string(sim::toString(x.command.foul)) +
                     (x.command.team ? " " + std::string(sim::toString(*x.command.team)) : "")});
  }
  // The rules of vsss match (docs/REFEREE.md): STOP 4 s after a foul, 8 s after a goal, GAME_ON
  // 4 s after STOP; a goal by blue (the ball in the +x goal, blue defends -x) is yellow's kickoff.
  const std::vector<std::pair<std::int64_t, std::string>> expected{{0, "KICKOFF blue"},
                                                                   {240, "STOP"},
                                                                   {480, "GAME_ON"},
                                                                   {600, "KICKOFF yellow"},
                                                                   {1080, "STOP"}};
  CHECK(got == expected);
  CHECK(referee->referee().score() == sim::Score{1, 0});
  CHECK(referee->counters().old_frames == 1);
  CHECK(referee->counters().placements == 0);

  // The two placements went out as replacement packets: the kickoff line-up, ball at the centre.
  int packets = 0;
  while (auto bytes = replacements.receive()) {
    const auto p = net::decodePacket(*bytes);
    REQUIRE(p);
    REQUIRE(p->replace);
    REQUIRE(p->replace->ball);
    CHECK(p->replace->ball->position.x == Approx(0.0).margin(1e-9));
    CHECK(p->replace->robots.size() == 6);
    ++packets;
  }
  CHECK(packets == 2);
  // Every command went to the referee destination (repeats included).
  int sent = 0;
  while (commands_in.receive()) ++sent;
  CHECK(sent == referee->counters().commands_sent);
  CHECK(sent >= 5);
}
