// vsss replay: reruns a scenario deterministically and renders the frames of a time window.
#include <cstdint>
#include <cstdio>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/frames.h"
#include "vsss/app/physics.h"
#include "vsss/app/scenario.h"
#include "vsss/app/scenario_runner.h"

namespace vsss::app {

int runReplay(int argc, char** argv) {
  return guarded("replay", [&] {
    cxxopts::Options options("vsss replay", "Rerun a scenario and render the frames of a window");
    options.positional_help("FILE");
    options.add_options()("file", "Scenario file (YAML)", cxxopts::value<std::string>())(
        "from", "Start of the window, s", cxxopts::value<double>()->default_value("0"))(
        "to", "End of the window, s", cxxopts::value<double>())(
        "every", "Draw every K-th tick (K >= 1)", cxxopts::value<int>()->default_value("1"))(
        "out", "Output directory", cxxopts::value<std::string>())(
        "seed", "Match seed instead of the file's", cxxopts::value<std::uint64_t>())(
        "physics", "Physics instead of the file's: a profile (firasim, real-robot) or a YAML file",
        cxxopts::value<std::string>());
    options.parse_positional({"file"});
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    if (!args.count("file")) throw UsageError("no scenario file given");
    if (!args.count("out")) throw UsageError("--out DIR is required");
    Scenario s = loadScenario(args["file"].as<std::string>());
    if (args.count("seed")) s.seed = args["seed"].as<std::uint64_t>();
    if (args.count("physics")) s.physics = loadPhysics(args["physics"].as<std::string>());
    const double from = args["from"].as<double>();
    const double to = args.count("to") ? args["to"].as<double>() : s.time_limit;
    if (!(from >= 0.0) || !(to >= from)) throw UsageError("need 0 <= --from <= --to");
    if (args["every"].as<int>() < 1) throw UsageError("--every must be >= 1");

    RunOptions run;
    run.play_until = to;
    const ScenarioResult r = runScenario(s, run);
    const auto [first, last] = ticksBetween(r.recording, from, to);
    FrameWindowOptions fo;
    fo.every = args["every"].as<int>();
    fo.frame.overlays = render::Overlays::all();
    const FrameWindow w =
        writeFrameWindow(r.recording, first, last, args["out"].as<std::string>(), fo);
    std::printf("replayed %s (%s): wrote %zu frames (t %.3f..%.3f s) to %s; contact sheet %s\n",
                s.name.c_str(), r.passed ? "passes" : "fails", w.frames.size(), w.times.front(),
                w.times.back(), args["out"].as<std::string>().c_str(), w.contact_sheet.c_str());
    return kExitOk;
  });
}

}  // namespace vsss::app
