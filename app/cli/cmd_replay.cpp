// vsss replay: reruns a scenario deterministically and renders the frames of a time window.
#include <cstdint>
#include <cstdio>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/frames.h"
#include "vsss/app/input.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/physics.h"
#include "vsss/app/plugin.h"
#include "vsss/app/scenario.h"
#include "vsss/app/scenario_runner.h"

namespace vsss::app {

int runReplay(int argc, char** argv) {
  return guarded("replay", [&] {
    cxxopts::Options options("vsss replay", "Rerun a scenario and render the frames of a window");
    options.positional_help("FILE");
    options.add_options()("file", "Scenario file (YAML)", cxxopts::value<std::string>())(
        "from", "Start of the window, s", cxxopts::value<std::string>()->default_value("0"))(
        "to", "End of the window, s", cxxopts::value<std::string>())(
        "every", "Draw every K-th tick, 1..100000",
        cxxopts::value<std::string>()->default_value("1"))("out", "Output directory",
                                                           cxxopts::value<std::string>())(
        "force", "Replace the frames of another run in --out")(
        "seed", "Match seed instead of the file's", cxxopts::value<std::string>())(
        "physics", "Physics instead of the file's: a profile (firasim, real-robot) or a YAML file",
        cxxopts::value<std::string>());
    options.parse_positional({"file"});
    addPluginOption(options);
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    loadPlugins(args);
    if (!args.count("file")) throw UsageError("no scenario file given");
    if (!args.count("out")) throw UsageError("--out DIR is required");
    Scenario s = loadScenario(args["file"].as<std::string>());
    if (args.count("seed")) s.seed = flagSeed(args, "seed");
    if (args.count("physics")) s.physics = loadPhysics(args["physics"].as<std::string>());
    const NumberRange window{0.0, s.time_limit, "s (the scenario's time_limit)"};
    const double from = flagNumber(args, "from", window);
    const double to = args.count("to") ? flagNumber(args, "to", window) : s.time_limit;
    if (!(to >= from)) throw UsageError("need --from <= --to");
    const int every = static_cast<int>(flagWhole(args, "every", 1, 100000, "ticks"));
    const OutputLock lock(args["out"].as<std::string>(), "--out");  // one run at a time
    OutputDir out(args["out"].as<std::string>(), "--out", kFrameFiles, args.count("force") > 0);

    RunOptions run;
    run.play_until = to;
    const ScenarioResult r = runScenario(s, run);
    const auto [first, last] = ticksBetween(r.recording, from, to);
    FrameWindowOptions fo;
    fo.every = every;
    fo.frame.overlays = render::Overlays::all();
    FrameWindow w = writeFrameWindow(r.recording, first, last, out.staging(), fo);
    out.commit();
    w.contact_sheet = (out.dir() / "contact_sheet.png").string();
    std::printf("replayed %s (%s): wrote %zu frames (t %.3f..%.3f s) to %s; contact sheet %s\n",
                s.name.c_str(), r.passed ? "passes" : "fails", w.frames.size(), w.times.front(),
                w.times.back(), args["out"].as<std::string>().c_str(), w.contact_sheet.c_str());
    return kExitOk;
  });
}

}  // namespace vsss::app
