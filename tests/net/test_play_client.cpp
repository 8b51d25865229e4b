// vsss play against a league simulator (plain FIRASim frames, no vsss-bt tags) and a referee
// that is not there, then one that speaks: 16 ms frames taken in `step` order, duplicates and
// out-of-order frames skipped, gaps counted, GAME_ON assumed until the referee speaks, no
// motion outside GAME_ON, a placement for each restart. 127.0.0.1 only.
#include <catch2/catch.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "net_fixtures.h"
#include "vsss/net/client.h"
#include "vsss/sim/builtin_policies.h"

using namespace vsss;
using net::testing::freePort;
using net::testing::loopback;

namespace {

net::WireFrame leagueFrame(std::uint32_t step) {
  net::WireFrame f;
  f.step_ms = step;
  f.has_ball = true;
  f.ball.position = {0.3, 0.1};
  for (int t = 0; t < sim::kTeams; ++t) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      f.robots[t][i].pose = {{(t == 0 ? -0.5 : 0.5), 0.3 * (i - 1)}, t == 0 ? 0.0 : sim::kPi};
      f.present[t][i] = true;
    }
  }
  return f;
}

// The wheel commands of the next non-hello packet, waiting up to 2 s.
std::optional<net::WirePacket> nextCommands(const net::UdpSocket& s) {
  for (int k = 0; k < 200; ++k) {
    if (net::waitReadable({&s}, 0.01).empty()) continue;
    while (auto d = s.receive()) {
      auto p = net::decodePacket(*d);
      if (p && !(p->tag && p->tag->hello)) return p;
    }
  }
  return std::nullopt;
}

bool moving(const net::WirePacket& p) {
  for (const auto& c : p.commands) {
    if (c.left != 0.0 || c.right != 0.0) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("play: FIRASim frames without a referee, then VSSReferee's commands") {
  const net::UdpSocket commands = net::UdpSocket::listen(loopback(0), "test commands");
  const net::UdpSocket placements = net::UdpSocket::listen(loopback(0), "test placements");
  net::PlayOptions o;
  o.team = sim::Team::Yellow;
  o.commands = commands.local();
  o.placements = placements.local();
  std::ostringstream log;
  std::optional<net::PlayClient> client_slot;
  net::testing::retryOnPortClash([&] {
    o.vision = loopback(freePort());
    o.referee = loopback(freePort());
    client_slot.emplace(o, std::make_unique<sim::ChaserPolicy>(), log);
  });
  net::PlayClient& client = *client_slot;
  std::atomic<bool> stop{false};
  std::thread player([&] { client.run(&stop); });

  const net::UdpSocket out = net::UdpSocket::sender();
  const auto frame = [&](std::uint32_t step) {
    out.sendTo(o.vision, net::encodeVision(leagueFrame(step), {}, std::nullopt));
  };
  const auto referee = [&](sim::Foul foul) {
    net::RefereeMessage m;
    m.command = {foul, foul == sim::Foul::Kickoff ? std::optional(sim::Team::Blue) : std::nullopt,
                 sim::Quadrant::None, sim::Half::First, 1.0};
    out.sendTo(o.referee, net::encodeReferee(m, {}));
  };

  // No referee: GAME_ON is assumed and the chaser drives.
  frame(0);
  auto p = nextCommands(commands);
  REQUIRE(p);
  CHECK(p->commands.size() == 3);
  CHECK(p->commands[0].team == sim::Team::Yellow);
  CHECK(moving(*p));
  CHECK_FALSE(p->tag);  // plain FIRASim packets
  frame(16);
  REQUIRE(nextCommands(commands));
  frame(16);  // duplicated
  frame(0);   // out of order
  frame(80);  // frames 32, 48, 64 lost
  REQUIRE(nextCommands(commands));

  // The referee speaks: STOP (twice, as VSSReferee repeats) holds the robots still.
  referee(sim::Foul::Stop);
  referee(sim::Foul::Stop);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  frame(96);
  p = nextCommands(commands);
  REQUIRE(p);
  CHECK_FALSE(moving(*p));
  // A restart gets a placement (the chaser proposes none: an empty one, the default).
  referee(sim::Foul::Kickoff);
  std::optional<net::WirePlacement> placed;
  for (int k = 0; k < 200 && !placed; ++k) {
    if (net::waitReadable({&placements}, 0.01).empty()) continue;
    if (auto d = placements.receive()) placed = net::decodePlacement(*d);
  }
  REQUIRE(placed);
  CHECK(placed->team == sim::Team::Yellow);
  CHECK(placed->robots.empty());
  referee(sim::Foul::GameOn);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  frame(112);
  p = nextCommands(commands);
  REQUIRE(p);
  CHECK(moving(*p));

  stop = true;
  player.join();
  const net::PlayCounters& c = client.counters();
  CHECK(c.frames == 5);
  CHECK(c.duplicate_frames == 1);
  CHECK(c.old_frames == 1);
  CHECK(c.lost_frames == 3);
  CHECK(c.referee_commands == 3);
  CHECK(c.duplicate_referee == 1);
  CHECK(log.str().find("no referee heard") != std::string::npos);
}
