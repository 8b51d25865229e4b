// vsss serve: the simulator and its automatic referee behind the league's protocols (FIRASim
// vision and commands, VSSReferee commands and placements), for team software (docs/NETWORK.md).
#include <cinttypes>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/match_report.h"
#include "vsss/app/physics.h"
#include "vsss/app/policies.h"
#include "vsss/net/server.h"
#include "vsss/sim/match.h"

namespace vsss::app {
namespace {

void printNetSummary(const net::NetCounters& c, const net::ServeRun& run, bool realtime,
                     const std::array<bool, sim::kTeams>& remote) {
  std::printf("network: %" PRId64 " frames in %.2f s wall (%.0f frames/s, %s)%s\n", run.frames,
              run.wall_s, run.wall_s > 0 ? static_cast<double>(run.frames) / run.wall_s : 0.0,
              realtime ? "realtime" : "lockstep",
              realtime ? (" " + std::to_string(run.late_frames) + " late").c_str() : "");
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    if (!remote[index(t)]) continue;
    const net::TeamLinkCounters& l = c.team[index(t)];
    std::printf("  %s: %" PRId64 " command packets, %" PRId64 " frame timeouts, %" PRId64
                " placements (%" PRId64 " timed out, %" PRId64 " late), %" PRId64 " stale, %" PRId64
                " resends, %" PRId64 " ticks stopped by --command-timeout\n",
                std::string(sim::toString(t)).c_str(), l.command_packets, l.frame_timeouts,
                l.placements_received, l.placement_timeouts, l.late_placements, l.stale_packets,
                l.resends, l.stopped_ticks);
  }
  std::printf("  dropped: %" PRId64 " malformed, %" PRId64 " wrong team, %" PRId64
              " unknown robot, %" PRId64 " bad wheel speed, %" PRId64
              " bad placement; "
              "replacements %" PRId64 " applied, %" PRId64 " refused, %" PRId64
              " invalid; %d inexact headings\n",
              c.malformed, c.wrong_team, c.unknown_robot, c.bad_wheel_speed, c.bad_placement,
              c.replacements_applied, c.replacements_refused, c.replacements_invalid,
              c.inexact_headings);
}

}  // namespace

