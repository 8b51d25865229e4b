// bench_render_report: wall time of one scenario failure report (every frame of its window as a
// PNG, the contact sheet, the legend, the plot and the page), the whole `writeFailureReport`
// call, best of a few rounds. The goal (docs/RENDER.md): a report of about 60 frames in under
// 2 s. Usage: bench_render_report [scenario file, default tests/scenario/failing/
// idle_never_scores.yaml] [output directory, default /tmp/...]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "vsss/app/scenario.h"
#include "vsss/app/scenario_report.h"
#include "vsss/app/scenario_runner.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const std::string file =
      argc > 1 ? argv[1]
               : std::string(VSSS_SOURCE_DIR) + "/tests/scenario/failing/idle_never_scores.yaml";
  const fs::path dir =
      argc > 2 ? fs::path(argv[2]) : fs::temp_directory_path() / "bench_render_report";
  const vsss::app::Scenario s = vsss::app::loadScenario(file);
  const vsss::app::ScenarioResult r = vsss::app::runScenario(s);
  if (r.passed) {
    std::fprintf(stderr, "%s passed: no failure report to time\n", file.c_str());
    return 2;
  }
  // Wall time, and the process's CPU time (all threads: llvmpipe's too), which a machine
  // shared with other jobs inflates less.
  auto cpu = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  double best = 1e9, best_cpu = 1e9;
  for (int round = 0; round < 3; ++round) {
    fs::remove_all(dir);
    const auto start = std::chrono::steady_clock::now();
    const double start_cpu = cpu();
    (void)vsss::app::writeFailureReport(s, r, dir.string());
    best_cpu = std::min(best_cpu, cpu() - start_cpu);
    best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "frames")) {
    frames += e.path().filename().string().rfind("frame_", 0) == 0 ? 1 : 0;
  }
  std::printf(
      "failure report of %s: %zu frames + sheet + legend + page in %.2f s wall, %.2f s CPU "
      "(best of 3)\n",
      s.name.c_str(), frames, best, best_cpu);
  fs::remove_all(dir);
  return 0;
}
