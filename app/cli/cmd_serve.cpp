// vsss serve: the simulator and its automatic referee behind the league's protocols (FIRASim
// vision and commands, VSSReferee commands and placements), for team software (docs/NETWORK.md).
#include <cinttypes>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.h"
#include "game_flags.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/match_report.h"
#include "vsss/app/output_dir.h"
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
                " resends, %" PRId64 " ticks stopped by --command-timeout (%" PRId64 " stops)\n",
                std::string(sim::toString(t)).c_str(), l.command_packets, l.frame_timeouts,
                l.placements_received, l.placement_timeouts, l.late_placements, l.stale_packets,
                l.resends, l.stopped_ticks, l.stops);
    std::printf("    peer %s; %" PRId64 " packets from other addresses dropped%s%s\n",
                l.peer ? l.peer->str().c_str() : "none (never heard)", l.strangers,
                l.first_stranger ? ", the first from " : "",
                l.first_stranger ? l.first_stranger->str().c_str() : "");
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
    addGameOptions(options, "Blue team: a policy spec (as vsss match) or 'remote'",
                   "Yellow team: a policy spec or 'remote'");
    options.add_options()("referee",
                          "automatic, or none (GAME_ON throughout; replacements allowed)",
                          cxxopts::value<std::string>()->default_value("automatic"))(
        "lockstep",
        "After each frame wait for every remote team's commands (the default, except when one "
        "client drives both teams: --blue-vision = --yellow-vision)")(
        "realtime", "60 frames per second of wall time, no waiting")(
        "frame-timeout", "Lockstep: s of wall time a frame waits for a team, in (0, 3600]",
        cxxopts::value<std::string>()->default_value("1"))(
        "placement-timeout", "s of wall time to wait for a team's placement, in (0, 3600]",
        cxxopts::value<std::string>()->default_value("1"))(
        "command-timeout",
        "s without commands (simulated, or wall time waited for the team) after which its robots "
        "stop and the game stops waiting for it, in [0, 3600] (0: never)",
        cxxopts::value<std::string>()->default_value("2"))(
        "give-up",
        "s without anything from a remote team after which the game is abandoned (exit 2), in "
        "[0, 86400] (0: never)",
        cxxopts::value<std::string>()->default_value("30"))(
        "connect-timeout", "s to wait for the remote teams before the game, in (0, 3600]",
        cxxopts::value<std::string>()->default_value("10"))(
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
    const GameFlags flags = readGameFlags(args, "serve");
    const std::string& blue = flags.blue;
    const std::string& yellow = flags.yellow;
    const std::string referee = args["referee"].as<std::string>();
    if (referee != "automatic" && referee != "none") {
      throw UsageError("--referee is automatic or none");
    }
    if (args.count("lockstep") && args.count("realtime")) {
      throw UsageError("--lockstep and --realtime exclude each other");
    }
    constexpr NumberRange kTimeout{0.0, 3600.0, "s", true};

    const std::array<bool, sim::kTeams> remote{blue == "remote", yellow == "remote"};
    net::ServeOptions net;
    net.frame_timeout = flagNumber(args, "frame-timeout", kTimeout);
    net.placement_timeout = flagNumber(args, "placement-timeout", kTimeout);
    net.connect_timeout = flagNumber(args, "connect-timeout", kTimeout);
    const auto never = [](double s) { return s > 0 ? std::optional(s) : std::nullopt; };
    net.command_timeout = never(flagNumber(args, "command-timeout", {0.0, 3600.0, "s"}));
    net.give_up = never(flagNumber(args, "give-up", {0.0, 86400.0, "s"}));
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
    // One client for both teams plays as FIRASim runs: in real time, unless --lockstep.
    const bool one_client = net::Hub::oneClient(net, remote);
    net.realtime = args.count("realtime") > 0 || (one_client && !args.count("lockstep"));

    sim::MatchConfig config = flags.config;
    config.referee.automatic = referee == "automatic";
    config.begin_with_kickoff = referee == "automatic";
    // Before the game: a path that cannot be written fails now, not after the game.
    std::optional<OutputFile> record;
    if (flags.record_path) record.emplace(*flags.record_path, "--record");
    net.first_left = config.first_left;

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
                   one_client               ? "one client for both teams"
                   : remote[0] && remote[1] ? "both teams"
                   : remote[0]              ? "blue"
                                            : "yellow");
      // The world before the kickoff, as the match will start it: streamed while waiting.
      sim::World before(config.sim, config.field);
      before.setLeftTeam(config.first_left);
      before.place(config.start ? *config.start
                                : sim::kickoffLineup(config.field, config.first_left));
      hub.waitForTeams(before.state());
    }
    sim::Match match(config, std::move(policies[0]), std::move(policies[1]));
    const net::ServeRun run = net::serveMatch(match, hub);

    printMatchSummary(std::cout, run.result, blue, yellow);
    std::printf("state hash: %016" PRIx64 "\n", run.result.final_hash);
    printNetSummary(hub.counters(), run, net.realtime, remote);
    const net::NetCounters& counters = hub.counters();
    if (counters.gave_up) {
      std::printf(
          "abandoned: the %s team sent nothing for %.1f s (--give-up %g) at %.2f s of play\n",
          std::string(sim::toString(*counters.gave_up)).c_str(), counters.gave_up_after,
          *net.give_up, match.world().state().time);
    }
    if (record) {
      match.recording()->save(record->temporary());
      record->commit();
      std::printf("recording: %s (%zu ticks)\n", flags.record_path->c_str(),
                  match.recording()->snapshots.size());
    }
    if (counters.gave_up) {
      std::fprintf(stderr, "vsss serve: the game was abandoned: the %s team fell silent\n",
                   std::string(sim::toString(*counters.gave_up)).c_str());
      return kExitBadInput;
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
