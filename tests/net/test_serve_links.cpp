// vsss serve's links to remote teams, in-process over 127.0.0.1: frames stream before the game so
// that listen-first clients find the server; a dead team costs at most the command timeout and
// a long silence abandons the game; each team is bound to the address it first spoke from; one
// client may drive both teams over one vision stream.
#include <catch2/catch.hpp>
#include <chrono>
#include <sstream>
#include <thread>

#include "net_fixtures.h"
#include "vsss/net/server.h"
#include "vsss/sim/builtin_policies.h"

using namespace vsss;
using net::testing::loopback;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

net::WirePacket spin(sim::Team team, std::optional<std::int64_t> tick) {
  net::WirePacket p;
  for (std::uint32_t i = 0; i < 3; ++i) p.commands.push_back({i, team, 30, -30});
  if (tick) p.tag = net::CommandTag{*tick, false};
  return p;
}

sim::MatchConfig noReferee() {
  sim::MatchConfig config;
  config.referee.automatic = false;
  config.begin_with_kickoff = false;
  config.vision = {0.0, 0.0, 0};
  return config;
}

// Blue remote (listening sockets of the test's own), yellow idle.
struct OneRemote {
  net::UdpSocket vision = net::UdpSocket::listen(loopback(0), "test vision");
  net::UdpSocket referee = net::UdpSocket::listen(loopback(0), "test referee");
  net::ServeOptions options;
  OneRemote() {
    options.commands = loopback(0);
    options.placements = loopback(0);
    options.vision[0] = vision.local();
    options.referee[0] = referee.local();
  }
};

}  // namespace

TEST_CASE("serve: frames stream before the game, so a client that listens first is heard") {
  OneRemote r;
  r.options.connect_timeout = 5.0;
  std::ostringstream log;
  net::Hub hub(r.options, {true, false}, {}, log);
  sim::World world;
  world.place(sim::kickoffLineup({}));
  std::optional<net::Vision> first;  // written by the client thread, read after join
  std::thread client([&] {           // says nothing until it has seen a frame, as FIRASim tools do
    const net::UdpSocket out = net::UdpSocket::sender();
    for (int k = 0; k < 500 && !first; ++k) {
      if (net::waitReadable({&r.vision}, 0.01).empty()) continue;
      first = net::decodeVision(*r.vision.receive());
    }
    out.sendTo(hub.commandsEndpoint(), net::encodePacket(spin(sim::Team::Blue, std::nullopt)));
  });
  const auto start = Clock::now();
  const bool heard = hub.waitForTeams(world.state());
  const double waited = since(start);
  client.join();
  CHECK(heard);
  CHECK(waited < 4.0);
  REQUIRE(first);
  CHECK(first->frame.robots[0][0].pose.position.x ==
        world.state().robot(sim::Team::Blue, 0).pose.position.x);
  REQUIRE(first->tag);
  CHECK(first->tag->before_game);  // vsss play answers it with a hello, not a tick
  REQUIRE(hub.counters().team[0].peer);
  // Before the game a packet only says the team is there: nothing is in force yet.
  sim::Match match(noReferee(), std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<sim::IdlePolicy>());
  CHECK(hub.counters().team[0].command_packets == 0);
}

