#include "vsss/app/fairness.h"

#include <cstdio>
#include <functional>
#include <stdexcept>

namespace vsss::app {
namespace {

using sim::Team;

// The goals a game's team scored while defending `side` (0: -x, 1: +x) in regulation time.
int goalsFromSide(const GameRecord& g, int side) {
  int n = 0;
  for (const sim::GoalRecord& goal : g.goals) {
    if (goal.annulled) continue;
    Team left;
    if (goal.half == sim::Half::First) {
      left = g.plan.first_left;
    } else if (goal.half == sim::Half::Second) {
      left = sim::other(g.plan.first_left);
    } else {
      continue;
    }
    const Team defending_side = side == 0 ? left : sim::other(left);
    if (goal.scorer == defending_side) ++n;
  }
  return n;
}

FairnessRow row(FairnessSplit split, const std::string& quantity,
                const std::vector<GameRecord>& games,
                const std::function<double(const GameRecord&, int)>& value) {
  FairnessRow r{split, quantity, 0.0, 0.0, std::nullopt};
  std::vector<double> first, second, difference;
  for (const GameRecord& g : games) {
    first.push_back(value(g, 0));
    second.push_back(value(g, 1));
    difference.push_back(first.back() - second.back());
  }
  r.first = mean(first);
  r.second = mean(second);
  if (games.size() >= 2) r.difference = oneSampleTTest(difference);
  return r;
}

Team colour(int k) {
  return k == 0 ? Team::Blue : Team::Yellow;
}

}  // namespace

FairnessTable fairnessTable(const std::string& policy, const std::vector<GameRecord>& games) {
  for (const GameRecord& g : games) {
    if (g.blue != policy || g.yellow != policy) {
      throw std::invalid_argument("game " + std::to_string(g.plan.index) + " is " + g.blue +
                                  " vs " + g.yellow + ", not " + policy + " against itself");
    }
  }
  FairnessTable t{policy, static_cast<int>(games.size()), {}};
  const auto c = FairnessSplit::Colour;
  t.rows.push_back(row(c, "goals", games, [](const GameRecord& g, int k) {
    return static_cast<double>(g.score.of(colour(k)));
  }));
  t.rows.push_back(row(c, "shots on target", games, [](const GameRecord& g, int k) {
    return static_cast<double>(g.stats.team[static_cast<std::size_t>(k)].shots_on_target);
  }));
  t.rows.push_back(row(c, "saves", games, [](const GameRecord& g, int k) {
    return static_cast<double>(g.stats.team[static_cast<std::size_t>(k)].saves);
  }));
  t.rows.push_back(row(c, "fouls conceded", games, [](const GameRecord& g, int k) {
    return static_cast<double>(g.counters[static_cast<std::size_t>(k)].fouls_conceded);
  }));
  t.rows.push_back(row(c, "possession", games, [](const GameRecord& g, int k) {
    return g.stats.possessionShare(colour(k));
  }));
  t.rows.push_back(row(FairnessSplit::Side, "goals", games, [](const GameRecord& g, int k) {
    return static_cast<double>(goalsFromSide(g, k));
  }));
  return t;
}

std::string fairnessMarkdown(const std::vector<FairnessTable>& tables) {
  std::string out =
      "| Policy | Games | Split | Quantity | First | Second | First - second | 95 % interval |\n"
      "|---|--:|---|---|--:|--:|--:|--:|\n";
  char buf[256];
  for (const FairnessTable& t : tables) {
    for (const FairnessRow& r : t.rows) {
      const bool colour = r.split == FairnessSplit::Colour;
      const char* split = colour ? "blue - yellow" : "-x - +x";
      const bool share = r.quantity == "possession";
      const char* f = share ? "%.4f" : "%.3f";
      std::string a(32, '\0'), b(32, '\0');
      a.resize(static_cast<std::size_t>(std::snprintf(a.data(), a.size(), f, r.first)));
      b.resize(static_cast<std::size_t>(std::snprintf(b.data(), b.size(), f, r.second)));
      std::string d = "", ci = "";
      if (r.difference) {
        std::snprintf(buf, sizeof buf, share ? "%+.4f" : "%+.3f", r.difference->mean);
        d = buf;
        std::snprintf(buf, sizeof buf, share ? "[%+.4f, %+.4f]" : "[%+.3f, %+.3f]",
                      r.difference->ci.low, r.difference->ci.high);
        ci = buf;
      }
      out += "| " + t.policy + " | " + std::to_string(t.games) + " | " + split + " | " +
             r.quantity + " | " + a + " | " + b + " | " + d + " | " + ci + " |\n";
    }
  }
  return out;
}

}  // namespace vsss::app
