// vsss play against a recorded FIRASim + VSSReferee game (tests/data/league/PROVENANCE.md): the
// recorded frames and referee commands, encoded as FIRASim's and VSSReferee's datagrams again and
// sent in the recorded order to a client on 127.0.0.1. VSSReferee never changes ends, so with the
// default --side auto each team's placements stay at its kickoff end through both halves, and the
// HALT at the end of the second half ends the client's game.
#include <catch2/catch.hpp>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "net_fixtures.h"
#include "vsss/app/policies.h"
#include "vsss/net/client.h"

using namespace vsss;
using net::testing::freePort;
using net::testing::loopback;

namespace {

struct Event {
  std::optional<net::WireFrame> frame;
  std::optional<sim::RefereeCommand> command;
};

std::optional<sim::Team> teamOf(const std::string& s) {
  if (s == "BLUE") return sim::Team::Blue;
  if (s == "YELLOW") return sim::Team::Yellow;
  return std::nullopt;
}

sim::Half halfOf(const std::string& s) {
  if (s == "FIRST_HALF") return sim::Half::First;
  if (s == "SECOND_HALF") return sim::Half::Second;
  if (s == "OVERTIME_FIRST_HALF") return sim::Half::OvertimeFirst;
  if (s == "OVERTIME_SECOND_HALF") return sim::Half::OvertimeSecond;
  if (s == "PENALTY_SHOOTOUTS") return sim::Half::PenaltyShootouts;
  return sim::Half::None;
}

sim::Quadrant quadrantOf(const std::string& s) {
  if (s.size() == 10 && s.rfind("QUADRANT_", 0) == 0) {
    return static_cast<sim::Quadrant>(s[9] - '0');
  }
  return sim::Quadrant::None;
}

std::vector<Event> loadFixture(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::vector<Event> events;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string kind;
    s >> kind;
    Event e;
    if (kind == "F") {
      net::WireFrame f;
      double v[4];
      s >> f.step_ms >> v[0] >> v[1] >> v[2] >> v[3];
      f.has_ball = true;
      f.ball.position = {v[0], v[1]};
      f.ball.velocity = {v[2], v[3]};
      for (int t = 0; t < sim::kTeams; ++t) {
        for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
          sim::RobotState& r = f.robots[t][i];
          s >> r.pose.position.x >> r.pose.position.y >> r.pose.heading >> r.velocity.x >>
              r.velocity.y;
          f.present[t][i] = true;
        }
      }
      REQUIRE(s);
      e.frame = f;
    } else if (kind == "R") {
      std::uint32_t step = 0;
      std::string foul, team, quadrant, half;
      double ts = 0;
      s >> step >> foul >> team >> quadrant >> ts >> half;
      REQUIRE(s);
      const auto f = sim::foulFromString(foul);
      REQUIRE(f);
      e.command = sim::RefereeCommand{*f, teamOf(team), quadrantOf(quadrant), halfOf(half), ts};
    } else {
      continue;
    }
    events.push_back(e);
  }
  return events;
}

template <class Decode>
auto nextDatagram(const net::UdpSocket& s, Decode decode) -> decltype(decode(std::string())) {
  for (int k = 0; k < 200; ++k) {
    if (net::waitReadable({&s}, 0.01).empty()) continue;
    while (auto d = s.receive()) {
      if (auto m = decode(*d)) return m;
    }
  }
  return std::nullopt;
}

struct Placed {
  sim::RefereeCommand restart;
  net::WirePlacement placement;
};

struct Replay {
  std::vector<Placed> placed;
  bool over = false;           // run() returned true
  bool ended_at_halt = false;  // ... right after the HALT, before the frames FIRASim sent on
  net::PlayCounters counters;
};

