#include "vsss/app/match_report.h"

#include <cstdio>
#include <map>

namespace vsss::app {

namespace {
std::string halfName(sim::Half h) {
  switch (h) {
    case sim::Half::First:
      return "1st half";
    case sim::Half::Second:
      return "2nd half";
    case sim::Half::OvertimeFirst:
      return "1st overtime";
    case sim::Half::OvertimeSecond:
      return "2nd overtime";
    default:
      return "";
  }
}
}  // namespace

void printMatchSummary(std::ostream& out, const sim::MatchResult& r, const std::string& blue,
                       const std::string& yellow) {
  char line[160];
  std::snprintf(line, sizeof line, "blue %s %d - %d %s yellow   (%.1f s simulated, %s)\n",
                blue.c_str(), r.score.blue, r.score.yellow, yellow.c_str(), r.time,
                r.finished ? "full time" : "stopped early");
  out << line;
  for (const auto& g : r.goals) {
    std::snprintf(line, sizeof line, "  goal %-6s %6.1f s into the %s%s\n",
                  std::string(sim::toString(g.scorer)).c_str(), g.half_time,
                  halfName(g.half).c_str(), g.annulled ? " (annulled: goal kick pending)" : "");
    out << line;
  }
  std::map<std::string, std::array<int, 3>> fouls;  // name -> blue, yellow, nobody
  for (const auto& c : r.commands) {
    if (!sim::needsPlacement(c.command.foul)) continue;
    const int who = c.command.team ? sim::index(*c.command.team) : 2;
    ++fouls[std::string(sim::toString(c.command.foul))][who];
  }
  out << "restarts:";
  for (const auto& [name, n] : fouls) {
    out << " " << name << " " << n[0] + n[1] + n[2];
    if (n[2] == 0) out << " (blue " << n[0] << ", yellow " << n[1] << ")";
  }
  out << "\n";
  std::snprintf(line, sizeof line,
                "counters: moves while stopped blue %d yellow %d; placements rejected blue %d "
                "yellow %d\n",
                r.counters[0].moves_while_stopped, r.counters[1].moves_while_stopped,
                r.counters[0].placements_rejected, r.counters[1].placements_rejected);
  out << line;
  for (const auto& rej : r.rejections) {
    out << "  " << sim::toString(rej.team) << " placement for " << sim::toString(rej.foul)
        << " replaced by the default: " << rej.reason << "\n";
  }
}

}  // namespace vsss::app
