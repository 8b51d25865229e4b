// A tournament's summary.json, report.md, report.html and goal-difference histogram. The two
// reports are rendered from one document model, so they always say the same thing.
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <variant>

#include <nlohmann/json.hpp>

#include "vsss/app/html.h"
#include "vsss/app/physics.h"
#include "vsss/app/stats.h"
#include "vsss/app/text_file.h"
#include "vsss/app/tournament.h"
#include "vsss/app/version.h"
#include "vsss/sim/physics_profiles.h"

#include "vsss/render/histogram.h"

namespace vsss::app {

namespace {

// The physics the games were played with, as the run read it once (an old manifest without its
// id: the profile as named, never a re-read of a file that may have changed).
std::string physicsId(const TournamentSettings& s) {
  if (!s.loaded_physics.id.empty()) return s.loaded_physics.id;
  if (const auto named = sim::namedProfile(s.physics)) return sim::describePhysics(*named);
  return s.physics;
}

}  // namespace

namespace {

using Json = nlohmann::ordered_json;

// The paper's experiment: 250 games of 10 minutes, BT-based team vs FSM-based team in FIRASim
// (Tables "Evaluation metrics" and the goal-difference figure).
namespace paper {
constexpr int kGames = 250;
constexpr double kWins = 0.3480, kTies = 0.4240, kLosses = 0.2280;
constexpr int kTotalBt = 193, kTotalFsm = 140;
constexpr int kMaxBt = 5, kMaxFsm = 3;
constexpr double kMeanBt = 0.7720, kMeanFsm = 0.5600;
constexpr double kSdBt = 0.9550, kSdFsm = 0.7526;
constexpr double kDiffMean = 0.2120, kDiffSd = 1.1794;
constexpr double kP = 0.00243;
// The figure's relative frequencies times 250 games.
constexpr std::pair<int, int> kHistogram[] = {{-3, 3}, {-2, 12}, {-1, 42}, {0, 106}, {1, 58},
                                              {2, 20}, {3, 7},   {4, 1},   {5, 1}};

std::vector<double> differences() {
  std::vector<double> d;
  for (auto [value, n] : kHistogram) d.insert(d.end(), static_cast<std::size_t>(n), value);
  return d;
}
}  // namespace paper

// printf into a string of any length.
std::string fmt(const char* format, auto... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  if (n <= 0) return "";
  std::string text(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(text.data(), text.size(), format, args...);
  text.resize(static_cast<std::size_t>(n));
  return text;
}

// The games the first power row needs (the observed difference), or -1.
long neededForObserved(const TournamentSummary& r) {
  if (r.power.rows.empty() || !r.power.rows.front().games) return -1;
  return *r.power.rows.front().games;
}

std::string percent(double ratio) {
  return fmt("%.2f %%", 100.0 * ratio);
}
std::string interval(const Interval& i, bool as_percent) {
  return as_percent ? fmt("[%.2f %%, %.2f %%]", 100.0 * i.low, 100.0 * i.high)
                    : fmt("[%.4f, %.4f]", i.low, i.high);
}
std::string pValue(double p) {
  return p < 1e-4 ? fmt("%.2e", p) : fmt("%.5f", p);
}

// A small document model: what both reports show.
struct Paragraph {
  std::string text;
};
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
struct Image {
  std::string path;
  std::string alt;
};
using Block = std::variant<Paragraph, Table, Image>;
struct Section {
  std::string title;
  std::vector<Block> blocks;
};
struct Document {
  std::string title;
  std::string headline;    // the verdict in one sentence, shown first
  std::string written_by;  // "vsss VERSION" when the caller knows it
  std::vector<Section> sections;
};

std::string label(const TournamentSettings& s, int which) {
  const std::string& name = which == 0 ? s.first : s.second;
  if (s.first != s.second) return name;
  return name + (which == 0 ? " (as --blue)" : " (as --yellow)");
}

// The complete command that plays these games again, into ./reproduced: a fixed name, so that a
// merged tournament's report stays byte-identical to a single run's (tests/app/reproduce_check.sh
// runs it).
std::string commandLine(const TournamentSettings& s, const Shard& shard) {
  std::string c = "vsss tournament --blue " + s.first + " --yellow " + s.second + " --games " +
                  std::to_string(s.games) + " --seed " + std::to_string(s.seed);
  if (s.duration != 600.0) c += fmt(" --duration %g", s.duration);
  if (s.vision_noise != 0.002) c += fmt(" --vision-noise %g", s.vision_noise);
  if (s.heading_noise != 0.01) c += fmt(" --heading-noise %g", s.heading_noise);
  if (s.physics != "firasim") c += " --physics " + s.physics;
  if (shard.count > 1) c += fmt(" --shard %d/%d", shard.index, shard.count);
  return c + " --out reproduced";
}

std::string meanSd(const Moments& m, const char* format = "%.2f") {
  return fmt(format, m.mean) + " (" + fmt(format, m.sd) + ")";
}

// One sentence on what a spec stands for, naming a tree by file and hash.
std::string describeInfo(const PolicyInfo& p) {
  std::string text = "`" + p.spec + "`";
  if (!p.tree.empty()) {
    text += ": the BT coach on " + std::string(p.variant.empty() ? "the paper's tree " : "") + "`" +
            p.tree + "` (FNV-1a " + p.tree_hash + ")";
  } else if (p.name == "fsm") {
    text += p.variant.empty() ? ": the paper's FSM (one transition per tick)"
                              : ": the FSM with `" + p.variant + "`";
  }
  return text;
}

std::string gamesText(const std::optional<long>& n) {
  return n ? std::to_string(*n) : std::string("- (no effect to detect)");
}

Section gameStatisticsSection(const std::string& a, const std::string& b,
                              const TournamentSummary& r) {
  const GameStatistics& g = r.stats;
  const std::string none = "-";
  Section sec{"Game statistics (per game: mean (sd))", {}};
  auto both = [&](const std::array<Moments, 2>& m, const char* format = "%.2f") {
    return std::vector<std::string>{meanSd(m[0], format), meanSd(m[1], format)};
  };
  Table t{{"", a, b, "Both teams"}, {}};
  auto row = [&](const std::string& what, std::vector<std::string> teams, std::string all) {
    t.rows.push_back({what, teams[0], teams[1], std::move(all)});
  };
  row("Goals", both(g.team_goals), meanSd(g.goals));
  row("Shots on target", both(g.shots_on_target), none);
  row("Saves", both(g.saves), none);
  row("Possession (share of the time someone had touched the ball)", both(g.possession, "%.3f"),
      none);
  row("Mean robot speed in play, m/s", both(g.robot_speed, "%.3f"), none);
  row("Free balls", {none, none}, meanSd(g.free_balls));
  row("Penalty kicks", {none, none}, meanSd(g.penalty_kicks));
  row("Goal kicks", {none, none}, meanSd(g.goal_kicks));
  row("Ball in play, fraction of the game", {none, none}, meanSd(g.ball_in_play, "%.3f"));
  row("Time in play, s", {none, none}, meanSd(g.play_time, "%.1f"));
  row("Mean ball speed in play, m/s", {none, none}, meanSd(g.ball_speed, "%.3f"));
  row("Ball in " + a + "'s defensive third, s", {none, none}, meanSd(g.ball_in_third[0], "%.1f"));
  row("Ball in the middle third, s", {none, none}, meanSd(g.ball_in_third[1], "%.1f"));
  row("Ball in " + a + "'s attacking third, s", {none, none}, meanSd(g.ball_in_third[2], "%.1f"));
  sec.blocks.push_back(std::move(t));
  sec.blocks.push_back(Paragraph{
      fmt("The paper's games had 1.33 goals per game; these had %.2f. docs/TOURNAMENT.md "
          "defines each statistic (a shot on target: the ball, last touched by the shooter's "
          "team, moving at >= 0.25 m/s on a straight path into the goal within 1 s; a save: "
          "the defending team's touch ending such a shot).",
          g.goals.mean)});
  return sec;
}

Section powerSection(const TournamentSummary& r) {
  Section sec{"Power: games needed", {}};
  const PowerAnalysis& p = r.power;
  if (p.rows.empty()) {
    sec.blocks.push_back(Paragraph{"Needs at least two games."});
    return sec;
  }
  Table t{{"Mean goal difference to detect", "Games needed", "This run's games"}, {}};
  for (const PowerRow& row : p.rows) {
    t.rows.push_back({fmt("%.3f", row.effect) + (row.observed ? " (observed)" : ""),
                      gamesText(row.games), std::to_string(r.games)});
  }
  sec.blocks.push_back(std::move(t));
  sec.blocks.push_back(Paragraph{
      fmt("For a two-sided one-sample t-test of the goal difference at 5 %% with 80 %% power, "
          "from the observed sd of %.3f goals (the noncentral t; docs/TOURNAMENT.md#power). "
          "With %d games the smallest difference detected with 80 %% power is %.3f goals per game. "
          "`--games auto --effect E` plays the games needed for E.",
          p.sd, r.games, p.detectable)});
  return sec;
}

// The verdict a reader wants first: who scored more, by how much, and whether it is more than
// chance (the same t-test as the goal-difference section).
std::string headline(const std::string& a, const std::string& b, const TournamentSummary& r,
                     bool vs_paper) {
  if (r.games == 0) return "No games were played.";
  const double n = r.games;
  std::string text = fmt("%d games: %s won %.0f %%, tied %.0f %%, lost %.0f %%; ", r.games,
                         a.c_str(), 100.0 * r.wins / n, 100.0 * r.ties / n, 100.0 * r.losses / n);
  text += fmt("%s scored %+.2f goals per game against %s", a.c_str(), r.difference_mean, b.c_str());
  if (r.ttest) {
    const TTest& x = *r.ttest;
    text += fmt(" (95 %% CI [%+.2f, %+.2f], two-sided p = %s): ", x.ci.low, x.ci.high,
                pValue(x.p_two_sided).c_str());
    text += x.p_two_sided < 0.05 ? std::string("a significant difference at the 5 % level, ") +
                                       (x.mean > 0 ? a : b) + " is the stronger team."
                                 : "no significant difference at the 5 % level.";
  } else {
    text += ".";
  }
  if (vs_paper) {
    text += fmt(" The paper found %+.3f goals per game for BT (one-sided p = %.5f).",
                paper::kDiffMean, paper::kP);
  }
  return text;
}

// Does a colour matter? The first policy's goal difference d is (policy effect + colour effect)
// in the games it wears blue and (policy effect - colour effect) in those it wears yellow, so
// the colour effect (what blue scores more than yellow per game) is half the difference of the
// two groups' means: Welch's two-sample t-test of d by colour, its interval halved.
struct ColourEffect {
  double effect = 0.0;  // goals per game blue scores more than yellow
  Interval ci;          // 95 %
  double p = 1.0;       // two-sided
};
std::optional<ColourEffect> colourEffect(const std::vector<GameRecord>& games) {
  std::array<std::vector<double>, 2> d;  // [0]: the first policy in blue, [1]: in yellow
  for (const auto& g : games) {
    d[g.plan.first_colour == sim::Team::Blue ? 0 : 1].push_back(g.difference());
  }
  if (d[0].size() < 2 || d[1].size() < 2) return std::nullopt;
  const double m0 = mean(d[0]), m1 = mean(d[1]);
  const double v0 = std::pow(sampleSd(d[0]), 2) / static_cast<double>(d[0].size());
  const double v1 = std::pow(sampleSd(d[1]), 2) / static_cast<double>(d[1].size());
  const double se = std::sqrt(v0 + v1);
  ColourEffect c;
  c.effect = (m0 - m1) / 2;
  if (!(se > 0.0)) {
    c.ci = {c.effect, c.effect};
    c.p = m0 == m1 ? 1.0 : 0.0;
    return c;
  }
  const double df = (v0 + v1) * (v0 + v1) /
                    (v0 * v0 / static_cast<double>(d[0].size() - 1) +
                     v1 * v1 / static_cast<double>(d[1].size() - 1));
  c.p = studentTwoSidedP((m0 - m1) / se, df);
  // The 97.5 % quantile of Student's t by bisection on its two-sided p.
  double lo = 0.0, hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = (lo + hi) / 2;
    (studentTwoSidedP(mid, df) > 0.05 ? lo : hi) = mid;
  }
  const double half = lo * se / 2;
  c.ci = {c.effect - half, c.effect + half};
  return c;
}

Document buildReport(const TournamentSettings& s, const Shard& shard, const TournamentSummary& r,
                     const std::optional<std::string>& no_plot,
                     const std::vector<GameRecord>& games, const std::optional<RunInfo>& run) {
  const std::string a = label(s, 0), b = label(s, 1);
  // The paper's column only where the comparison means something.
  const bool vs_paper = s.first == "bt" && s.second == "fsm";
  const std::string none = "-";
  auto pp = [&](const std::string& v) { return vs_paper ? v : none; };
  const TTest paper_t = oneSampleTTest(paper::differences());

  Document d;
  d.title = "Tournament: " + a + " vs " + b;
  d.headline = headline(a, b, r, vs_paper);
  if (run && !run->tool_version.empty()) d.written_by = "vsss " + run->tool_version;
  Section intro{"Setup", {}};
  intro.blocks.push_back(Paragraph{
      fmt("%d games", r.games) +
      (shard.count > 1 ? fmt(" (shard %d/%d of %d)", shard.index, shard.count, s.games) : "") +
      fmt(" of %g s of play each (two halves), vision noise %g m "
          "and %g rad, tournament seed %llu.",
          s.duration, s.vision_noise, s.heading_noise, static_cast<unsigned long long>(s.seed)) +
      " Physics: " + physicsId(s) + " (docs/SIM.md)."});
  intro.blocks.push_back(Paragraph{
      "All numbers are from " + a +
      "'s point of view, whatever colour it wears: the policies swap colours inside each pair "
      "of games and the starting sides alternate between pairs. Reproduce with `" +
      commandLine(s, shard) + "` (vsss " + std::string(buildVersion()) + ")."});
  for (const PolicyInfo* info : {&s.first_info, &s.second_info}) {
    if (!info->spec.empty() && (!info->tree.empty() || !info->variant.empty())) {
      intro.blocks.push_back(Paragraph{describeInfo(*info) + "."});
    }
  }
  if (vs_paper) {
    intro.blocks.push_back(Paragraph{
        "The paper's column is its experiment: 250 games of 10 minutes of the BT-based team "
        "against the FSM-based team in FIRASim with the automatic referee. Neither coach here "
        "was tuned to reproduce it."});
  } else {
    intro.blocks.push_back(Paragraph{
        "The paper's numbers are for BT vs FSM; this tournament is another pairing, so they are "
        "not shown."});
  }
  d.sections.push_back(std::move(intro));

  const double n = r.games > 0 ? r.games : 1;
  auto wilson = [&](const Interval& i) { return r.games > 0 ? interval(i, true) : none; };
  Section results{"Wins, ties and losses", {}};
  results.blocks.push_back(Table{{"", "Paper", "This run", "Games", "95 % Wilson interval"},
                                 {{a + " wins", pp(percent(paper::kWins)), percent(r.wins / n),
                                   std::to_string(r.wins), wilson(r.wins_ci)},
                                  {"Ties", pp(percent(paper::kTies)), percent(r.ties / n),
                                   std::to_string(r.ties), wilson(r.ties_ci)},
                                  {b + " wins", pp(percent(paper::kLosses)), percent(r.losses / n),
                                   std::to_string(r.losses), wilson(r.losses_ci)}}});
  d.sections.push_back(std::move(results));

  Section goals{"Goals", {}};
  goals.blocks.push_back(
      Table{{"", "Paper " + a, "This run " + a, "Paper " + b, "This run " + b},
            {{"Total goals", pp(std::to_string(paper::kTotalBt)), std::to_string(r.first.total),
              pp(std::to_string(paper::kTotalFsm)), std::to_string(r.second.total)},
             {"Maximum goals in a game", pp(std::to_string(paper::kMaxBt)),
              std::to_string(r.first.max_in_game), pp(std::to_string(paper::kMaxFsm)),
              std::to_string(r.second.max_in_game)},
             {"Goals per game, mean", pp(fmt("%.4f", paper::kMeanBt)), fmt("%.4f", r.first.mean),
              pp(fmt("%.4f", paper::kMeanFsm)), fmt("%.4f", r.second.mean)},
             {"Goals per game, sd (n - 1)", none, fmt("%.4f", r.first.sd), none,
              fmt("%.4f", r.second.sd)},
             {"Goals per game, sd (n)", pp(fmt("%.4f", paper::kSdBt)), fmt("%.4f", r.first.sd_pop),
              pp(fmt("%.4f", paper::kSdFsm)), fmt("%.4f", r.second.sd_pop)}}});
  goals.blocks.push_back(Paragraph{
      "The paper's deviations are population deviations (divided by n): its goal-difference "
      "histogram gives 1.1794 that way and 1.1818 as a sample deviation. Both are shown here."});
  d.sections.push_back(std::move(goals));

  Section diff{"Goal difference per game (" + a + " - " + b + ")", {}};
  const std::string paper_recomputed = vs_paper ? " (from its histogram)" : "";
  Table t{{"", "Paper", "This run"}, {}};
  t.rows.push_back({"Mean", pp(fmt("%.4f", paper::kDiffMean)), fmt("%.4f", r.difference_mean)});
  t.rows.push_back(
      {"sd (n - 1)", pp(fmt("%.4f", paper_t.sd) + paper_recomputed), fmt("%.4f", r.difference_sd)});
  t.rows.push_back({"sd (n)", pp(fmt("%.4f", paper::kDiffSd)), fmt("%.4f", r.difference_sd_pop)});
  if (r.ttest) {
    const TTest& x = *r.ttest;
    t.rows.push_back({"t statistic",
                      pp(fmt("%.3f, df %.0f", *paper_t.t, paper_t.df) + paper_recomputed),
                      x.t ? fmt("%.3f, df %.0f", *x.t, x.df) : "undefined (no spread)"});
    t.rows.push_back({"p, two-sided (H1: mean != 0)",
                      pp(pValue(paper_t.p_two_sided) + paper_recomputed), pValue(x.p_two_sided)});
    t.rows.push_back(
        {"p, one-sided (H1: mean > 0)",
         pp(pValue(paper::kP) + " reported; " + pValue(paper_t.p_greater) + paper_recomputed),
         pValue(x.p_greater)});
    t.rows.push_back({"95 % confidence interval of the mean",
                      pp(interval(paper_t.ci, false) + paper_recomputed), interval(x.ci, false)});
  }
  diff.blocks.push_back(std::move(t));
  if (r.ttest) {
    const TTest& x = *r.ttest;
    const bool significant = x.p_two_sided < 0.05;
    std::string verdict =
        fmt("One-sample t-test of the goal difference against 0: t = %s, "
            "two-sided p = %s. ",
            x.t ? fmt("%.3f", *x.t).c_str() : "undefined", pValue(x.p_two_sided).c_str());
    verdict += significant
                   ? "At the 5 % level the difference is significant: " + (x.mean > 0 ? a : b) +
                         " scored more."
                   : "At the 5 % level this run shows no significant difference "
                     "between the teams.";
    if (vs_paper) {
      // The published p-value is reproduced by a one-sided test that uses the population
      // deviation: say so, so that the two columns are compared like with like.
      const double t_pop = paper::kDiffMean / (paper::kDiffSd / std::sqrt(paper::kGames));
      verdict +=
          " The paper's p = 0.00243 is reproduced from its histogram by a one-sided test "
          "(H1: BT better) that uses the population deviation: " +
          pValue(studentTwoSidedP(t_pop, paper::kGames - 1) / 2.0) +
          "; the usual test, with the sample deviation, gives " + pValue(paper_t.p_greater) +
          " one-sided and " + pValue(paper_t.p_two_sided) + " two-sided.";
    }
    if (vs_paper) {
      verdict += fmt(" Goals per game (both teams): %.2f here, %.2f in the paper.",
                     r.first.mean + r.second.mean, paper::kMeanBt + paper::kMeanFsm);
    }
    diff.blocks.push_back(Paragraph{verdict});
  }
  Table h{{"Goal difference", "Paper, relative frequency", "This run, relative frequency",
           "This run, games"},
          {}};
  // Every difference from the lowest to the highest seen (here or in the paper), gaps included.
  std::map<int, int> rows = r.histogram;
  if (vs_paper) {
    for (auto [value, count] : paper::kHistogram) rows.try_emplace(value, 0);
  }
  if (!rows.empty()) {
    for (int v = rows.begin()->first; v < rows.rbegin()->first; ++v) rows.try_emplace(v, 0);
  }
  for (auto [value, count] : rows) {
    std::string paper_freq = none;
    for (auto [pv, pc] : paper::kHistogram) {
      if (pv == value) paper_freq = fmt("%.3f", pc / static_cast<double>(paper::kGames));
    }
    if (vs_paper && paper_freq == none) paper_freq = "0.000";
    h.rows.push_back({value == 0 ? "0" : fmt("%+d", value), pp(paper_freq), fmt("%.3f", count / n),
                      std::to_string(count)});
  }
  diff.blocks.push_back(std::move(h));
  if (!no_plot) {
    diff.blocks.push_back(Image{"goal_difference.png", "Goal difference histogram"});
  } else {
    diff.blocks.push_back(Paragraph{"(No histogram image: " + *no_plot + ".)"});
  }
  d.sections.push_back(std::move(diff));

  d.sections.push_back(powerSection(r));
  d.sections.push_back(gameStatisticsSection(a, b, r));

  Section checks{"Fairness and referee checks", {}};
  checks.blocks.push_back(Table{{"Games of " + a, "Games", "Mean goal difference"},
                                {{"wearing blue", std::to_string(r.games_by_colour[0]),
                                  fmt("%+.4f", r.difference_by_colour[0])},
                                 {"wearing yellow", std::to_string(r.games_by_colour[1]),
                                  fmt("%+.4f", r.difference_by_colour[1])},
                                 {"defending -x first", std::to_string(r.games_by_side[0]),
                                  fmt("%+.4f", r.difference_by_side[0])},
                                 {"defending +x first", std::to_string(r.games_by_side[1]),
                                  fmt("%+.4f", r.difference_by_side[1])}}});
  if (const auto colour = colourEffect(games)) {
    const ColourEffect& c = *colour;
    checks.blocks.push_back(Paragraph{
        fmt("Colour effect: per game, blue scored %+.3f goals more than yellow (95 %% CI [%+.3f, "
            "%+.3f], Welch's t-test of %s's goal difference wearing blue against wearing yellow, "
            "two-sided p = %s): %s. Half the difference of the two rows above: each policy wears "
            "each colour equally often, so a colour that does not matter gives 0.",
            c.effect, c.ci.low, c.ci.high, a.c_str(), pValue(c.p).c_str(),
            c.p < 0.05 ? "a significant colour effect at the 5 % level"
                       : "no significant colour effect at the 5 % level")});
  }
  checks.blocks.push_back(Table{{"Restarts taken", a, b},
                                {{"Penalty kicks", std::to_string(r.fouls.penalty_kicks[0]),
                                  std::to_string(r.fouls.penalty_kicks[1])},
                                 {"Goal kicks", std::to_string(r.fouls.goal_kicks[0]),
                                  std::to_string(r.fouls.goal_kicks[1])}}});
  checks.blocks.push_back(
      Paragraph{fmt("Free balls: %d. Annulled goals (scored while a goal "
                    "kick was pending): %d. Games that did not finish: %d.",
                    r.fouls.free_balls, r.annulled_goals, r.unfinished)});
  d.sections.push_back(std::move(checks));
  return d;
}

std::string markdown(const Document& d) {
  std::string out = "# " + d.title + "\n\n**" + d.headline + "**\n";
  if (!d.written_by.empty()) out += "\nWritten by " + d.written_by + ".\n";
  for (const auto& s : d.sections) {
    out += "\n## " + s.title + "\n";
    for (const auto& block : s.blocks) {
      out += "\n";
      if (const auto* p = std::get_if<Paragraph>(&block)) {
        out += p->text + "\n";
      } else if (const auto* t = std::get_if<Table>(&block)) {
        auto row = [&](const std::vector<std::string>& cells) {
          for (const auto& c : cells) out += "| " + c + " ";
          out += "|\n";
        };
        row(t->header);
        for (std::size_t i = 0; i < t->header.size(); ++i) out += i == 0 ? "|---" : "|--:";
        out += "|\n";
        for (const auto& r : t->rows) row(r);
      } else if (const auto* i = std::get_if<Image>(&block)) {
        out += "![" + i->alt + "](" + i->path + ")\n";
      }
    }
  }
  return out;
}

// Backticks in the paragraphs mark code, as in the Markdown.
std::string inlineHtml(const std::string& s) {
  std::string out;
  bool code = false;
  for (char c : s) {
    if (c == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += escapeHtml(std::string(1, c));
    }
  }
  return out;
}

std::string html(const Document& d) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      escapeHtml(d.title) +
      "</title>\n<style>\nbody{font-family:sans-serif;max-width:60em;margin:2em auto;}\n"
      "table{border-collapse:collapse;margin:1em 0;}\n"
      "td,th{border:1px solid #ccc;padding:0.3em 0.7em;text-align:right;}\n"
      "td:first-child,th:first-child{text-align:left;}\nth{background:#eee;}\n"
      ".verdict{font-size:1.15em;background:#f3f6ff;border-left:4px solid #36f;"
      "padding:.6em 1em;}\nimg{max-width:100%;}\n</style>\n"
      "</head>\n<body>\n<h1>" +
      escapeHtml(d.title) + "</h1>\n<p class=\"verdict\"><strong>" + escapeHtml(d.headline) +
      "</strong></p>\n" +
      (d.written_by.empty() ? std::string()
                            : "<p>Written by " + escapeHtml(d.written_by) + ".</p>\n");
  for (const auto& s : d.sections) {
    out += "<h2>" + escapeHtml(s.title) + "</h2>\n";
    for (const auto& block : s.blocks) {
      if (const auto* p = std::get_if<Paragraph>(&block)) {
        out += "<p>" + inlineHtml(p->text) + "</p>\n";
      } else if (const auto* t = std::get_if<Table>(&block)) {
        out += "<table>\n<tr>";
        for (const auto& c : t->header) out += "<th>" + escapeHtml(c) + "</th>";
        out += "</tr>\n";
        for (const auto& r : t->rows) {
          out += "<tr>";
          for (const auto& c : r) out += "<td>" + escapeHtml(c) + "</td>";
          out += "</tr>\n";
        }
        out += "</table>\n";
      } else if (const auto* i = std::get_if<Image>(&block)) {
        out +=
            "<p><img src=\"" + escapeHtml(i->path) + "\" alt=\"" + escapeHtml(i->alt) + "\"></p>\n";
      }
    }
  }
  return out + "</body>\n</html>\n";
}

Json teamJson(const TeamGoals& t) {
  return {{"total", t.total},
          {"max_in_game", t.max_in_game},
          {"mean", t.mean},
          {"sd", t.sd},
          {"sd_population", t.sd_pop}};
}

Json ratioJson(int count, int games, const Interval& ci) {
  return {{"games", count},
          {"ratio", games > 0 ? static_cast<double>(count) / games : 0.0},
          {"wilson95", {ci.low, ci.high}}};
}

Json momentsJson(const Moments& m) {
  return {{"mean", m.mean}, {"sd", m.sd}};
}

Json pairJson(const std::array<Moments, 2>& m) {
  return {{"first", momentsJson(m[0])}, {"second", momentsJson(m[1])}};
}

Json gameStatisticsJson(const GameStatistics& g) {
  return {{"goals", momentsJson(g.goals)},
          {"team_goals", pairJson(g.team_goals)},
          {"shots_on_target", pairJson(g.shots_on_target)},
          {"saves", pairJson(g.saves)},
          {"possession", pairJson(g.possession)},
          {"robot_speed", pairJson(g.robot_speed)},
          {"free_balls", momentsJson(g.free_balls)},
          {"penalty_kicks", momentsJson(g.penalty_kicks)},
          {"goal_kicks", momentsJson(g.goal_kicks)},
          {"ball_in_play", momentsJson(g.ball_in_play)},
          {"play_time", momentsJson(g.play_time)},
          {"ball_speed", momentsJson(g.ball_speed)},
          {"ball_in_third",
           {{"first_defensive", momentsJson(g.ball_in_third[0])},
            {"middle", momentsJson(g.ball_in_third[1])},
            {"first_attacking", momentsJson(g.ball_in_third[2])}}}};
}

Json powerJson(const PowerAnalysis& p) {
  Json rows = Json::array();
  for (const PowerRow& r : p.rows) {
    rows.push_back({{"effect", r.effect},
                    {"observed", r.observed},
                    {"games_needed", r.games ? Json(*r.games) : Json(nullptr)}});
  }
  return {{"alpha", 0.05},
          {"power", 0.8},
          {"sd", p.sd},
          {"detectable_effect", p.rows.empty() ? Json(nullptr) : Json(p.detectable)},
          {"rows", rows}};
}

Json policyJson(const PolicyInfo& p) {
  Json j = {{"spec", p.spec}};
  if (!p.tree.empty()) {
    j["tree"] = p.tree;
    j["tree_hash"] = p.tree_hash;
  }
  return j;
}

Json summaryJson(const TournamentSettings& s, const Shard& shard, const TournamentSummary& r,
                 double simulated, const std::optional<RunInfo>& run) {
  Json histogram = Json::object();
  for (auto [value, count] : r.histogram) histogram[std::to_string(value)] = count;
  Json ttest = nullptr;
  if (r.ttest) {
    const TTest& x = *r.ttest;
    ttest = {{"n", x.n},
             {"df", x.df},
             {"mu0", x.mu0},
             {"t", x.t ? Json(*x.t) : Json(nullptr)},
             {"p_two_sided", x.p_two_sided},
             {"p_one_sided_greater", x.p_greater},
             {"ci95", {x.ci.low, x.ci.high}}};
  }
  Json j = {
      {"format", "vsss-tournament-summary/1"},
      {"vsss", std::string(buildVersion())},
      {"first", s.first},
      {"second", s.second},
      {"games", r.games},
      {"shard", {{"index", shard.index}, {"count", shard.count}}},
      {"settings",
       {{"games", s.games},
        {"seed", s.seed},
        {"duration", s.duration},
        {"vision_noise", s.vision_noise},
        {"heading_noise", s.heading_noise},
        {"physics", physicsId(s)}}},
      {"results",
       {{"wins", ratioJson(r.wins, r.games, r.wins_ci)},
        {"ties", ratioJson(r.ties, r.games, r.ties_ci)},
        {"losses", ratioJson(r.losses, r.games, r.losses_ci)}}},
      {"goals", {{"first", teamJson(r.first)}, {"second", teamJson(r.second)}}},
      {"goal_difference",
       {{"mean", r.difference_mean},
        {"sd", r.difference_sd},
        {"sd_population", r.difference_sd_pop},
        {"t_test", ttest},
        {"histogram", histogram}}},
      {"fairness",
       {{"first_blue",
         {{"games", r.games_by_colour[0]}, {"mean_difference", r.difference_by_colour[0]}}},
        {"first_yellow",
         {{"games", r.games_by_colour[1]}, {"mean_difference", r.difference_by_colour[1]}}},
        {"first_starts_left",
         {{"games", r.games_by_side[0]}, {"mean_difference", r.difference_by_side[0]}}},
        {"first_starts_right",
         {{"games", r.games_by_side[1]}, {"mean_difference", r.difference_by_side[1]}}}}},
      {"restarts",
       {{"penalty_kicks",
         {{"first", r.fouls.penalty_kicks[0]}, {"second", r.fouls.penalty_kicks[1]}}},
        {"goal_kicks", {{"first", r.fouls.goal_kicks[0]}, {"second", r.fouls.goal_kicks[1]}}},
        {"free_balls", r.fouls.free_balls}}},
      {"annulled_goals", r.annulled_goals},
      {"unfinished_games", r.unfinished},
      {"policies", {{"first", policyJson(s.first_info)}, {"second", policyJson(s.second_info)}}},
      {"power", powerJson(r.power)},
      {"game_statistics", gameStatisticsJson(r.stats)},
  };
  if (run) {  // wall-clock facts: they differ between runs, unlike everything above
    const double wall = run->wall_seconds > 0.0 ? run->wall_seconds : 1e-9;
    j["run"] = {{"jobs", run->jobs},
                {"wall_seconds", run->wall_seconds},
                {"games_per_minute", 60.0 * r.games / wall},
                {"simulated_seconds_per_wall_second", simulated / wall}};
  }
  return j;
}

}  // namespace