Replay replay(sim::Team team, bool swap_at_half) {
  const std::vector<Event> events =
      loadFixture(std::string(VSSS_SOURCE_DIR) + "/tests/data/league/vssreferee_game2.txt");
  const net::UdpSocket commands = net::UdpSocket::listen(loopback(0), "test commands");
  const net::UdpSocket placements = net::UdpSocket::listen(loopback(0), "test placements");
  net::PlayOptions o;
  o.team = team;
  o.swap_at_half = swap_at_half;
  o.commands = commands.local();
  o.placements = placements.local();
  std::ostringstream log;
  std::optional<net::PlayClient> client;
  net::testing::retryOnPortClash([&] {
    o.vision = loopback(freePort());
    o.referee = loopback(freePort());
    client.emplace(o, app::makePolicy(team == sim::Team::Blue ? "bt" : "fsm"), log);
  });
  std::atomic<bool> stop{false};
  std::atomic<bool> over{false};
  std::atomic<bool> done{false};
  std::thread player([&] {
    over = client->run(&stop);
    done = true;
  });

  Replay r;
  const net::UdpSocket out = net::UdpSocket::sender();
  const auto packet = [](const std::string& d) {
    auto p = net::decodePacket(d);
    return p && !(p->tag && p->tag->hello) ? p : std::nullopt;
  };
  bool halted = false;
  for (const Event& e : events) {
    if (halted) {  // FIRASim streams on after HALT: the client has left
      for (int k = 0; k < 100 && !done; ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      r.ended_at_halt = done;
      break;
    }
    if (e.frame) {
      out.sendTo(o.vision, net::encodeVision(*e.frame, {}, std::nullopt));
      REQUIRE(nextDatagram(commands, packet));
      continue;
    }
    net::RefereeMessage m{*e.command, std::nullopt};
    // VSSReferee repeats its command; the recording kept each once.
    out.sendTo(o.referee, net::encodeReferee(m, {}));
    out.sendTo(o.referee, net::encodeReferee(m, {}));
    if (sim::needsPlacement(e.command->foul)) {
      const auto p = nextDatagram(placements, net::decodePlacement);
      REQUIRE(p);
      r.placed.push_back({*e.command, *p});
    }
    halted = e.command->foul == sim::Foul::Halt;
  }
  if (!done) stop = true;
  player.join();
  r.over = over;
  r.counters = client->counters();
  INFO(log.str());
  CHECK(r.counters.malformed == 0);
  return r;
}

// A placement with a robot within 0.15 m of `team`'s own goal line (the keeper) when it defends
// -x (left) or +x.
bool keeperAt(const net::WirePlacement& p, bool left) {
  for (const auto& r : p.robots) {
    if (left ? r.position.x <= -0.6 : r.position.x >= 0.6) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("play: a recorded VSSReferee game keeps the ends through both halves and ends at HALT") {
  for (sim::Team team : {sim::Team::Blue, sim::Team::Yellow}) {
    INFO("team " << sim::toString(team));
    const Replay r = replay(team, false);
    // Restarts: VSSReferee's start-up burst (one of each kind, no half), then the game's 23.
    // The recorder saw 33 placements from each team.
    REQUIRE(r.placed.size() == 33);
    int first = 0, second = 0;
    for (const Placed& p : r.placed) {
      INFO("restart " << sim::toString(p.restart.foul) << " in " << sim::toString(p.restart.half));
      CHECK(p.placement.team == team);
      CHECK(p.placement.robots.size() == 3);
      // Blue defended -x the whole game, yellow +x.
      CHECK(keeperAt(p.placement, team == sim::Team::Blue));
      first += p.restart.half == sim::Half::First;
      second += p.restart.half == sim::Half::Second;
    }
    CHECK(first > 5);
    CHECK(second > 5);
    CHECK(r.over);
    CHECK(r.ended_at_halt);
    CHECK(r.counters.halted);
    CHECK(r.counters.duplicate_referee == 81);  // each sent twice; the HALT's repeat not read
    REQUIRE(r.counters.vision_from);
    CHECK(r.counters.vision_from->loopback());
    CHECK(r.counters.strangers == 0);
  }
}

TEST_CASE("play: --swap-at-half changes ends in the second half of a recorded game") {
  const Replay r = replay(sim::Team::Blue, true);
  REQUIRE(r.placed.size() == 33);
  for (const Placed& p : r.placed) {
    INFO("restart " << sim::toString(p.restart.foul) << " in " << sim::toString(p.restart.half));
    CHECK(keeperAt(p.placement, p.restart.half != sim::Half::Second));
  }
  CHECK(r.over);
}
