#pragma once
// Is the world fair? One policy plays itself; whatever separates the two teams is then the
// simulator's doing. For each game this takes the difference between the two teams of a split
// (blue - yellow; the team defending -x - the team defending +x) and gives its mean over the
// games with a 95 % Student t interval. docs/TOURNAMENT.md ("Fairness") shows the table.
#include <optional>
#include <string>
#include <vector>

#include "vsss/app/stats.h"
#include "vsss/app/tournament.h"

namespace vsss::app {

enum class FairnessSplit { Colour, Side };

// One quantity of one split: per-game means of each team and the interval of their difference.
struct FairnessRow {
  FairnessSplit split = FairnessSplit::Colour;
  std::string quantity;  // "goals", "shots on target", "saves", "fouls conceded", "possession"
  double first = 0.0;    // mean per game: blue, or the team defending -x
  double second = 0.0;   // yellow, or the team defending +x
  std::optional<TTest> difference;  // of first - second; needs two games
};

struct FairnessTable {
  std::string policy;
  int games = 0;
  std::vector<FairnessRow> rows;  // the colour rows, then the side rows
};

// The table of games in which `policy` played itself. Colour rows: goals, shots on target,
// saves, fouls conceded and possession (the share of the possessed play time). Side rows: goals
// only, each goal counted for the side its scorer defended in that half (the teams change ends
// at half time, so the games' other statistics, summed over both halves, cannot tell sides
// apart); goals in overtime are left out. Throws std::invalid_argument when a game is not
// `policy` against itself.
FairnessTable fairnessTable(const std::string& policy, const std::vector<GameRecord>& games);

// The tables as one Markdown table: policy, split, quantity, the two means, the difference and
// its interval.
std::string fairnessMarkdown(const std::vector<FairnessTable>& tables);

}  // namespace vsss::app