TEST_CASE("serve: a dead team costs at most --command-timeout, then the game runs on") {
  OneRemote r;
  r.options.frame_timeout = 1.0;  // a wait per tick would cost 1 s a tick
  r.options.command_timeout = 0.3;
  r.options.give_up = std::nullopt;
  std::ostringstream log;
  net::Hub hub(r.options, {true, false}, {}, log);
  sim::Match match(noReferee(), std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<sim::IdlePolicy>());
  hub.attach(&match);
  // The client answers 10 frames, then dies.
  std::thread client([&] {
    const net::UdpSocket out = net::UdpSocket::sender();
    for (int answered = 0; answered < 10;) {
      if (net::waitReadable({&r.vision}, 0.01).empty()) continue;
      while (auto d = r.vision.receive()) {
        const auto v = net::decodeVision(*d);
        if (!v || !v->tag) continue;
        out.sendTo(hub.commandsEndpoint(), net::encodePacket(spin(sim::Team::Blue, v->tag->tick)));
        ++answered;
      }
    }
  });
  for (int k = 0; k < 10; ++k) {
    hub.beforeStep(match);
    match.step();
  }
  client.join();
  const auto start = Clock::now();
  for (int k = 0; k < 300; ++k) {  // 5 s of play without the team
    hub.beforeStep(match);
    match.step();
  }
  const double wall = since(start);
  INFO(log.str());
  CHECK(wall < 5.0);  // 0.3 s of waiting in all, not 300 frame timeouts of 1 s
  const net::TeamLinkCounters& c = hub.counters().team[0];
  CHECK(c.stops == 1);
  CHECK(c.stopped_ticks > 250);
  CHECK(c.frame_timeouts <= 2);
  CHECK(match.world().state().robot(sim::Team::Blue, 0).wheel_left == 0.0);
  CHECK(log.str().find("its robots stop") != std::string::npos);
  // Nor is a stopped team waited for at a restart (1 s --placement-timeout): it gets the default.
  const sim::RefereeCommand kickoff{sim::Foul::Kickoff, sim::Team::Blue};
  const auto placing = Clock::now();
  CHECK_FALSE(hub.placement(sim::Team::Blue,
                            sim::restartView(kickoff, sim::Team::Blue, sim::Team::Blue, {0, 0}),
                            match.observe(sim::Team::Blue)));
  CHECK(since(placing) < 0.5);
}

TEST_CASE("serve: after --give-up seconds of silence the game is abandoned") {
  OneRemote r;
  r.options.command_timeout = 0.1;
  r.options.give_up = 0.5;
  std::ostringstream log;
  net::Hub hub(r.options, {true, false}, {}, log);
  sim::MatchConfig config = noReferee();
  config.referee.half_duration = 60.0;
  sim::Match match(config, std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<sim::IdlePolicy>());
  const auto start = Clock::now();
  const net::ServeRun run = net::serveMatch(match, hub);  // nobody ever answers
  CHECK(since(start) < 5.0);
  CHECK_FALSE(run.result.finished);
  REQUIRE(hub.counters().gave_up);
  CHECK(*hub.counters().gave_up == sim::Team::Blue);
  CHECK(hub.counters().gave_up_after > 0.5);
  CHECK(match.world().state().time < 2.0);  // 0.5 s of play, not 120
  CHECK(log.str().find("the game is abandoned") != std::string::npos);
}

TEST_CASE("serve: a team is bound to its first address; strangers are dropped and counted") {
  OneRemote r;
  r.options.realtime = true;
  std::ostringstream log;
  net::Hub hub(r.options, {true, false}, {}, log);
  sim::Match match(noReferee(), std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<sim::IdlePolicy>());
  hub.attach(&match);
  const net::UdpSocket team = net::UdpSocket::listen(loopback(0), "test team");
  const net::UdpSocket stranger = net::UdpSocket::listen(loopback(0), "test stranger");
  team.sendTo(hub.commandsEndpoint(), net::encodePacket(spin(sim::Team::Blue, std::nullopt)));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  hub.beforeStep(match);
  net::WirePacket stop;  // another program's packet for the same team: it would stop the robots
  for (std::uint32_t i = 0; i < 3; ++i) stop.commands.push_back({i, sim::Team::Blue, 0, 0});
  for (int k = 0; k < 3; ++k) stranger.sendTo(hub.commandsEndpoint(), net::encodePacket(stop));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (int k = 0; k < 30; ++k) {
    hub.beforeStep(match);
    match.step();
  }
  // Placements: the team's own (not asked for: late), then a stranger's, which is dropped.
  net::WirePlacement placed;
  placed.team = sim::Team::Blue;
  team.sendTo(hub.placementsEndpoint(), net::encodePlacement(placed));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  hub.beforeStep(match);
  stranger.sendTo(hub.placementsEndpoint(), net::encodePlacement(placed));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  hub.beforeStep(match);
  const net::TeamLinkCounters& c = hub.counters().team[0];
  REQUIRE(c.peer);
  CHECK(*c.peer == team.local());
  CHECK(c.late_placements == 1);
  CHECK(c.strangers == 3 + 1);
  REQUIRE(c.first_stranger);
  CHECK(*c.first_stranger == stranger.local());
  CHECK(match.world().state().robot(sim::Team::Blue, 0).wheel_left > 25.0);  // still spinning
  CHECK(log.str().find("dropped a packet for the blue team from " + stranger.local().str()) !=
        std::string::npos);
}

