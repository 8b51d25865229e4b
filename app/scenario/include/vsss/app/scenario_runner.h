#pragma once
// Runs a scenario: the match with its timeline, every expectation checked on every tick. The run
// ends early once every `eventually` goal holds, and at the first broken expectation (then it
// plays on briefly so a report can show what followed).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vsss/app/scenario.h"
#include "vsss/sim/recording.h"

namespace vsss::app {

struct ExpectationResult {
  enum class Outcome { Passed, Failed, NotReached };  // NotReached: the run stopped before
  std::string section;                                // eventually, always, never
  std::string description;
  Outcome outcome = Outcome::NotReached;
  std::optional<double> time;  // s: when a goal was met, or an expectation broke
  std::string detail;          // why it failed
  // The checked quantity tick by tick when it is a number (a count, a distance), for a report's
  // plot: what it is, the limit it must reach or stay within, and (time s, value) samples.
  std::string quantity;
  std::optional<double> threshold;
  std::vector<std::pair<double, double>> series;
};

// "PASS", "FAIL", or "----" for an expectation the run did not reach.
const char* toString(ExpectationResult::Outcome o);

struct ScenarioResult {
  bool passed = false;
  std::vector<ExpectationResult> expectations;
  std::optional<std::size_t> failed;  // index of the first failure in expectations
  std::int64_t failure_tick = -1;
  double failure_time = 0.0;  // s
  double end_time = 0.0;      // s simulated, including any play after a failure
  sim::Recording recording;
};

struct RunOptions {
  double after_failure = 0.5;  // s played on after a failure, for the report's frames
  double play_until = 0.0;     // s: keep playing (recording) at least this long (replays)
};

ScenarioResult runScenario(const Scenario& s, const RunOptions& options = {});

// The command line that reruns `s` and renders the moments around `time`.
std::string replayCommand(const Scenario& s, double from, double to);

}  // namespace vsss::app
