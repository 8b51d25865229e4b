// The league's messages against the simulator's types: what crosses the wire comes back bit for
// bit, and bytes that are not a message are refused without a crash.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "net_fixtures.h"
#include "vsss/net/wire.h"
#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/match.h"

using namespace vsss;
using net::testing::sameBits;

namespace {

bool sameRobot(const sim::RobotState& a, const sim::RobotState& b) {
  return sameBits(a.pose.position.x, b.pose.position.x) &&
         sameBits(a.pose.position.y, b.pose.position.y) &&
         sameBits(a.pose.heading, b.pose.heading) && sameBits(a.velocity.x, b.velocity.x) &&
         sameBits(a.velocity.y, b.velocity.y) && sameBits(a.angular_velocity, b.angular_velocity);
}

}  // namespace

TEST_CASE("wire: a noisy, late observation crosses the world frame and protobuf bit for bit") {
  sim::MatchConfig config;
  config.seed = 11;
  config.vision = {0.004, 0.03, 2};
  config.begin_with_kickoff = false;
  sim::Match match(config, std::make_unique<sim::ChaserPolicy>(),
                   std::make_unique<sim::ChaserPolicy>());
  int checked = 0;
  for (int k = 0; k < 900; ++k) {
    match.step();
    if (k % 7 != 0) continue;
    for (sim::Team team : {sim::Team::Blue, sim::Team::Yellow}) {
      const sim::Observation obs = match.observe(team);
      const sim::Team left = match.world().state().left_team;
      int inexact = 0;
      const net::Seen seen = net::seenFromObservation(obs, team, left, &inexact);
      REQUIRE(inexact == 0);
      const std::string bytes =
          net::encodeVision(seen.frame, config.field, net::VisionTag{obs.tick, left, 4, team});
      const auto v = net::decodeVision(bytes);
      REQUIRE(v);
      REQUIRE(v->tag);
      CHECK(v->tag->tick == obs.tick);
      CHECK(v->tag->observer == team);
      const net::Seen back{v->tag->tick, v->tag->left_team, v->frame, seen.last_command,
                           seen.playing};
      const sim::Observation o = net::observationFromSeen(back, team, obs.dt, obs.field, obs.robot);
      CHECK(o.tick == obs.tick);
      CHECK(sameBits(o.time, obs.time));
      CHECK(sameBits(o.ball.position.x, obs.ball.position.x));
      CHECK(sameBits(o.ball.position.y, obs.ball.position.y));
      CHECK(sameBits(o.ball.velocity.x, obs.ball.velocity.x));
      CHECK(sameBits(o.ball.velocity.y, obs.ball.velocity.y));
      for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
        CHECK(sameRobot(o.own[i], obs.own[i]));
        CHECK(sameRobot(o.opponents[i], obs.opponents[i]));
      }
      CHECK(o.referee == obs.referee);
      CHECK(o.playing == obs.playing);
      ++checked;
    }
  }
  CHECK(checked > 200);
}

// An own-frame heading is the half turn of a world heading; the world frame must carry a value
// that turns into it again bit for bit (the turn itself rounds, so it is not its own inverse).
TEST_CASE("wire: every turned heading has a world-frame value that turns back into it exactly") {
  const sim::TeamFrame turned(sim::Team::Yellow, sim::Team::Blue);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-sim::kPi, sim::kPi);
  std::vector<double> headings = {sim::kPi,     -0.0,          0.0,
                                  sim::kPi / 2, -sim::kPi / 2, std::nextafter(-sim::kPi, 0.0),
                                  1e-300,       -1e-300};
  for (int i = 0; i < 200000; ++i) headings.push_back(u(rng));
  for (int e = 1; e < 60; ++e) headings.push_back(std::ldexp(u(rng), -e));
  int missing = 0;
  int not_own_inverse = 0;
  for (double world : headings) {
    const double own = turned.heading(world);
    if (!sameBits(turned.heading(own), world)) ++not_own_inverse;
    const auto w = net::headingPreimage(turned, own);
    if (!w || !sameBits(turned.heading(*w), own)) ++missing;
  }
  CHECK(missing == 0);
  CHECK(not_own_inverse > 1000);  // why the search is needed at all
}

