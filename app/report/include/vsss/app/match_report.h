#pragma once
// Human-readable summaries of a match result, shared by `vsss match` and the demo.
#include <ostream>
#include <string>

#include "vsss/sim/match.h"

namespace vsss::app {

void printMatchSummary(std::ostream& out, const sim::MatchResult& r, const std::string& blue,
                       const std::string& yellow);

}  // namespace vsss::app