int runServe(int argc, char** argv) {
  return guarded("serve", [&] {
    cxxopts::Options options("vsss serve",
                             "Serve a game over the league's protocols (FIRASim + VSSReferee)");
    options.add_options()("blue", "Blue team: a policy name or 'remote'",
                          cxxopts::value<std::string>())(
        "yellow", "Yellow team: a policy name or 'remote'", cxxopts::value<std::string>())(
        "seed", "Match seed", cxxopts::value<std::string>()->default_value("1"))(
        "duration", "Seconds of play in the game (two halves), in (0, 1200]",
        cxxopts::value<std::string>()->default_value("600"))(
        "overtime", "Play two overtime halves when level")("record", "Save the recording to FILE",
                                                           cxxopts::value<std::string>())(
        "vision-noise", "Gaussian vision noise on positions, m, in [0, 0.1]",
        cxxopts::value<std::string>()->default_value("0.002"))(
        "heading-noise", "Gaussian vision noise on headings, rad, in [0, pi]",
        cxxopts::value<std::string>()->default_value("0.01"))(
        "latency", "Vision latency in ticks, 0..60",
        cxxopts::value<std::string>()->default_value("0"))(
        "physics", kPhysicsHelp, cxxopts::value<std::string>()->default_value("firasim"))(
        "referee", "automatic, or none (GAME_ON throughout; replacements allowed)",
        cxxopts::value<std::string>()->default_value("automatic"))(
        "lockstep", "After each frame wait for every remote team's commands (the default)")(
        "realtime", "60 frames per second of wall time, no waiting")(
        "frame-timeout", "Lockstep: s of wall time a frame waits for a team",
        cxxopts::value<double>()->default_value("1"))(
        "placement-timeout", "s of wall time to wait for a team's placement",
        cxxopts::value<double>()->default_value("1"))(
        "command-timeout", "s of simulated time without commands after which a team's robots stop",
        cxxopts::value<double>())("connect-timeout",
                                  "s to wait for the remote teams before the game",
                                  cxxopts::value<double>()->default_value("10"))(
        "commands", "Listen for Packet here",
        cxxopts::value<std::string>()->default_value("127.0.0.1:20011"))(
        "placements", "Listen for VSSRef_Placement here",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10004"))(
        "blue-vision", "Blue's vision destination",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10002"))(
        "yellow-vision", "Yellow's vision destination",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10002"))(
        "blue-referee", "Blue's referee destination",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10003"))(
        "yellow-referee", "Yellow's referee destination",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10003"))(
        "vision", "One more vision destination (the true state; repeatable)",
        cxxopts::value<std::vector<std::string>>())(
        "multicast", "Allow multicast destinations (e.g. the league's 224.0.0.1)")(
        "other-hosts", "Allow destinations outside 127.0.0.0/8");
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    if (!args.count("blue") || !args.count("yellow")) {
      throw UsageError("--blue and --yellow are required");
    }
    const std::string blue = args["blue"].as<std::string>();
    const std::string yellow = args["yellow"].as<std::string>();
    const double duration = flagNumber(args, "duration", limits::kGameSeconds);
    const std::string referee = args["referee"].as<std::string>();
    if (referee != "automatic" && referee != "none") {
      throw UsageError("--referee is automatic or none");
    }
    if (args.count("lockstep") && args.count("realtime")) {
      throw UsageError("--lockstep and --realtime exclude each other");
    }
    for (const char* flag : {"frame-timeout", "placement-timeout", "connect-timeout"}) {
      if (!(args[flag].as<double>() > 0))
        throw UsageError(std::string("--") + flag + " must be > 0");
    }

    net::ServeOptions net;
    net.realtime = args.count("realtime") > 0;
    net.frame_timeout = args["frame-timeout"].as<double>();
    net.placement_timeout = args["placement-timeout"].as<double>();
    net.connect_timeout = args["connect-timeout"].as<double>();
    if (args.count("command-timeout")) {
      net.command_timeout = args["command-timeout"].as<double>();
      if (!(*net.command_timeout > 0)) throw UsageError("--command-timeout must be > 0");
    }
    net.reach.multicast = args.count("multicast") > 0;
    net.reach.other_hosts = args.count("other-hosts") > 0;
    net.commands = net::parseEndpoint(args["commands"].as<std::string>(), "--commands");
    net.placements = net::parseEndpoint(args["placements"].as<std::string>(), "--placements");
    net.vision = {net::parseEndpoint(args["blue-vision"].as<std::string>(), "--blue-vision"),
                  net::parseEndpoint(args["yellow-vision"].as<std::string>(), "--yellow-vision")};
    net.referee = {
        net::parseEndpoint(args["blue-referee"].as<std::string>(), "--blue-referee"),
        net::parseEndpoint(args["yellow-referee"].as<std::string>(), "--yellow-referee")};
    if (args.count("vision")) {
      for (const auto& v : args["vision"].as<std::vector<std::string>>()) {
        net.spectators.push_back(net::parseEndpoint(v, "--vision"));
      }
    }
    net.replacement_free = referee == "none";

    sim::MatchConfig config;
    config.seed = flagSeed(args, "seed");
    config.referee.half_duration = duration / 2;
    config.referee.overtime = args.count("overtime") > 0;
    config.referee.automatic = referee == "automatic";
    config.begin_with_kickoff = referee == "automatic";
    config.vision.position_sd = flagNumber(args, "vision-noise", limits::kVisionNoise);
    config.vision.heading_sd = flagNumber(args, "heading-noise", limits::kHeadingNoise);
    config.vision.latency_ticks =
        static_cast<int>(flagWhole(args, "latency", 0, limits::kMaxLatencyTicks, "ticks"));
    config.sim = loadPhysics(args["physics"].as<std::string>());
    config.record = args.count("record") > 0;
    config.description = "vsss serve --blue " + blue + " --yellow " + yellow + " --seed " +
                         std::to_string(config.seed);
    net.first_left = config.first_left;

    const std::array<bool, sim::kTeams> remote{blue == "remote", yellow == "remote"};
    // Built-in policies first: a misspelt name fails before any socket opens.
    std::unique_ptr<sim::TeamPolicy> policies[2];
    if (!remote[0]) policies[0] = makePolicy(blue);
    if (!remote[1]) policies[1] = makePolicy(yellow);
    net::Hub hub(net, remote, config.field, std::cerr);
    for (int t = 0; t < sim::kTeams; ++t) {
      if (remote[t])
        policies[t] = std::make_unique<net::RemoteTeam>(hub, static_cast<sim::Team>(t));
    }
    if (remote[0] || remote[1]) {
      std::fprintf(stderr, "vsss serve: commands on %s, placements on %s; waiting for %s\n",
                   net.commands.str().c_str(), net.placements.str().c_str(),
                   remote[0] && remote[1] ? "both teams"
                   : remote[0]            ? "blue"
                                          : "yellow");
      hub.waitForTeams();
    }
    sim::Match match(config, std::move(policies[0]), std::move(policies[1]));
    const net::ServeRun run = net::serveMatch(match, hub);

    printMatchSummary(std::cout, run.result, blue, yellow);
    std::printf("state hash: %016" PRIx64 "\n", run.result.final_hash);
    printNetSummary(hub.counters(), run, net.realtime, remote);
    if (config.record) {
      const std::string path = args["record"].as<std::string>();
      match.recording()->save(path);
      std::printf("recording: %s (%zu ticks)\n", path.c_str(), match.recording()->snapshots.size());
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
