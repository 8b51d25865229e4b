// vsss calibrate: replays FIRASim traces in our world and prints, per trace, the RMS position
// errors and the figures of its kind side by side with FIRASim's; --fit fits the free physics
// parameters to all traces at once and prints them, --write-profile FILE writes them as a
// physics file.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "vsss/app/calibration.h"
#include "vsss/app/cli.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/physics.h"
#include "vsss/app/text_file.h"
#include "vsss/app/version.h"
#include "vsss/sim/physics_profiles.h"

namespace vsss::app {
namespace {

bool printComparison(const TraceComparison& c) {
  std::printf("%s\n", c.name.c_str());
  std::printf("  %-34s %12s %12s %8s\n", "figure", "FIRASim", "vsss", "");
  const auto row = [](const std::string& name, const std::string& unit, double theirs, double ours,
                      const char* verdict) {
    const std::string label = name + " (" + unit + ")";
    std::printf("  %-34s %12.4f %12.4f %8s\n", label.c_str(), theirs, ours, verdict);
  };
  row("RMS ball position error", "m", 0.0, c.rms_ball,
      c.rms_ball <= c.rms_ball_limit ? "ok" : "FAIL");
  if (c.has_robot) {
    row("RMS robot position error", "m", 0.0, c.rms_robot,
        c.rms_robot <= c.rms_robot_limit ? "ok" : "FAIL");
  }
  for (const Figure& f : c.figures) {
    char verdict[32];
    if (!std::isfinite(f.firasim)) {
      std::snprintf(verdict, sizeof verdict, "n/a");
    } else {
      const double rel = std::abs(f.firasim) > 0 ? (f.ours - f.firasim) / std::abs(f.firasim) : 0;
      std::snprintf(verdict, sizeof verdict, "%+.0f%% %s", 100 * rel, f.ok() ? "ok" : "FAIL");
    }
    row(f.name, f.unit, f.firasim, f.ours, verdict);
  }
  return c.ok();
}

std::string replayCsv(const std::vector<TraceFrame>& frames) {
  std::string out =
      "t,ball_x,ball_y,ball_vx,ball_vy,robot_x,robot_y,robot_theta,robot_vx,robot_vy,"
      "robot_omega\n";
  char line[256];
  for (const auto& r : frames) {
    std::snprintf(line, sizeof line, "%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n",
                  r.t, r.ball.x, r.ball.y, r.ball_velocity.x, r.ball_velocity.y, r.robot.position.x,
                  r.robot.position.y, r.robot.heading, r.robot_velocity.x, r.robot_velocity.y,
                  r.robot_omega);
    out += line;
  }
  return out;
}

// --write-replays DIR: never the traces' own folder (our replay would replace FIRASim's
// reference, and the next calibration would compare our world with itself); a DIR holding
// replays of these traces is refused (another run's files); written staged and renamed.
void writeReplays(const std::filesystem::path& dir, const std::vector<Trace>& traces,
                  const sim::SimConfig& physics) {
  std::error_code ec;
  for (const Trace& tr : traces) {
    const auto folder = std::filesystem::path(tr.path).parent_path();
    if (std::filesystem::equivalent(folder.empty() ? "." : folder, dir, ec)) {
      throw UsageError("--write-replays " + dir.string() + " is the folder of the trace " +
                       tr.path + ": a replay would replace FIRASim's reference; choose another");
    }
  }
  OwnFiles names;
  for (const Trace& tr : traces) names.push_back(tr.name + ".csv");
  const OutputLock lock(dir, "--write-replays");  // one run at a time
  OutputDir out(dir, "--write-replays", names, false);
  for (const Trace& tr : traces) {
    writeTextFile(out.staging() / (tr.name + ".csv"), replayCsv(replayTrace(tr, physics)));
  }
  out.commit();
}

std::vector<std::string> splitKeys(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string k;
  while (std::getline(in, k, ',')) {
    if (!k.empty()) out.push_back(k);
  }
  return out;
}

}  // namespace

int runCalibrate(int argc, char** argv) {
  return guarded("calibrate", [&] {
    cxxopts::Options options(
        "vsss calibrate",
        "Replay FIRASim traces (TRACE.csv with its sidecar TRACE.yaml) in our world and compare");
    options.add_options()("physics", kPhysicsHelp,
                          cxxopts::value<std::string>()->default_value("firasim"))(
        "fit", "Fit the free parameters to all traces at once and print them")(
        "write-profile",
        "With --fit: write the fitted physics as a profile file (YAML) named after FILE's stem",
        cxxopts::value<std::string>())(
        "free", "Comma-separated SimConfig keys to fit (default: the calibration's free set)",
        cxxopts::value<std::string>())("iterations", "Most Levenberg-Marquardt iterations of --fit",
                                       cxxopts::value<int>()->default_value("30"))(
        "write-replays", "Write our replay of each trace as DIR/TRACE.csv (FIRASim's columns)",
        cxxopts::value<std::string>())("traces", "Trace files",
                                       cxxopts::value<std::vector<std::string>>());
    options.parse_positional({"traces"});
    options.positional_help("TRACE.csv...");
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    if (!args.count("traces")) throw UsageError("give at least one TRACE.csv");
    const int iterations = args["iterations"].as<int>();
    if (iterations < 1) throw UsageError("--iterations must be >= 1");

    // Checked before the fit (minutes): the file can be written, and only with --fit.
    std::optional<OutputFile> profile_file;
    if (args.count("write-profile")) {
      if (!args.count("fit")) throw UsageError("--write-profile needs --fit");
      profile_file.emplace(args["write-profile"].as<std::string>(), "--write-profile");
    }

    sim::SimConfig physics = loadPhysics(args["physics"].as<std::string>());
    std::vector<Trace> traces;
    for (const auto& path : args["traces"].as<std::vector<std::string>>()) {
      traces.push_back(readTrace(path));
    }

    if (args.count("fit")) {
      std::vector<std::string> free = defaultFreeParameters();
      if (args.count("free")) free = splitKeys(args["free"].as<std::string>());
      for (const auto& k : free) {
        const auto* f = sim::findConfigField(k);
        if (!f || f->integer) throw UsageError("--free: '" + k + "' is not a real SimConfig field");
      }
      const FitReport fit = fitPhysics(traces, physics, free, iterations);
      std::printf("# vsss calibrate --fit: %zu traces, %d iterations, cost %.4g -> %.4g\n",
                  traces.size(), fit.iterations, fit.cost_before, fit.cost_after);
      std::printf("# fitted (start -> fitted):\n");
      for (const auto& k : free) {
        const auto* f = sim::findConfigField(k);
        std::printf("#   %-30s %12.6g -> %12.6g %s\n", k.c_str(), f->get(physics),
                    f->get(fit.fitted), f->unit.c_str());
      }
      // The fitted world is not the profile it started from: it gets its own name (the file's
      // stem, or "<start>+fit"), so the comparison below and any game on it say which it is. It
      // is read back from its profile text, so the world compared below is exactly the file's
      // (the text keeps 6 significant digits).
      const std::string path =
          profile_file ? args["write-profile"].as<std::string>() : std::string("<the fit>");
      const std::string name =
          profile_file ? std::filesystem::path(path).stem().string() : physics.profile + "+fit";
      const std::string profile = "name: " + name + "\n" + physicsOverlay(fit.fitted, physics);
      const sim::SimConfig fitted = parsePhysics(profile, path);
      if (profile_file) {
        std::ofstream out(profile_file->temporary());
        out << "# vsss calibrate --fit (vsss " << buildVersion() << "): " << traces.size()
            << " traces, cost " << fit.cost_before << " -> " << fit.cost_after << "\n"
            << profile;
        out.close();
        if (!out) throw std::runtime_error(path + ": writing the profile failed");
        profile_file->commit();
        std::printf("# profile '%s' written to %s (use it with --physics %s)\n", name.c_str(),
                    path.c_str(), path.c_str());
      } else {
        std::printf("# --write-profile FILE writes the fitted profile as a physics file\n");
      }
      physics = fitted;
      std::printf("\n");
    }

    if (args.count("write-replays")) {
      writeReplays(args["write-replays"].as<std::string>(), traces, physics);
    }
    std::printf("physics: %s\n\n", sim::describePhysics(physics).c_str());
    bool ok = true;
    for (const Trace& tr : traces) {
      ok = printComparison(compareTrace(tr, physics)) && ok;
      std::printf("\n");
    }
    std::printf("%s\n", ok ? "all figures within tolerance" : "some figures out of tolerance");
    return ok ? kExitOk : kExitCheckFailed;
  });
}

}  // namespace vsss::app
