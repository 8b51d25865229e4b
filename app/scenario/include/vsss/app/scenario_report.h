#pragma once
// What a scenario run leaves for people and tools: a failure report (index.html, PNG frames of
// the moments around the failure, a contact sheet, a CSV trace, the BT transitions) and JUnit XML.
#include <string>
#include <vector>

#include "vsss/app/scenario.h"
#include "vsss/app/scenario_runner.h"

namespace vsss::app {

// Writes the report of a failed run into `dir` (created); returns the path of its index.html.
// `tool_version` (`vsss --version`'s text, empty until that exists) is shown in the page's foot.
std::string writeFailureReport(const Scenario& s, const ScenarioResult& r, const std::string& dir,
                               const std::string& tool_version = "");

// One CSV line per tick: time, referee command, ball, and each robot's pose and role.
void writeTrace(const sim::Recording& rec, const std::string& path);

struct ScenarioOutcome {
  std::string file;
  std::string name;
  bool passed = false;
  std::string failure;  // the failed expectation and why; or the file's error
  bool bad_file = false;
  double seconds = 0.0;  // wall-clock s the run (and its report) took: what CI dashboards read
};
void writeJunit(const std::vector<ScenarioOutcome>& outcomes, const std::string& path);

}  // namespace vsss::app
