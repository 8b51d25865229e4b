// bench_net: lockstep frames per second of vsss serve over loopback (127.0.0.1) with one and
// with two remote teams (vsss play's client in threads of this process), next to the same game
// in-process, in one run; and whether the three games end in the same state.
// Usage: bench_net [seconds of play per game, default 60] [rounds, default 3]
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>
#include <vector>

#include "vsss/app/policies.h"
#include "vsss/net/client.h"
#include "vsss/net/server.h"

namespace {

using namespace vsss;
using Clock = std::chrono::steady_clock;

sim::MatchConfig gameConfig(double play_seconds) {
  sim::MatchConfig c;
  c.seed = 1;
  c.referee.half_duration = play_seconds / 2;
  c.vision = {0.002, 0.01, 0};  // as vsss match plays
  return c;
}

std::uint16_t freePort() {
  return net::UdpSocket::listen({0x7f000001, 0}, "bench").local().port;
}

struct Run {
  double frames_per_s = 0;
  std::int64_t frames = 0;
  std::uint64_t hash = 0;
  std::int64_t timeouts = 0;
};

Run inProcess(double play) {
  sim::Match match(gameConfig(play), app::makePolicy("bt"), app::makePolicy("fsm"));
  const auto start = Clock::now();
  const sim::MatchResult r = match.run();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  return {static_cast<double>(r.ticks) / wall, r.ticks, r.final_hash, 0};
}

Run served(double play, bool blue_remote, bool yellow_remote) {
  net::ServeOptions o;
  o.commands = {0x7f000001, 0};
  o.placements = {0x7f000001, 0};
  for (int t = 0; t < 2; ++t) {
    o.vision[t] = {0x7f000001, freePort()};
    o.referee[t] = {0x7f000001, freePort()};
  }
  std::ostringstream log;
  net::Hub hub(o, {blue_remote, yellow_remote}, {}, log);
  std::vector<std::unique_ptr<net::PlayClient>> clients;
  std::vector<std::thread> threads;
  const char* names[] = {"bt", "fsm"};
  const bool remote[] = {blue_remote, yellow_remote};
  std::ostringstream client_log;
  for (int t = 0; t < 2; ++t) {
    if (!remote[t]) continue;
    net::PlayOptions p;
    p.team = static_cast<sim::Team>(t);
    p.vision = o.vision[t];
    p.referee = o.referee[t];
    p.commands = hub.commandsEndpoint();
    p.placements = hub.placementsEndpoint();
    p.idle_exit = 30;
    clients.push_back(std::make_unique<net::PlayClient>(p, app::makePolicy(names[t]), client_log));
  }
  for (auto& c : clients) threads.emplace_back([&c] { c->run(); });
  hub.waitForTeams(sim::WorldState{});  // streams this frozen frame while it waits
  std::unique_ptr<sim::TeamPolicy> policies[2];
  for (int t = 0; t < 2; ++t) {
    policies[t] = remote[t] ? std::unique_ptr<sim::TeamPolicy>(
                                  std::make_unique<net::RemoteTeam>(hub, static_cast<sim::Team>(t)))
                            : app::makePolicy(names[t]);
  }
  sim::Match match(gameConfig(play), std::move(policies[0]), std::move(policies[1]));
  const net::ServeRun run = net::serveMatch(match, hub);
  for (auto& th : threads) th.join();
  const auto& c = hub.counters();
  return {static_cast<double>(run.frames) / run.wall_s, run.frames, run.result.final_hash,
          c.team[0].frame_timeouts + c.team[1].frame_timeouts};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const double play = argc > 1 ? std::atof(argv[1]) : 60.0;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
  std::printf("bt (blue) vs fsm (yellow), seed 1, %.0f s of play, lockstep over 127.0.0.1\n", play);
  // Interleaved rounds, so that a change of machine load shows as a spread, not a bias.
  std::vector<double> a_fps, b_fps, c_fps;
  bool same = true;
  std::int64_t timeouts = 0;
  for (int round = 0; round < rounds; ++round) {
    const Run a = inProcess(play);
    const Run b = served(play, true, false);
    const Run c = served(play, true, true);
    a_fps.push_back(a.frames_per_s);
    b_fps.push_back(b.frames_per_s);
    c_fps.push_back(c.frames_per_s);
    same = same && a.hash == b.hash && a.hash == c.hash;
    timeouts += b.timeouts + c.timeouts;
    std::printf(
        "  round %d: in-process %6.0f, one remote team %6.0f, two remote teams %6.0f "
        "frames/s (%" PRId64 " frames, hash %016" PRIx64 ")\n",
        round + 1, a.frames_per_s, b.frames_per_s, c.frames_per_s, a.frames, a.hash);
  }
  std::printf("median frames/s: in-process %.0f, one remote team %.0f, two remote teams %.0f\n",
              median(a_fps), median(b_fps), median(c_fps));
  std::printf("final states %s; %" PRId64 " lockstep timeouts\n",
              same ? "identical in every run" : "DIFFER", timeouts);
  return same ? 0 : 1;
}