TEST_CASE("wire: a referee command with its lockstep tag comes back whole") {
  net::RefereeMessage m;
  m.command = {sim::Foul::FreeBall, std::nullopt, sim::Quadrant::Q3, sim::Half::Second, 12.25};
  net::Seen seen;
  seen.tick = 4321;
  seen.left_team = sim::Team::Yellow;
  seen.frame.has_ball = true;
  seen.frame.ball.position = {0.123456789012345, -0.3};
  seen.last_command = m.command;
  m.tag = net::RefereeTag{17, sim::Team::Yellow, seen, std::nullopt, false};
  m.tag->placement = net::PlacementRequest{seen, sim::Foul::FreeBall, true, {-0.375, -0.4}};
  const auto back = net::decodeReferee(net::encodeReferee(m, {}));
  REQUIRE(back);
  CHECK(back->command == m.command);
  REQUIRE(back->tag);
  CHECK(back->tag->index == 17);
  CHECK(back->tag->team == sim::Team::Yellow);
  CHECK(back->tag->seen->tick == 4321);
  CHECK(back->tag->seen->left_team == sim::Team::Yellow);
  CHECK(sameBits(back->tag->seen->frame.ball.position.x, 0.123456789012345));
  REQUIRE(back->tag->placement);
  CHECK(back->tag->placement->ours);
  CHECK(back->tag->placement->ball == sim::Vec2{-0.375, -0.4});
}

TEST_CASE("wire: a league referee's plain command has no tag, and bad bytes are refused") {
  net::RefereeMessage plain;
  plain.command = {sim::Foul::Kickoff, sim::Team::Blue, sim::Quadrant::None, sim::Half::First, 0};
  const std::string bytes = net::encodeReferee(plain, {});
  const auto back = net::decodeReferee(bytes);
  REQUIRE(back);
  CHECK_FALSE(back->tag);
  CHECK(back->command == plain.command);

  CHECK_FALSE(net::decodeReferee(std::string("\xff\xff\xff\xff", 4)));
  CHECK_FALSE(net::decodePacket(std::string("\x0a\x40\x0a", 3)));  // a Commands cut short
  net::WirePacket p;
  p.commands.push_back({1, sim::Team::Blue, 3.5, -2.0});
  p.tag = net::CommandTag{99, false};
  const std::string packet = net::encodePacket(p);
  CHECK_FALSE(net::decodePacket(packet.substr(0, packet.size() / 2)));
  const auto whole = net::decodePacket(packet);
  REQUIRE(whole);
  REQUIRE(whole->commands.size() == 1);
  CHECK(whole->commands[0].left == 3.5);
  CHECK(whole->tag->answers_tick == 99);
}

TEST_CASE("wire: a placement keeps its radians through VSSReferee's degrees") {
  const sim::TeamPlacement own = {sim::Pose{{-0.675, 0.0}, 0.1234567890123},
                                  sim::Pose{{-0.2, 0.1}, -3.0}, sim::Pose{{-0.4, -0.2}, 2.5}};
  const net::WirePlacement p = net::placementOf(own, sim::Team::Yellow, sim::Team::Blue, 3);
  const auto back = net::decodePlacement(net::encodePlacement(p));
  REQUIRE(back);
  CHECK(back->team == sim::Team::Yellow);
  CHECK(back->answers_index == 3u);
  REQUIRE(back->robots.size() == 3);
  const sim::TeamFrame frame(sim::Team::Yellow, sim::Team::Blue);
  for (int i = 0; i < 3; ++i) {
    CHECK(back->robots[i].position == frame.point(own[i].position));
    REQUIRE(back->robots[i].radians);
    CHECK(sameBits(*back->robots[i].radians, frame.heading(own[i].heading)));
    CHECK(back->robots[i].degrees == Approx(frame.heading(own[i].heading) * 180 / sim::kPi));
  }
}
