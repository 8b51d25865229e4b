// vsss scenario: runs scenario files, prints each expectation's result; 0 all pass, 1 an
// expectation failed, 2 a bad file. --report DIR writes a failure report per failed scenario;
// --seed N runs every file with seed N instead of its own (does it pass by luck?).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/app/output_dir.h"
#include "vsss/app/physics.h"
#include "vsss/app/plugin.h"
#include "vsss/app/scenario.h"
#include "vsss/app/scenario_report.h"
#include "vsss/app/scenario_runner.h"

namespace vsss::app {
namespace {

// The closing line of a run of several files: "47 passed, 1 failed (a.yaml), 1 bad file (b.yaml)".
std::string summaryLine(const std::vector<ScenarioOutcome>& outcomes) {
  int passed = 0;
  std::vector<std::string> failed, bad;
  for (const auto& o : outcomes) {
    if (o.bad_file) {
      bad.push_back(o.file);
    } else if (o.passed) {
      ++passed;
    } else {
      failed.push_back(o.file);
    }
  }
  auto part = [](std::size_t n, const char* one, const char* many,
                 const std::vector<std::string>& files) {
    std::string text = std::to_string(n) + " " + (n == 1 ? one : many);
    if (files.empty()) return text;
    text += ":";
    for (const auto& f : files) text += " " + f;
    return text;
  };
  std::string line =
      std::to_string(passed) + " passed, " + part(failed.size(), "failed", "failed", failed);
  if (!bad.empty()) line += ", " + part(bad.size(), "bad file", "bad files", bad);
  return line;
}

}  // namespace

int runScenarioCommand(int argc, char** argv) {
  return guarded("scenario", [&] {
    cxxopts::Options options("vsss scenario", "Run scenario files and check their expectations");
    options.positional_help("FILE...");
    options.add_options()("files", "Scenario files (YAML)",
                          cxxopts::value<std::vector<std::string>>())(
        "report", "Write a failure report per failed scenario under DIR",
        cxxopts::value<std::string>())("junit", "Write JUnit XML to FILE",
                                       cxxopts::value<std::string>())(
        "seed", "Run with this match seed instead of each file's", cxxopts::value<std::string>())(
        "physics", "Physics instead of each file's: a profile (firasim, real-robot) or a YAML file",
        cxxopts::value<std::string>());
    options.parse_positional({"files"});
    addPluginOption(options);
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;
    loadPlugins(args);
    if (!args.count("files")) throw UsageError("no scenario file given");
    std::optional<sim::SimConfig> physics;
    if (args.count("physics")) physics = loadPhysics(args["physics"].as<std::string>());

    // --junit FILE: its folder is made (as --report's is) and the file checked before any run.
    std::optional<OutputFile> junit;
    if (args.count("junit")) {
      const std::filesystem::path path = args["junit"].as<std::string>();
      std::error_code ec;
      if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
      junit.emplace(path.string(), "--junit");
    }
    std::optional<std::uint64_t> seed;
    if (args.count("seed")) seed = flagSeed(args, "seed");
    std::vector<std::string> report_folders;  // used in this run: each report gets its own
    std::vector<ScenarioOutcome> outcomes;
    bool bad = false, failed = false;
    for (const std::string& file : args["files"].as<std::vector<std::string>>()) {
      ScenarioOutcome o{file, std::filesystem::path(file).stem().string()};
      try {
        Scenario s = loadScenario(file);
        if (seed) s.seed = *seed;
        if (physics) s.physics = *physics;
        o.name = s.name;
        const auto started = std::chrono::steady_clock::now();  // JUnit's time: wall seconds
        const ScenarioResult r = runScenario(s);
        o.passed = r.passed;
        std::printf("scenario %s (%s), seed %llu\n", s.name.c_str(), file.c_str(),
                    static_cast<unsigned long long>(s.seed));
        for (const auto& e : r.expectations) {
          std::printf("  %-4s %-10s %s", toString(e.outcome), e.section.c_str(),
                      e.description.c_str());
          if (e.time)
            std::printf(" (%s %.2f s)",
                        e.outcome == ExpectationResult::Outcome::Failed ? "at" : "met at", *e.time);
          if (!e.detail.empty()) std::printf(": %s", e.detail.c_str());
          std::printf("\n");
        }
        if (std::any_of(r.expectations.begin(), r.expectations.end(), [](const auto& e) {
              return e.outcome == ExpectationResult::Outcome::NotReached;
            })) {
          std::printf(
              "  (----: not decided, the run stopped at the failure: an always/never held until "
              "then, an eventually had not reached its deadline)\n");
        }
        std::printf("  %s after %.2f s simulated\n", r.passed ? "PASSED" : "FAILED", r.end_time);
        if (!r.passed) {
          failed = true;
          const auto& f = r.expectations[*r.failed];
          o.failure = f.section + ": " + f.description + ": " + f.detail;
          if (args.count("report")) {
            // The folder comes from the file name and the sanitised name, never a path from the
            // file's content; staged, then swapped in for this scenario's previous report.
            const auto dir = std::filesystem::path(args["report"].as<std::string>()) /
                             reportFolderName(file, s.name, report_folders);
            OutputDir staged(dir, "--report", {}, false);
            writeFailureReport(s, r, staged.staging().string());
            std::vector<std::filesystem::path> old;
            for (const auto& e : std::filesystem::directory_iterator(dir)) {
              if (e.path() != staged.staging()) old.push_back(e.path());
            }
            for (const auto& p : old) std::filesystem::remove_all(p);
            staged.commit();
            std::printf("  report: %s\n", (dir / "index.html").string().c_str());
          }
        }
        o.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      } catch (const std::invalid_argument& e) {
        std::cerr << "vsss scenario: error: " << e.what() << "\n";
        o.bad_file = true;
        o.failure = e.what();
        bad = true;
      }
      outcomes.push_back(o);
    }
    if (junit) {
      writeJunit(outcomes, junit->temporary());
      junit->commit();
    }
    if (outcomes.size() > 1) std::printf("%s\n", summaryLine(outcomes).c_str());
    return bad ? kExitBadInput : failed ? kExitCheckFailed : kExitOk;
  });
}

}  // namespace vsss::app