TEST_CASE("serve: one client drives both teams over one vision stream, with replacements") {
  net::UdpSocket vision = net::UdpSocket::listen(loopback(0), "test vision");
  net::ServeOptions o;
  o.commands = loopback(0);
  o.placements = loopback(0);
  o.vision = {vision.local(), vision.local()};
  o.referee = {loopback(9), loopback(9)};  // discard: nobody listens
  o.replacement_free = true;
  o.frame_timeout = 5.0;
  o.command_timeout = 5.0;
  o.placement_timeout = 0.05;  // the half-time kickoff: nobody answers on the placement port
  std::ostringstream log;
  net::Hub hub(o, {true, true}, {}, log);
  REQUIRE(hub.oneClient());
  sim::MatchConfig config = noReferee();
  config.referee.half_duration = 0.5;  // 60 ticks
  std::atomic<bool> stop{false};
  std::atomic<int> tagged{0};
  std::thread client([&] {  // one socket; waits for vision; answers every frame for both teams
    const net::UdpSocket out = net::UdpSocket::sender();
    bool placed = false;
    while (!stop) {
      if (net::waitReadable({&vision}, 0.01).empty()) continue;
      while (auto d = vision.receive()) {
        const auto v = net::decodeVision(*d);
        if (!v || v->tag) ++tagged;  // the league's frames only: the true state for both
        net::WirePacket p = spin(sim::Team::Blue, std::nullopt);
        for (std::uint32_t i = 0; i < 3; ++i) p.commands.push_back({i, sim::Team::Yellow, -20, 20});
        if (!placed) {
          p.replace = net::WireReplacement{sim::BallState{{0.3, -0.2}, {0, 0}}, {}};
          placed = true;
        }
        out.sendTo(hub.commandsEndpoint(), net::encodePacket(p));
      }
    }
  });
  sim::World before;
  before.place(sim::kickoffLineup({}));
  CHECK(hub.waitForTeams(before.state()));
  sim::Match match(config, std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<net::RemoteTeam>(hub, sim::Team::Yellow));
  const net::ServeRun run = net::serveMatch(match, hub);
  stop = true;
  client.join();
  CHECK(run.result.finished);
  CHECK(tagged == 0);
  const net::NetCounters& c = hub.counters();
  INFO(log.str());
  CHECK(c.replacements_applied == 1);
  CHECK(c.team[0].frame_timeouts == 0);
  CHECK(c.team[0].command_packets >= 59);
  CHECK(c.team[1].command_packets >= 59);
  CHECK(c.team[0].frames_sent == run.frames);  // one stream: blue's turn sends it
  CHECK(c.team[1].frames_sent == 0);
  const sim::WorldState& s = match.world().state();
  CHECK(s.robot(sim::Team::Blue, 0).wheel_left > 25.0);
  CHECK(s.robot(sim::Team::Yellow, 0).wheel_left < -15.0);
}