std::string pairingVerdict(const TournamentSettings& s, const TournamentSummary& r) {
  const std::string a = label(s, 0), b = label(s, 1);
  if (!r.ttest) return "Too few games for a test.";
  const TTest& x = *r.ttest;
  const long needed = neededForObserved(r);
  if (x.p_two_sided < 0.05) {
    return fmt("%s scored %.2f goals per game %s than %s: significant at 5 %%.", a.c_str(),
               std::fabs(x.mean), x.mean > 0 ? "more" : "fewer", b.c_str());
  }
  std::string text =
      fmt("No significant difference at 5 %% (the interval includes 0); %d games detect only "
          "differences of %.2f goals or more with 80 %% power",
          r.games, r.power.detectable);
  if (needed > 0) {
    text += fmt(", and the observed %.2f would need about %ld games.", std::fabs(x.mean), needed);
  } else {
    text += ".";
  }
  return text;
}

std::string pairingDirName(int index, const std::string& first, const std::string& second) {
  auto slug = [](const std::string& spec) {
    std::string name = spec, variant;
    const auto colon = spec.find(':');
    if (colon != std::string::npos) {
      name = spec.substr(0, colon);
      variant = spec.substr(colon + 1);
      // A tree file is named by its stem.
      if (name == "bt") variant = std::filesystem::path(variant).stem().string();
    }
    std::string out = variant.empty() ? name : name + "-" + variant;
    for (char& c : out) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '-';
    }
    return out;
  };
  return fmt("%02d-", index) + slug(first) + "-vs-" + slug(second);
}

