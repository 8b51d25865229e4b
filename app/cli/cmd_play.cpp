// vsss play: one of our team policies as a client of FIRASim and VSSReferee, or of vsss serve
// (docs/NETWORK.md).
#include <cinttypes>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/physics.h"
#include "vsss/app/plugin.h"
#include "vsss/app/policies.h"
#include "vsss/net/client.h"

namespace vsss::app {

int runPlay(int argc, char** argv) {
  return guarded("play", [&] {
    cxxopts::Options options("vsss play",
                             "Play one team over the league's protocols (FIRASim + VSSReferee)");
    options.add_options()("team", "blue or yellow", cxxopts::value<std::string>())(
        "policy", "The team's policy (bt, fsm, ...)", cxxopts::value<std::string>())(
        "vision", "Listen for Environment here (a multicast group needs --multicast)",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10002"))(
        "referee", "Listen for VSSRef_Command here",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10003"))(
        "commands", "Send Packet here",
        cxxopts::value<std::string>()->default_value("127.0.0.1:20011"))(
        "placements", "Send VSSRef_Placement here",
        cxxopts::value<std::string>()->default_value("127.0.0.1:10004"))(
        "side",
        "Which goal the team defends at kickoff when the server does not say (VSSReferee does "
        "not): auto (blue defends -x), left (-x) or right (+x); vsss serve's tags always win",
        cxxopts::value<std::string>()->default_value("auto"))(
        "swap-at-half",
        "The referee swaps ends at half time (this VSSReferee does not): change ends in the "
        "second half")("idle-exit", "Leave after this many s without a datagram (0: never)",
                       cxxopts::value<std::string>()->default_value("0"))(
        "multicast", "Allow multicast groups")("other-hosts",
                                               "Allow addresses outside 127.0.0.0/8")(
        "physics",
        "The served world's physics, for the team's robot model: " + std::string(kPhysicsHelp),
        cxxopts::value<std::string>()->default_value("firasim"));
    addPluginOption(options);
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    loadPlugins(args);
    if (!args.count("team") || !args.count("policy")) {
      throw UsageError("--team and --policy are required");
    }
    net::PlayOptions play;
    const std::string team = args["team"].as<std::string>();
    if (team != "blue" && team != "yellow") throw UsageError("--team is blue or yellow");
    play.team = team == "blue" ? sim::Team::Blue : sim::Team::Yellow;
    const std::string side = args["side"].as<std::string>();
    if (side == "auto") {
      play.side = net::SideRule::Auto;
    } else if (side == "left") {
      play.side = net::SideRule::Left;
    } else if (side == "right") {
      play.side = net::SideRule::Right;
    } else {
      throw UsageError("--side is auto, left or right");
    }
    play.swap_at_half = args.count("swap-at-half") > 0;
    play.idle_exit = flagNumber(args, "idle-exit", {0.0, 86400.0, "s"});
    play.robot = loadPhysics(args["physics"].as<std::string>()).robot;
    play.reach.multicast = args.count("multicast") > 0;
    play.reach.other_hosts = args.count("other-hosts") > 0;
    play.vision = net::parseEndpoint(args["vision"].as<std::string>(), "--vision");
    play.referee = net::parseEndpoint(args["referee"].as<std::string>(), "--referee");
    play.commands = net::parseEndpoint(args["commands"].as<std::string>(), "--commands");
    play.placements = net::parseEndpoint(args["placements"].as<std::string>(), "--placements");

    const std::string policy = args["policy"].as<std::string>();
    net::PlayClient client(play, makePolicy(policy), std::cerr);
    std::fprintf(stderr, "vsss play: %s plays %s; vision %s, referee %s, commands to %s\n",
                 policy.c_str(), team.c_str(), play.vision.str().c_str(),
                 play.referee.str().c_str(), play.commands.str().c_str());
    const bool over = client.run();
    const net::PlayCounters& c = client.counters();
    const auto from = [](const std::optional<net::Endpoint>& e) {
      return e ? e->str() : std::string("nobody");
    };
    std::printf("vsss play: vision from %s, referee from %s; %" PRId64
                " datagrams from other senders\n",
                from(c.vision_from).c_str(), from(c.referee_from).c_str(), c.strangers);
    std::printf("vsss play: %s; %" PRId64 " frames, %" PRId64 " referee commands, %" PRId64
                " placements sent; %" PRId64 " duplicate, %" PRId64 " out-of-order, %" PRId64
                " lost frames; %" PRId64 " malformed datagrams\n",
                over ? (c.halted ? "game over (HALT)" : "game over") : "stopped", c.frames,
                c.referee_commands, c.placements_sent, c.duplicate_frames, c.old_frames,
                c.lost_frames, c.malformed);
    return over ? kExitOk : kExitCheckFailed;
  });
}

}  // namespace vsss::app
