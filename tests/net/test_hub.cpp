// vsss serve's hub in-process, over 127.0.0.1: bad datagrams are counted and dropped and change
// nothing; a silent team keeps its last command, or stops with the command timeout;
// replacements obey the referee.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <thread>

#include "net_fixtures.h"
#include "vsss/app/policies.h"
#include "vsss/net/client.h"
#include "vsss/net/server.h"
#include "vsss/sim/builtin_policies.h"

using namespace vsss;
using net::testing::freePort;
using net::testing::loopback;

namespace {

struct Served {
  sim::MatchResult result;
  net::NetCounters counters;
  std::string log;
  int lost = 0, doubled = 0, swapped = 0;  // by the relays
};

// Forwards datagrams from a port of its own to `to`, losing every 37th, sending every 23rd
// twice and swapping every 41st with the one after it.
class LossyRelay {
 public:
  explicit LossyRelay(net::Endpoint to)
      : in_(net::UdpSocket::listen(loopback(0), "relay")), to_(to) {
    thread_ = std::thread([this] { run(); });
  }
  ~LossyRelay() {
    stop_ = true;
    thread_.join();
  }
  net::Endpoint endpoint() const { return in_.local(); }
  int lost = 0, doubled = 0, swapped = 0;

 private:
  void run() {
    const net::UdpSocket out = net::UdpSocket::sender();
    std::optional<std::string> held;
    int n = 0;
    while (!stop_) {
      if (net::waitReadable({&in_}, 0.01).empty()) continue;
      while (auto d = in_.receive()) {
        ++n;
        if (n % 37 == 0) {
          ++lost;
          continue;
        }
        if (n % 41 == 0 && !held) {
          held = *d;
          ++swapped;
          continue;
        }
        out.sendTo(to_, *d);
        if (n % 23 == 0) {
          out.sendTo(to_, *d);
          ++doubled;
        }
        if (held) out.sendTo(to_, *held);
        held.reset();
      }
    }
  }
  net::UdpSocket in_;
  net::Endpoint to_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A short served game: blue is `vsss play --policy bt` in a thread, yellow is fsm in-process.
// `before` may send datagrams to the hub before the game starts; with `lossy`, every datagram
// between the two goes through a LossyRelay.
Served serveShortGameOnce(const std::function<void(const net::Hub&)>& before, bool lossy) {
  net::PlayOptions p;
  p.team = sim::Team::Blue;
  p.vision = loopback(freePort());
  p.referee = loopback(freePort());
  p.idle_exit = 30;
  std::optional<LossyRelay> vision, referee, commands, placements;
  if (lossy) {
    vision.emplace(p.vision);
    referee.emplace(p.referee);
  }
  net::ServeOptions o;
  o.commands = loopback(0);
  o.placements = loopback(0);
  o.vision[0] = lossy ? vision->endpoint() : p.vision;
  o.referee[0] = lossy ? referee->endpoint() : p.referee;
  o.frame_timeout = 10.0;  // generous under load: a timeout would change the game
  o.placement_timeout = 10.0;
  o.command_timeout = 10.0;
  std::ostringstream log;
  net::Hub hub(o, {true, false}, {}, log);
  if (lossy) {
    commands.emplace(hub.commandsEndpoint());
    placements.emplace(hub.placementsEndpoint());
  }
  p.commands = lossy ? commands->endpoint() : hub.commandsEndpoint();
  p.placements = lossy ? placements->endpoint() : hub.placementsEndpoint();
  std::ostringstream client_log;
  net::PlayClient client(p, app::makePolicy("bt"), client_log);
  before(hub);

  std::thread player([&] { client.run(); });
  sim::MatchConfig config;
  config.seed = 4;
  config.referee.half_duration = 2.0;
  config.vision = {0.002, 0.01, 0};
  hub.waitForTeams(sim::WorldState{});
  sim::Match match(config, std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   app::makePolicy("fsm"));
  const net::ServeRun run = net::serveMatch(match, hub);
  player.join();
  Served out{run.result, hub.counters(), log.str()};
  if (lossy) {
    for (auto* r : {&*vision, &*referee, &*commands, &*placements}) {
      out.lost += r->lost;
      out.doubled += r->doubled;
      out.swapped += r->swapped;
    }
  }
  return out;
}

// The same, with fresh ports when one the client was to listen on was taken first.
Served serveShortGame(const std::function<void(const net::Hub&)>& before, bool lossy = false) {
  return net::testing::retryOnPortClash([&] { return serveShortGameOnce(before, lossy); });
}

std::string packetWith(std::uint32_t id, sim::Team team, double left, double right) {
  net::WirePacket p;
  p.commands.push_back({id, team, left, right});
  return net::encodePacket(p);
}

}  // namespace

TEST_CASE(
    "serve: malformed datagrams are counted and dropped with a log line, and change nothing") {
  const Served clean = serveShortGame([](const net::Hub&) {});
  const Served dirty = serveShortGame([](const net::Hub& hub) {
    const net::UdpSocket s = net::UdpSocket::sender();
    const net::Endpoint cmd = hub.commandsEndpoint();
    const net::Endpoint place = hub.placementsEndpoint();
    const std::string good = packetWith(0, sim::Team::Blue, 1.0, 1.0);
    s.sendTo(cmd, std::string("\xff\xff\xff\xff garbage", 12));        // garbage
    s.sendTo(cmd, good.substr(0, good.size() - 3));                    // truncated
    s.sendTo(cmd, packetWith(0, sim::Team::Yellow, 5.0, 5.0));         // wrong team
    s.sendTo(cmd, packetWith(7, sim::Team::Blue, 5.0, 5.0));           // no robot 7
    s.sendTo(cmd, packetWith(1, sim::Team::Blue, std::nan(""), 1.0));  // NaN
    s.sendTo(cmd, packetWith(2, sim::Team::Blue, 1e9, 1.0));           // huge
    s.sendTo(cmd, packetWith(2, sim::Team::Blue, 1.0, -INFINITY));     // infinite
    net::WirePacket replace;  // the automatic referee does not allow it
    replace.replace = net::WireReplacement{sim::BallState{{0.3, 0.3}, {0, 0}}, {}};
    s.sendTo(cmd, net::encodePacket(replace));
    s.sendTo(place, std::string("\x0a\x05\x08", 3));  // truncated
    net::WirePlacement yellow;                        // yellow plays in-process
    yellow.team = sim::Team::Yellow;
    s.sendTo(place, net::encodePlacement(yellow));
  });

  REQUIRE(clean.result.finished);
  REQUIRE(dirty.result.finished);
  CHECK(dirty.result.final_hash == clean.result.final_hash);
  CHECK(dirty.result.score == clean.result.score);
  const net::NetCounters& c = dirty.counters;
  CHECK(c.malformed == 2 + 1);
  CHECK(c.wrong_team == 2);
  CHECK(c.unknown_robot == 1);
  CHECK(c.bad_wheel_speed == 3);
  CHECK(c.replacements_refused == 1);
  CHECK(c.team[0].frame_timeouts == 0);
  CHECK(clean.counters.malformed + clean.counters.wrong_team + clean.counters.bad_wheel_speed == 0);
  CHECK(dirty.log.find("dropped a command for blue robot 7: robot ids are 0-2") !=
        std::string::npos);
  CHECK(dirty.log.find("not a FIRASim Packet") != std::string::npos);
  CHECK(dirty.log.find("the yellow team is not remote") != std::string::npos);
  CHECK(dirty.log.find("not a VSSRef_Placement") != std::string::npos);
}

TEST_CASE("serve: lost, doubled and reordered datagrams cost time, not the game") {
  const Served clean = serveShortGame([](const net::Hub&) {});
  const Served lossy = serveShortGame([](const net::Hub&) {}, true);
  REQUIRE(lossy.result.finished);
  CHECK(lossy.lost > 20);
  CHECK(lossy.doubled > 20);
  CHECK(lossy.swapped > 20);
  CHECK(lossy.result.final_hash == clean.result.final_hash);
  CHECK(lossy.result.score == clean.result.score);
  CHECK(lossy.counters.team[0].frame_timeouts == 0);
  CHECK(lossy.counters.team[0].resends > 10);
}

namespace {

// A lockstep server (blue remote, yellow idle, no automatic referee: GAME_ON throughout) driven
// tick by tick, against a hand-made blue client that answers the first `answered` frames with
// full speed ahead and then falls silent. Returns blue robot 0's wheel speeds at the end.
struct SilentRun {
  double wheel_left = 0.0;
  net::NetCounters counters;
};

SilentRun runSilentClient(std::optional<double> command_timeout, int answered, int ticks) {
  net::ServeOptions o;
  o.commands = loopback(0);
  o.placements = loopback(0);
  const net::UdpSocket vision = net::UdpSocket::listen(loopback(0), "test vision");
  const net::UdpSocket referee = net::UdpSocket::listen(loopback(0), "test referee");
  o.vision[0] = vision.local();
  o.referee[0] = referee.local();
  o.frame_timeout = 0.01;
  o.command_timeout = command_timeout;
  o.replacement_free = true;
  std::ostringstream log;
  net::Hub hub(o, {true, false}, {}, log);

  std::atomic<bool> stop{false};
  std::thread client([&] {
    const net::UdpSocket out = net::UdpSocket::sender();
    int frames = 0;
    while (!stop) {
      if (net::waitReadable({&vision}, 0.01).empty()) continue;
      while (auto d = vision.receive()) {
        const auto v = net::decodeVision(*d);
        if (!v || !v->tag || frames++ >= answered) continue;
        net::WirePacket p;
        // Spinning in place: the robots keep their command and never run into anything.
        for (std::uint32_t i = 0; i < 3; ++i) p.commands.push_back({i, sim::Team::Blue, 30, -30});
        p.tag = net::CommandTag{v->tag->tick, false};
        out.sendTo(hub.commandsEndpoint(), net::encodePacket(p));
      }
    }
  });

  sim::MatchConfig config;
  config.referee.automatic = false;
  config.begin_with_kickoff = false;
  config.vision = {0.0, 0.0, 0};
  sim::Match match(config, std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<sim::IdlePolicy>());
  hub.attach(&match);
  for (int k = 0; k < ticks; ++k) {
    hub.beforeStep(match);
    match.step();
  }
  stop = true;
  client.join();
  return {match.world().state().robot(sim::Team::Blue, 0).wheel_left, hub.counters()};
}

}  // namespace

TEST_CASE("serve: a silent team's last command stays in force, and --command-timeout stops it") {
  const SilentRun kept = runSilentClient(std::nullopt, 20, 90);
  CHECK(kept.wheel_left > 25.0);  // 30 rad/s commanded 70 ticks ago, still spinning
  // Every silent frame waited in vain (a late answer under load may add one).
  CHECK(kept.counters.team[0].frame_timeouts >= 70);
  CHECK(kept.counters.team[0].stopped_ticks == 0);

  const SilentRun stopped = runSilentClient(0.5, 20, 90);
  CHECK(std::fabs(stopped.wheel_left) < 1.0);
  // Silent from tick 20; 0.5 s = 30 ticks later the robots stop and the server stops waiting.
  CHECK(stopped.counters.team[0].stopped_ticks >= 35);
  CHECK(stopped.counters.team[0].frame_timeouts <= 40);  // then it is not waited for
}

TEST_CASE("serve: with --referee none a replacement moves bodies unless they would overlap") {
  net::ServeOptions o;
  o.commands = loopback(0);
  o.placements = loopback(0);
  o.realtime = true;  // nobody answers: do not wait
  o.replacement_free = true;
  o.vision[0] = loopback(freePort());
  o.referee[0] = loopback(freePort());
  std::ostringstream log;
  net::Hub hub(o, {true, false}, {}, log);
  sim::MatchConfig config;
  config.referee.automatic = false;
  config.begin_with_kickoff = false;
  sim::Match match(config, std::make_unique<net::RemoteTeam>(hub, sim::Team::Blue),
                   std::make_unique<sim::IdlePolicy>());
  hub.attach(&match);
  const net::UdpSocket s = net::UdpSocket::sender();

  net::WirePacket ball;
  ball.replace = net::WireReplacement{sim::BallState{{0.3, -0.2}, {0.5, 0.0}}, {}};
  s.sendTo(hub.commandsEndpoint(), net::encodePacket(ball));
  net::WirePacket overlap;  // blue robot 0 onto blue robot 1
  const sim::Vec2 on = match.world().state().robot(sim::Team::Blue, 1).pose.position;
  overlap.replace =
      net::WireReplacement{std::nullopt, {{0, sim::Team::Blue, sim::Pose{on, 0.0}, true}}};
  s.sendTo(hub.commandsEndpoint(), net::encodePacket(overlap));
  net::WirePacket nan;
  nan.replace = net::WireReplacement{sim::BallState{{std::nan(""), 0.0}, {0, 0}}, {}};
  s.sendTo(hub.commandsEndpoint(), net::encodePacket(nan));

  const sim::Vec2 before = match.world().state().robot(sim::Team::Blue, 0).pose.position;
  hub.beforeStep(match);
  CHECK(match.world().state().ball.position == sim::Vec2{0.3, -0.2});
  CHECK(match.world().state().robot(sim::Team::Blue, 0).pose.position == before);
  CHECK(hub.counters().replacements_applied == 1);
  CHECK(hub.counters().replacements_invalid == 2);
  CHECK(log.str().find("dropped a replacement") != std::string::npos);
  match.step();  // the game goes on
  CHECK(match.world().state().tick == 1);
}