void writePairingsReport(const std::string& dir, const std::vector<PairingResult>& pairings,
                         const std::string& command) {
  Document d;
  d.title = "Tournament: " + std::to_string(pairings.size()) + " pairings";
  Section intro{"Setup", {}};
  intro.blocks.push_back(Paragraph{
      "Each row is a complete tournament (its directory holds its games, report and plot), "
      "from the first policy's point of view; the pairings share the tournament seed, so game i "
      "of every pairing starts from the same seed, colours and sides. Reproduce with `" +
      command + "` (vsss " + std::string(buildVersion()) + ")."});
  std::set<std::string> described;
  for (const auto& p : pairings) {
    for (const PolicyInfo* info : {&p.settings.first_info, &p.settings.second_info}) {
      if (described.insert(info->spec).second)
        intro.blocks.push_back(Paragraph{describeInfo(*info) + "."});
    }
  }
  d.sections.push_back(std::move(intro));

  Section results{"Goal difference per game", {}};
  Table t{{"Policy", "Opponent", "Games", "Mean goal difference", "95 % CI", "p (two-sided)",
           "Games for 80 % power", "What it shows"},
          {}};
  Json rows = Json::array();
  for (std::size_t k = 0; k < pairings.size(); ++k) {
    const PairingResult& p = pairings[k];
    const TournamentSummary& r = p.summary;
    // A variant whose every game ends in the same state as an earlier pairing's against the
    // same opponent made no decision differently there.
    std::string same;
    for (std::size_t e = 0; e < k && same.empty(); ++e) {
      if (pairings[e].settings.second == p.settings.second &&
          pairings[e].final_hashes == p.final_hashes && !p.final_hashes.empty()) {
        same = pairings[e].settings.first;
      }
    }
    const std::string ci = r.ttest ? interval(r.ttest->ci, false) : "-";
    const std::string pv = r.ttest ? pValue(r.ttest->p_two_sided) : "-";
    const long needed = neededForObserved(r);
    std::string verdict = pairingVerdict(p.settings, r);
    if (!same.empty()) {
      verdict = "The same games as `" + same + "` against `" + p.settings.second + "` (every " +
                "final state hash equal): the change never altered a decision. " + verdict;
    }
    t.rows.push_back({"`" + p.settings.first + "`", "`" + p.settings.second + "`",
                      std::to_string(r.games), fmt("%+.3f", r.difference_mean), ci, pv,
                      needed > 0 ? std::to_string(needed) : "-", verdict});
    rows.push_back({{"dir", p.dir},
                    {"first", policyJson(p.settings.first_info)},
                    {"second", policyJson(p.settings.second_info)},
                    {"games", r.games},
                    {"mean_difference", r.difference_mean},
                    {"sd", r.difference_sd},
                    {"ci95", r.ttest ? Json({r.ttest->ci.low, r.ttest->ci.high}) : Json(nullptr)},
                    {"p_two_sided", r.ttest ? Json(r.ttest->p_two_sided) : Json(nullptr)},
                    {"games_for_80_percent_power", needed > 0 ? Json(needed) : Json(nullptr)},
                    {"goals_per_game", r.stats.goals.mean},
                    {"same_games_as", same.empty() ? Json(nullptr) : Json(same)},
                    {"verdict", verdict}});
  }
  results.blocks.push_back(std::move(t));
  results.blocks.push_back(Paragraph{
      "Games for 80 % power: the games a two-sided t-test at 5 % needs to detect the observed "
      "mean difference with 80 % power, from the observed sd. Each pairing's own report gives "
      "the same for 0.1, 0.2 and 0.5 goals and its game statistics."});
  d.sections.push_back(std::move(results));

  const std::filesystem::path out(dir);
  const Json j = {{"format", "vsss-pairings/1"},
                  {"vsss", std::string(buildVersion())},
                  {"command", command},
                  {"pairings", rows}};
  writeTextFile(out / "pairings.json", j.dump(2) + "\n");
  writeTextFile(out / "report.md", markdown(d));
  writeTextFile(out / "report.html", html(d));
}

