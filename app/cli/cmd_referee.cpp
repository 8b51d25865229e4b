// vsss referee: the simulator's automatic referee (the one `vsss match` runs) as a VSSReferee
// for a FIRASim game: vision in, VSSRef_Command out, placements in, replacements out
// (docs/NETWORK.md).
#include <cinttypes>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/physics.h"
#include "vsss/net/league_referee.h"
#include "vsss/sim/match.h"

namespace vsss::app {
namespace {

std::string describe(const sim::RefereeCommand& c) {
  std::string text(sim::toString(c.foul));
  if (c.team) text += " " + std::string(sim::toString(*c.team));
  if (c.quadrant != sim::Quadrant::None) text += " " + std::string(sim::toString(c.quadrant));
  return text;
}

}  // namespace

int runReferee(int argc, char** argv) {
  return guarded("referee", [&] {
    cxxopts::Options options(
        "vsss referee", "Referee a FIRASim game with vsss-bt's automatic referee (as VSSReferee)");
    auto text = [] { return cxxopts::value<std::string>(); };
    options.add_options()("vision", "Listen for FIRASim's Environment here",
                          text()->default_value("127.0.0.1:10002"))(
        "placements", "Listen for the teams' VSSRef_Placement here",
        text()->default_value("127.0.0.1:10004"))(
        "referee", "Send VSSRef_Command here (repeatable: one per team program)",
        cxxopts::value<std::vector<std::string>>()->default_value("127.0.0.1:10003"))(
        "commands", "Send FIRASim's replacement packets here",
        text()->default_value("127.0.0.1:20011"))(
        "seed", "Draws the first kickoff's team as vsss match does", text()->default_value("1"))(
        "duration", "Seconds of play in the game (two halves), in (0, 1200]",
        text()->default_value("600"))("overtime", "Play two overtime halves when level")(
        "swap-at-half", "Change ends at half time (FIRASim and VSSReferee do not)")(
        "placement-wait",
        "s of the frames' time to wait for the teams' placements after a foul, in (0, 3]",
        text()->default_value("1"))(
        "idle-exit", "Give up after this many s of wall time without a frame, in (0, 3600]",
        text()->default_value("10"))("physics", kPhysicsHelp, text()->default_value("firasim"))(
        "multicast", "Allow multicast groups (the league's 224.0.0.1, 224.5.23.2)")(
        "other-hosts", "Allow addresses outside 127.0.0.0/8");
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;

    net::LeagueRefereeOptions o;
    o.sim = loadPhysics(args["physics"].as<std::string>());
    o.rules.half_duration = flagNumber(args, "duration", limits::kGameSeconds) / 2;
    o.rules.overtime = args.count("overtime") > 0;
    o.first_kickoff = sim::drawFirstKickoff(flagSeed(args, "seed"));
    o.swap_at_half = args.count("swap-at-half") > 0;
    o.placement_wait = flagNumber(args, "placement-wait", {0.0, 3.0, "s", true});
    o.idle_exit = flagNumber(args, "idle-exit", {0.0, 3600.0, "s", true});
    o.reach.multicast = args.count("multicast") > 0;
    o.reach.other_hosts = args.count("other-hosts") > 0;
    o.vision = net::parseEndpoint(args["vision"].as<std::string>(), "--vision");
    o.placements = net::parseEndpoint(args["placements"].as<std::string>(), "--placements");
    o.commands = net::parseEndpoint(args["commands"].as<std::string>(), "--commands");
    o.referee.clear();
    for (const auto& r : args["referee"].as<std::vector<std::string>>()) {
      o.referee.push_back(net::parseEndpoint(r, "--referee"));
    }

    net::LeagueReferee referee(o, std::cerr);
    std::fprintf(stderr, "vsss referee: vision %s, placements %s; commands to %zu destination(s)\n",
                 o.vision.str().c_str(), o.placements.str().c_str(), o.referee.size());
    const bool over = referee.run();

    const double dt = o.sim.dt;
    std::map<std::string, int> restarts;
    for (const net::Decision& d : referee.decisions()) {
      std::printf("decision at %.3f s (tick %" PRId64 "): %s\n", static_cast<double>(d.tick) * dt,
                  d.tick, describe(d.command).c_str());
      if (sim::needsPlacement(d.command.foul))
        ++restarts[std::string(sim::toString(d.command.foul))];
    }
    const sim::Referee& r = referee.referee();
    std::printf("vsss referee: %s; score blue %d - %d yellow; %zu goals, %zu placements rejected\n",
                over ? "full time" : "stopped (no frames)", r.score().blue, r.score().yellow,
                r.goals().size(), r.rejections().size());
    std::printf("restarts:");
    for (const auto& [name, n] : restarts) std::printf(" %s %d", name.c_str(), n);
    std::printf("\n");
    const net::LeagueRefereeCounters& c = referee.counters();
    std::printf("network: %" PRId64 " frames (%" PRId64 " old, %" PRId64 " not mirrored), %" PRId64
                " commands sent, %" PRId64 " placements taken (%" PRId64 " late, %" PRId64
                " bad), %" PRId64 " replacements sent, %" PRId64 " malformed datagrams\n",
                c.frames, c.old_frames, c.unmirrored, c.commands_sent, c.placements,
                c.late_placements, c.bad_placements, c.replacements, c.malformed);
    return over ? kExitOk : kExitCheckFailed;
  });
}

}  // namespace vsss::app
