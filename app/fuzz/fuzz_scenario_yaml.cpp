// libFuzzer target for the scenario parser: any input must parse or throw ScenarioError naming
// file:line:column (bad input, exit 2). Any other exception is a bug, and so is any sanitizer
// report or a hang. docs/INPUT.md, "Fuzzing".
#include <cstddef>
#include <cstdint>
#include <string>

#include "vsss/app/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vsss::app::Scenario s = vsss::app::parseScenario(text, "fuzz.yaml");
    if (s.name.empty() && s.time_limit <= 0) __builtin_trap();  // parsed: the contract holds
  } catch (const vsss::app::ScenarioError&) {
  }
  return 0;
}