std::string summaryLine(const TournamentSettings& s, const TournamentSummary& r) {
  const double n = r.games > 0 ? r.games : 1;
  std::string line =
      fmt("%d games: %s wins %.1f %%, ties %.1f %%, %s wins %.1f %%; goals %d-%d; "
          "mean difference %+.3f",
          r.games, label(s, 0).c_str(), 100.0 * r.wins / n, 100.0 * r.ties / n, label(s, 1).c_str(),
          100.0 * r.losses / n, r.first.total, r.second.total, r.difference_mean);
  if (r.ttest) line += " (two-sided p = " + pValue(r.ttest->p_two_sided) + ")";
  return line;
}

namespace {

// Draws goal_difference.png; returns why it was not drawn, or nothing when it was. A plot that
// fails must not lose a finished tournament's report.
std::optional<std::string> drawHistogram(const std::filesystem::path& out,
                                         const TournamentSettings& s,
                                         const std::vector<GameRecord>& games) {
  std::filesystem::remove(out / "goal_difference.png");
  if (games.empty()) return "no games";
  std::vector<int> differences;
  for (const auto& g : games) differences.push_back(g.difference());
  const std::string title = "Goal difference per game (" + label(s, 0) + " - " + label(s, 1) +
                            "), " + std::to_string(games.size()) + " games";
  render::ReferenceDistribution reference;
  const bool vs_paper = s.first == "bt" && s.second == "fsm";
  if (vs_paper) {  // the paper's figure, for BT vs FSM only (as its table column)
    reference.label = fmt("paper: %d games", paper::kGames);
    for (auto [value, count] : paper::kHistogram) {
      reference.bins.emplace_back(value, count / static_cast<double>(paper::kGames));
    }
  }
  try {
    render::writeGoalDifferenceHistogram(differences, title, (out / "goal_difference.png").string(),
                                         800, 600, vs_paper ? &reference : nullptr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsss: warning: goal_difference.png not drawn: %s\n", e.what());
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace

void writeTournamentReport(const std::string& dir, const TournamentSettings& s, const Shard& shard,
                           const std::vector<GameRecord>& games,
                           const std::optional<RunInfo>& run) {
  const std::filesystem::path out(dir);
  const TournamentSummary r = summarize(games);
  double simulated = 0.0;  // s, play plus stoppages
  for (const auto& g : games) simulated += g.time;
  writeTextFile(out / "summary.json", summaryJson(s, shard, r, simulated, run).dump(2) + "\n");
  const auto no_plot = drawHistogram(out, s, games);
  const Document report = buildReport(s, shard, r, no_plot, games, run);
  writeTextFile(out / "report.md", markdown(report));
  writeTextFile(out / "report.html", html(report));
}

}  // namespace vsss::app