TEST_CASE("serve: one client for both teams answers the automatic referee for both") {
  net::UdpSocket vision = net::UdpSocket::listen(loopback(0), "test vision");
  net::UdpSocket referee = net::UdpSocket::listen(loopback(0), "test referee");
  net::ServeOptions o;
  o.commands = loopback(0);
  o.placements = loopback(0);
  o.vision = {vision.local(), vision.local()};
  o.referee = {referee.local(), referee.local()};
  o.frame_timeout = 5.0;
  o.placement_timeout = 5.0;
  o.command_timeout = 5.0;
  std::ostringstream log;
  net::Hub hub(o, {true, true}, {}, log);
  std::atomic<bool> stop{false};
  std::atomic<int> tagged{0};
  std::atomic<int> restarts{0};
  std::thread client([&] {  // one socket: commands for both teams, a placement from each
    const net::UdpSocket out = net::UdpSocket::sender();
    while (!stop) {
      if (net::waitReadable({&vision, &referee}, 0.01).empty()) continue;
      while (auto d = referee.receive()) {
        const auto m = net::decodeReferee(*d);
        if (!m || m->tag) ++tagged;
        if (!m || !sim::needsPlacement(m->command.foul)) continue;
        ++restarts;
        for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
          net::WirePlacement p;  // no robots: the referee's default
          p.team = t;
          out.sendTo(hub.placementsEndpoint(), net::encodePlacement(p));
        }
      }
      while (auto d = vision.receive()) {
        net::WirePacket p = spin(sim::Team::Blue, std::nullopt);
        for (std::uint32_t i = 0; i < 3; ++i) p.commands.push_back({i, sim::Team::Yellow, 0, 0});
        out.sendTo(hub.commandsEndpoint(), net::encodePacket(p));
      }
    }
  });
  CHECK(hub.waitForTeams(sim::WorldState{}));
  sim::MatchConfig config;
  config.referee.half_duration = 1.0;
  sim::Match match(config, std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<net::RemoteTeam>(hub, sim::Team::Yellow));
  const net::ServeRun run = net::serveMatch(match, hub);
  stop = true;
  client.join();
  INFO(log.str());
  CHECK(run.result.finished);
  CHECK(tagged == 0);    // the league's commands, once for both teams
  CHECK(restarts >= 2);  // the kickoffs of both halves (a resent command is answered again)
  const net::NetCounters& c = hub.counters();
  for (int t = 0; t < 2; ++t) {
    CHECK(c.team[t].placements_received >= 2);
    CHECK(c.team[t].placement_timeouts == 0);
    CHECK(c.team[t].frame_timeouts == 0);
  }
}

TEST_CASE("serve: waiting for a dead team does not count as the live team's silence") {
  net::UdpSocket blue_vision = net::UdpSocket::listen(loopback(0), "test blue vision");
  net::UdpSocket yellow_vision = net::UdpSocket::listen(loopback(0), "test yellow vision");
  net::ServeOptions o;
  o.commands = loopback(0);
  o.placements = loopback(0);
  o.vision = {blue_vision.local(), yellow_vision.local()};
  o.referee = {loopback(9), loopback(13)};  // nobody listens (discard, daytime)
  o.frame_timeout = 1.0;
  o.command_timeout = 0.3;
  std::ostringstream log;
  net::Hub hub(o, {true, true}, {}, log);
  REQUIRE_FALSE(hub.oneClient());
  sim::Match match(noReferee(), std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<net::RemoteTeam>(hub, sim::Team::Yellow));
  hub.attach(&match);
  std::atomic<bool> stop{false};
  std::thread blue([&] {  // answers every frame; yellow never says anything
    const net::UdpSocket out = net::UdpSocket::sender();
    while (!stop) {
      if (net::waitReadable({&blue_vision}, 0.01).empty()) continue;
      while (auto d = blue_vision.receive()) {
        const auto v = net::decodeVision(*d);
        if (!v || !v->tag) continue;
        out.sendTo(hub.commandsEndpoint(), net::encodePacket(spin(sim::Team::Blue, v->tag->tick)));
      }
    }
  });
  for (int k = 0; k < 60; ++k) {
    hub.beforeStep(match);
    match.step();
  }
  stop = true;
  blue.join();
  INFO(log.str());
  const net::NetCounters& c = hub.counters();
  CHECK(c.team[1].stops == 1);
  CHECK(c.team[0].stops == 0);  // the 0.3 s spent on yellow was not blue's silence
  CHECK(c.team[0].frame_timeouts == 0);
  CHECK(match.world().state().robot(sim::Team::Blue, 0).wheel_left > 25.0);
}
