#include "game_flags.h"

#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/physics.h"
#include "vsss/app/plugin.h"
#include "vsss/app/version.h"

namespace vsss::app {

void addGameOptions(cxxopts::Options& options, const std::string& blue_help,
                    const std::string& yellow_help) {
  auto text = [] { return cxxopts::value<std::string>(); };
  options.add_options()("blue", blue_help, text())("yellow", yellow_help, text())(
      "seed", "Match seed", text()->default_value("1"))(
      "duration", "Seconds of play in the game (two halves), in (0, 1200]",
      text()->default_value("600"))("overtime", "Play two overtime halves when level")(
      "record", "Save the recording to FILE", text())(
      "vision-noise", "Gaussian vision noise on positions, m, in [0, 0.1]",
      text()->default_value("0.002"))("heading-noise",
                                      "Gaussian vision noise on headings, rad, in [0, pi]",
                                      text()->default_value("0.01"))(
      "latency", "Vision latency in ticks, 0..60", text()->default_value("0"))(
      "physics", kPhysicsHelp, text()->default_value("firasim"));
  addPluginOption(options);
}

GameFlags readGameFlags(const cxxopts::ParseResult& args, const std::string& command) {
  if (!args.count("blue") || !args.count("yellow")) {
    throw UsageError("--blue and --yellow are required");
  }
  loadPlugins(args);  // before the policies are named: a plugin may register them
  GameFlags f;
  f.blue = args["blue"].as<std::string>();
  f.yellow = args["yellow"].as<std::string>();
  sim::MatchConfig& c = f.config;
  c.seed = flagSeed(args, "seed");
  c.referee.half_duration = flagNumber(args, "duration", limits::kGameSeconds) / 2;
  c.referee.overtime = args.count("overtime") > 0;
  c.vision.position_sd = flagNumber(args, "vision-noise", limits::kVisionNoise);
  c.vision.heading_sd = flagNumber(args, "heading-noise", limits::kHeadingNoise);
  c.vision.latency_ticks =
      static_cast<int>(flagWhole(args, "latency", 0, limits::kMaxLatencyTicks, "ticks"));
  c.sim = loadPhysics(args["physics"].as<std::string>());
  c.record = args.count("record") > 0;
  if (c.record) f.record_path = args["record"].as<std::string>();
  c.build = std::string(buildVersion());
  c.description = "vsss " + command + " --blue " + f.blue + " --yellow " + f.yellow + " --seed " +
                  std::to_string(c.seed);
  return f;
}

}  // namespace vsss::app
