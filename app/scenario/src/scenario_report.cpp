#include "vsss/app/scenario_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vsss/app/frames.h"
#include "vsss/app/html.h"
#include "vsss/app/version.h"

namespace vsss::app {
namespace {

constexpr double kBefore = 3.0;  // s of frames before a failure
constexpr int kEvery = 3;        // ticks between frames (20 frames per second)

std::ofstream openOrThrow(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::invalid_argument("cannot write " + path);
  return out;
}

std::string commandText(const sim::RefereeCommand& c) {
  std::string s(sim::toString(c.foul));
  if (c.team) s += " " + std::string(sim::toString(*c.team));
  if (c.quadrant != sim::Quadrant::None) s += " " + std::string(sim::toString(c.quadrant));
  return s;
}

// The behavior-tree transitions (and FSM state changes) the teams noted, one per line.
void writeTransitions(const sim::Recording& rec, const std::string& path) {
  std::ofstream out = openOrThrow(path);
  for (const sim::Event& e : rec.events) {
    if (e.kind != sim::EventKind::Note) continue;
    char head[48];
    std::snprintf(head, sizeof head, "%7.3f s  tick %6lld  ",
                  static_cast<double>(e.tick) * rec.info.dt, static_cast<long long>(e.tick));
    out << head << (e.team ? sim::toString(*e.team) : "") << "  " << e.text << "\n";
  }
}

constexpr double kTableBefore = kBefore;  // s of role changes and transitions listed before
constexpr double kTableAfter = 0.5;       // s after it
constexpr std::size_t kMaxTableRows = 60;

constexpr const char* kStyle =
    "body{font-family:sans-serif;margin:1.5em 2em;max-width:84em;color:#222}"
    "h1{margin:0 0 .2em}h2{margin:1.2em 0 .4em;font-size:1.2em}"
    "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;"
    "vertical-align:top}th{background:#f4f4f4}"
    ".FAIL{color:#b00;font-weight:bold}.PASS{color:#070}.HELD{color:#555}"
    ".replay{background:#222;color:#eee;padding:.6em 1em;border-radius:4px;margin:.6em 0}"
    ".replay code{color:#9f9;background:none;font-size:1.05em}"
    "code{background:#f4f4f4;padding:1px 4px}.note{color:#555;font-size:.9em}"
    "img{max-width:100%}img.big{max-width:none}.frames{display:flex;gap:1.5em;flex-wrap:wrap;"
    "align-items:flex-start}figure{margin:0}figcaption{color:#555;font-size:.9em}"
    ".links a{font-family:monospace;margin-right:.3em}tr.after td{color:#888}"
    "tr.failure td{background:#fdd;font-weight:bold}svg text{font-family:sans-serif}"
    "svg.timeline{width:100%;max-width:1000px;height:auto}"
    "table.changes{font-size:.85em}table.changes td:first-child{white-space:nowrap}"
    "table.changes td:last-child{font-family:monospace;word-break:break-all}"
    ".scroll{max-height:32em;overflow:auto;display:inline-block}";

std::string fmt(const char* f, double v, bool integer = false) {
  char buf[64];
  if (integer) {
    std::snprintf(buf, sizeof buf, f, static_cast<long long>(v));
  } else {
    std::snprintf(buf, sizeof buf, f, v);
  }
  return buf;
}

std::string seconds(double t) {
  return fmt("%.2f s", t);
}

struct Status {
  std::string text;
  const char* css;
};

// The scenario's condition behind expectation `i` of a result: runScenario lists the
// eventually goals, then always, then never, each in file order.
const Condition& conditionOf(const Scenario& s, std::size_t i) {
  if (i < s.eventually.size()) return s.eventually[i];
  i -= s.eventually.size();
  if (i < s.always.size()) return s.always[i];
  return s.never.at(i - s.always.size());
}

// The robot an expectation is about, when it names one.
std::optional<std::pair<sim::Team, int>> subjectOf(const Condition& c) {
  const bool one =
      c.kind == Condition::Kind::RobotIn || (c.kind == Condition::Kind::Roles && c.robot >= 0);
  if (!one || c.robot < 0 || c.robot >= sim::kRobotsPerTeam) return std::nullopt;
  return std::pair{c.team, c.robot};
}

// What a person wants to know about an expectation in a failed run (see the page's note).
Status statusOf(const ExpectationResult& e, const Condition& c, double failure_time) {
  using O = ExpectationResult::Outcome;
  const bool goal = e.section == "eventually";
  const double t = e.time.value_or(failure_time);
  switch (e.outcome) {
    case O::Passed:
      return goal ? Status{"met at " + seconds(t), "PASS"} : Status{"held throughout", "PASS"};
    case O::Failed:
      return goal ? Status{"not met (" + seconds(t) + ")", "FAIL"}
                  : Status{"failed at " + seconds(t), "FAIL"};
    case O::NotReached:
      break;
  }
  if (goal) {
    return Status{"not reached: the run stopped at " + seconds(failure_time) +
                      ", before its deadline " + seconds(c.within),
                  "HELD"};
  }
  return Status{"held until " + seconds(failure_time), "HELD"};
}

// Which bound of the checked quantity broke, in words: "goals by blue had to reach 1 by 3.00 s;
// it stayed at most 0", "... had to stay <= 0; it was 0.013 at 1.20 s". Empty without a number.
std::string boundBroken(const ExpectationResult& e, const Condition& c) {
  if (!e.threshold || e.series.empty()) return {};
  const double limit = *e.threshold;
  // A goal count holds at or above its limit; every other quantity at or below it.
  const bool at_least = c.kind == Condition::Kind::Goal;
  auto num = [](double v) { return fmt("%.4g", v); };
  if (e.section == "eventually") {
    double best = e.series.front().second;
    for (const auto& [t, v] : e.series) best = at_least ? std::max(best, v) : std::min(best, v);
    return e.quantity + " had to reach " + (at_least ? ">= " : "<= ") + num(limit) + " by " +
           seconds(c.within) + "; it got no " + (at_least ? "higher" : "lower") + " than " +
           num(best);
  }
  const auto& [t, v] = e.series.back();
  const bool never = e.section == "never";
  const char* op = never ? (at_least ? "< " : "> ") : (at_least ? ">= " : "<= ");
  return e.quantity + " had to stay " + op + num(limit) + "; it was " + num(v) + " at " +
         seconds(t);
}

// Steps of 1, 2 or 5 times a power of ten giving about `n` ticks over [lo, hi]; whole numbers
// only when `whole` (counts). Returns the tick values, the first at or below lo, the last at or
// above hi.
std::vector<double> niceTicks(double lo, double hi, int n, bool whole) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * p;
    if (step >= raw) break;
  }
  if (whole) step = std::max(1.0, std::round(step));
  std::vector<double> ticks;
  const double first = std::floor(lo / step + 1e-9) * step;
  for (double v = first; v < hi + step - 1e-9 && ticks.size() < 100; v += step) {
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

// Role changes: label changes whose robot labels differ from the team's previous ones.
struct Change {
  std::int64_t tick;
  std::optional<sim::Team> team;
  std::string kind;  // "roles", "transition"
  std::string text;
};

std::vector<Change> roleChanges(const sim::Recording& rec) {
  std::vector<Change> out;
  std::array<std::optional<sim::TeamLabels>, sim::kTeams> last;
  for (const auto& c : rec.label_changes) {
    auto& prev = last[sim::index(c.team)];
    if (!prev || prev->robots != c.labels.robots) {
      std::string roles;
      for (const auto& role : c.labels.robots) roles += (roles.empty() ? "" : ", ") + role;
      if (prev) out.push_back({c.tick, c.team, "roles", roles});
    }
    prev = c.labels;
  }
  return out;
}

// Referee commands, goals and role changes on one time axis, the failure and the frames'
// window marked; each mark has a tooltip.
void writeTimeline(std::ostream& html, const sim::Recording& rec, const ScenarioResult& r,
                   double from, double to) {
  const double w = 1000, left = 70, right = 20, end = std::max(to, 1e-3);
  auto x = [&](double t) { return left + (w - left - right) * t / end; };
  const double dt = rec.info.dt;
  // A viewBox without a fixed width: the page scales it to its column (CSS svg.timeline).
  html << "<svg class=\"timeline\" viewBox=\"0 0 " << w
       << " 165\" role=\"img\" aria-label=\"timeline\">\n"
       << "<rect x=\"" << x(from) << "\" y=\"8\" width=\"" << x(to) - x(from)
       << "\" height=\"104\" fill=\"#eef\"><title>frames drawn</title></rect>\n";
  const char* lanes[] = {"referee", "goals", "roles"};
  for (int i = 0; i < 3; ++i) {
    const double y = 25 + 35 * i;
    html << "<text x=\"4\" y=\"" << y + 4 << "\" font-size=\"13\">" << lanes[i] << "</text>"
         << "<line x1=\"" << left << "\" x2=\"" << w - right << "\" y1=\"" << y << "\" y2=\"" << y
         << "\" stroke=\"#bbb\"/>\n";
  }
  constexpr double kCharWidth = 6.5;  // px per character of an 11 px label, about
  double last_label_end = -1e9;
  auto refereeMark = [&](double t, const std::string& text) {
    const double px = x(t);
    html << "<g><title>" << seconds(t) << " " << escapeHtml(text) << "</title><rect x=\"" << px - 2
         << "\" y=\"17\" width=\"4\" height=\"16\" fill=\"#63c\"/>";
    if (px >= last_label_end) {  // labels that would overlap are left to the tooltip
      html << "<text x=\"" << px + 4 << "\" y=\"14\" font-size=\"11\" fill=\"#63c\">"
           << escapeHtml(text) << "</text>";
      last_label_end = px + 4 + kCharWidth * static_cast<double>(text.size()) + 6;
    }
    html << "</g>\n";
  };
  // The restart the scenario starts with is in force at the first tick, before any event.
  const sim::Event* first_referee = nullptr;
  for (const sim::Event& e : rec.events) {
    if (e.kind == sim::EventKind::Referee) {
      first_referee = &e;
      break;
    }
  }
  if (!rec.snapshots.empty() && (first_referee == nullptr || first_referee->tick > 0)) {
    refereeMark(0.0, commandText(rec.snapshots.front().command) + " (start)");
  }
  for (const sim::Event& e : rec.events) {
    const double t = static_cast<double>(e.tick) * dt, px = x(t);
    if (e.kind == sim::EventKind::Referee) {
      refereeMark(t, e.text);
    } else if (e.kind == sim::EventKind::Goal) {
      html << "<g><title>" << seconds(t) << " goal " << escapeHtml(e.text)
           << "</title><circle cx=\"" << px << "\" cy=\"60\" r=\"6\" fill=\"#f80\"/></g>\n";
    }
  }
  for (const Change& c : roleChanges(rec)) {
    const double t = static_cast<double>(c.tick) * dt;
    const char* colour = c.team == sim::Team::Yellow ? "#c90" : "#36f";
    html << "<g><title>" << seconds(t) << " " << sim::toString(*c.team) << " roles "
         << escapeHtml(c.text) << "</title><rect x=\"" << x(t) - 1.5 << "\" y=\""
         << (c.team == sim::Team::Yellow ? 95 : 87) << "\" width=\"3\" height=\"8\" fill=\""
         << colour << "\"/></g>\n";
  }
  // The FAIL label reads towards the middle when the failure is near either end, so it stays
  // inside the picture.
  const double fx = x(r.failure_time);
  const std::string fail_text =
      "FAIL " + seconds(r.failure_time) + " (tick " + std::to_string(r.failure_tick) + ")";
  const double half_label = 4.0 * static_cast<double>(fail_text.size());  // px, 13 px bold
  const char* anchor = fx + half_label > w - 2 ? "end" : fx - half_label < 2 ? "start" : "middle";
  html << "<line x1=\"" << fx << "\" x2=\"" << fx << "\" y1=\"4\" y2=\"118\" stroke=\"#d00\" "
       << "stroke-width=\"2.5\"/><text x=\"" << fx << "\" y=\"146\" font-size=\"13\" fill=\"#d00\" "
       << "text-anchor=\"" << anchor << "\" font-weight=\"bold\">" << fail_text << "</text>\n";
  // Axis: a tick every "nice" step, and its unit.
  const double step = end > 60 ? 10 : end > 20 ? 5 : end > 6 ? 1 : 0.5;
  for (double t = 0; t <= end + 1e-9; t += step) {
    html << "<line x1=\"" << x(t) << "\" x2=\"" << x(t) << "\" y1=\"112\" y2=\"117\" "
         << "stroke=\"#666\"/><text x=\"" << x(t) << "\" y=\"129\" font-size=\"11\" "
         << "text-anchor=\"middle\" fill=\"#444\">" << fmt("%g", t) << "</text>\n";
  }
  html << "<text x=\"4\" y=\"129\" font-size=\"11\" fill=\"#444\">time (s)</text>\n";
  html
      << "</svg>\n<p class=\"note\">Purple: referee commands; orange: goals; blue/yellow: that "
         "team's role changes; shaded: the frames below. Hover a mark for its time and text.</p>\n";
}

// The failed quantity against time over [from, to] (the frames' window) with its limit and
// the failure marked; axes on steps of 1, 2 or 5, whole numbers for counts.
void writePlot(std::ostream& html, const ExpectationResult& e, const Condition& c,
               double failure_time, double from, double to) {
  const double w = 640, h = 220, l = 60, rt = 20, top = 12, bottom = 34;
  double lo = 0, hi = 0;
  bool whole = true;
  for (const auto& [t, v] : e.series) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    whole = whole && v == std::round(v);
  }
  if (e.threshold) {
    lo = std::min(lo, *e.threshold);
    hi = std::max(hi, *e.threshold);
  }
  // Counts (goals, role changes, ticks) get whole-number steps; distances get fine ones.
  whole = whole && c.kind != Condition::Kind::BallIn && c.kind != Condition::Kind::RobotIn;
  if (!(hi > lo)) hi = lo + (whole ? 1.0 : 0.01);
  const std::vector<double> vt = niceTicks(lo, hi, 4, whole);
  const double v0 = vt.front(), v1 = vt.back();
  const double t_lo = std::min(from, e.series.front().first);
  const double t_hi = std::max({to, e.series.back().first, t_lo + 0.1});
  const std::vector<double> tt = niceTicks(t_lo, t_hi, 6, false);
  const double t0 = t_lo, t1 = t_hi;
  auto x = [&](double t) { return l + (w - l - rt) * (t - t0) / (t1 - t0); };
  auto y = [&](double v) { return top + (h - top - bottom) * (1 - (v - v0) / (v1 - v0)); };
  html << "<svg viewBox=\"0 0 " << w << " " << h << "\" width=\"" << w
       << "\" class=\"plot\" role=\"img\" aria-label=\"plot\">\n"
       << "<rect x=\"" << l << "\" y=\"" << top << "\" width=\"" << w - l - rt << "\" height=\""
       << h - top - bottom << "\" fill=\"#fafafa\" stroke=\"#999\"/>\n";
  for (double v : vt) {
    html << "<line x1=\"" << l << "\" x2=\"" << w - rt << "\" y1=\"" << y(v) << "\" y2=\"" << y(v)
         << "\" stroke=\"#e4e4e4\"/><text x=\"" << l - 6 << "\" y=\"" << y(v) + 4
         << "\" font-size=\"11\" text-anchor=\"end\">" << fmt("%g", v) << "</text>\n";
  }
  for (double t : tt) {
    if (t < t0 - 1e-9 || t > t1 + 1e-9) continue;
    html << "<text x=\"" << x(t) << "\" y=\"" << h - bottom + 16 << "\" font-size=\"11\" "
         << "text-anchor=\"middle\">" << fmt("%g", t) << "</text>\n";
  }
  // Samples as steps (a count or a distance holds until the next tick), thinned to ~600.
  html << "<polyline fill=\"none\" stroke=\"#258\" stroke-width=\"2\" points=\"";
  const std::size_t stride = std::max<std::size_t>(1, e.series.size() / 600);
  for (std::size_t i = 0; i < e.series.size(); i += stride) {
    html << fmt("%.1f", x(e.series[i].first)) << "," << fmt("%.1f", y(e.series[i].second)) << " ";
  }
  html << fmt("%.1f", x(e.series.back().first)) << "," << fmt("%.1f", y(e.series.back().second))
       << "\"/>\n";
  for (const auto& [t, v] : e.series) {  // a dot on each sample when there are few
    if (e.series.size() > 30) break;
    html << "<circle cx=\"" << fmt("%.1f", x(t)) << "\" cy=\"" << fmt("%.1f", y(v))
         << "\" r=\"3\" fill=\"#258\"/>";
  }
  if (e.threshold) {
    html << "<line x1=\"" << l << "\" x2=\"" << w - rt << "\" y1=\"" << y(*e.threshold)
         << "\" y2=\"" << y(*e.threshold) << "\" stroke=\"#d00\" stroke-dasharray=\"6 4\"/>"
         << "<text x=\"" << w - rt - 4 << "\" y=\"" << y(*e.threshold) - 5 << "\" font-size=\"12\" "
         << "fill=\"#d00\" text-anchor=\"end\">limit " << fmt("%g", *e.threshold) << "</text>\n";
  }
  const double fx = x(std::clamp(failure_time, t0, t1));
  html << "<line x1=\"" << fx << "\" x2=\"" << fx << "\" y1=\"" << top << "\" y2=\"" << h - bottom
       << "\" stroke=\"#d00\" stroke-width=\"2\"/>\n";
  html << "<text x=\"" << (l + w - rt) / 2 << "\" y=\"" << h - 2 << "\" font-size=\"12\" "
       << "text-anchor=\"middle\">time (s); red line: the failure</text></svg>\n";
}

// Role changes and BT/FSM transitions around the failure, in time order, the failure as a row.
void writeChanges(std::ostream& html, const sim::Recording& rec, const ScenarioResult& r) {
  const double dt = rec.info.dt;
  const auto lo = static_cast<std::int64_t>(std::floor((r.failure_time - kTableBefore) / dt));
  const auto hi = static_cast<std::int64_t>(std::ceil((r.failure_time + kTableAfter) / dt));
  std::vector<Change> rows;
  for (const Change& c : roleChanges(rec)) {
    if (c.tick >= lo && c.tick <= hi) rows.push_back(c);
  }
  // A node the tree stopped ticking goes back to IDLE: dozens of such resets come with each
  // change of branch and would bury the transitions that matter, so each team's resets of one
  // tick are one row (all of them are in transitions.txt).
  struct Resets {
    std::int64_t tick;
    std::optional<sim::Team> team;
    std::vector<std::string> nodes;
  };
  std::vector<Resets> resets;
  const std::string to_idle = " -> IDLE";
  for (const sim::Event& e : rec.events) {
    if (e.tick < lo || e.tick > hi) continue;
    if (e.kind == sim::EventKind::Note && e.text.size() > to_idle.size() &&
        e.text.compare(e.text.size() - to_idle.size(), to_idle.size(), to_idle) == 0) {
      if (resets.empty() || resets.back().tick != e.tick || resets.back().team != e.team) {
        resets.push_back({e.tick, e.team, {}});
      }
      // "bt Coach/A/B/Leaf: SUCCESS -> IDLE": the node's own name.
      const std::string path = e.text.substr(0, e.text.rfind(": "));
      const std::size_t slash = path.rfind('/');
      resets.back().nodes.push_back(slash == std::string::npos ? path : path.substr(slash + 1));
      continue;
    }
    if (e.kind == sim::EventKind::Note) rows.push_back({e.tick, e.team, "transition", e.text});
    if (e.kind == sim::EventKind::Referee) rows.push_back({e.tick, e.team, "referee", e.text});
    if (e.kind == sim::EventKind::Goal) rows.push_back({e.tick, e.team, "goal", e.text});
  }
  for (const Resets& r : resets) {
    std::string names;
    for (std::size_t i = 0; i < r.nodes.size() && i < 4; ++i) {
      names += (i ? ", " : "") + r.nodes[i];
    }
    if (r.nodes.size() > 4) names += ", ...";
    rows.push_back({r.tick, r.team, "reset",
                    std::to_string(r.nodes.size()) + " node" + (r.nodes.size() == 1 ? "" : "s") +
                        " back to IDLE (" + names + ")"});
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Change& a, const Change& b) { return a.tick < b.tick; });
  // Too many: keep those nearest the failure.
  std::size_t skipped = 0;
  while (rows.size() > kMaxTableRows) {
    const bool drop_front = r.failure_tick - rows.front().tick > rows.back().tick - r.failure_tick;
    rows.erase(drop_front ? rows.begin() : rows.end() - 1);
    ++skipped;
  }
  if (rows.empty()) {
    html << "<p class=\"note\">No role changes or transitions in this window.</p>\n";
    return;
  }
  html << "<div class=\"scroll\"><table class=\"changes\"><tr><th>time</th><th>tick</th>"
          "<th>team</th><th>what</th><th></th></tr>\n";
  bool failure_shown = false;
  auto failureRow = [&] {
    html << "<tr class=\"failure\"><td>" << seconds(r.failure_time) << "</td><td>" << r.failure_tick
         << "</td><td></td><td>FAIL</td><td>"
         << escapeHtml(r.expectations.at(*r.failed).description) << "</td></tr>\n";
    failure_shown = true;
  };
  for (const Change& c : rows) {
    if (!failure_shown && c.tick > r.failure_tick) failureRow();
    html << "<tr" << (c.tick > r.failure_tick ? " class=\"after\"" : "") << "><td>"
         << seconds(static_cast<double>(c.tick) * dt) << "</td><td>" << c.tick << "</td><td>"
         << (c.team ? sim::toString(*c.team) : "") << "</td><td>" << c.kind << "</td><td>"
         << escapeHtml(c.text) << "</td></tr>\n";
  }
  if (!failure_shown) failureRow();
  html << "</table></div>\n";
  if (skipped > 0) {
    html << "<p class=\"note\">" << skipped << " more rows farther from the failure are in "
         << "<a href=\"transitions.txt\">transitions.txt</a>.</p>\n";
  }
}

}  // namespace

void writeTrace(const sim::Recording& rec, const std::string& path) {
  std::ofstream out = openOrThrow(path);
  out << "tick,time,referee,ball_x,ball_y,ball_vx,ball_vy";
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      const std::string p = std::string(sim::toString(t)) + std::to_string(i);
      out << "," << p << "_x," << p << "_y," << p << "_heading," << p << "_role";
    }
  }
  out << "\n";
  std::array<sim::TeamLabels, sim::kTeams> labels;
  std::size_t next_change = 0;
  char buf[64];
  for (const sim::Snapshot& s : rec.snapshots) {
    while (next_change < rec.label_changes.size() &&
           rec.label_changes[next_change].tick <= s.world.tick) {
      const auto& c = rec.label_changes[next_change++];
      labels[sim::index(c.team)] = c.labels;
    }
    std::snprintf(buf, sizeof buf, "%lld,%.4f,", static_cast<long long>(s.world.tick),
                  s.world.time);
    out << buf << commandText(s.command);
    std::snprintf(buf, sizeof buf, ",%.4f,%.4f,%.4f,%.4f", s.world.ball.position.x,
                  s.world.ball.position.y, s.world.ball.velocity.x, s.world.ball.velocity.y);
    out << buf;
    for (int t = 0; t < sim::kTeams; ++t) {
      for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
        const auto& r = s.world.robots[t][i];
        std::snprintf(buf, sizeof buf, ",%.4f,%.4f,%.4f,", r.pose.position.x, r.pose.position.y,
                      r.pose.heading);
        out << buf << labels[t].robots[i];
      }
    }
    out << "\n";
  }
}

std::string writeFailureReport(const Scenario& s, const ScenarioResult& r,
                               const std::string& dir_name, const std::string& tool_version) {
  const std::filesystem::path dir(dir_name);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir))
    throw std::invalid_argument("cannot create " + dir.string());
  const sim::Recording& rec = r.recording;

  const double from = std::max(0.0, r.failure_time - kBefore);
  const double to = rec.snapshots.back().world.time;
  const auto [first, last] = ticksBetween(rec, from, to);
  FrameWindowOptions fo;
  fo.every = kEvery;
  fo.frame.overlays = render::Overlays::all();
  const Condition& failed_condition = conditionOf(s, *r.failed);
  fo.frame.subject = subjectOf(failed_condition);
  const std::size_t failing = rec.indexAt(r.failure_time);
  if (rec.snapshots[failing].world.tick == r.failure_tick) fo.mark = failing;
  const FrameWindow frames = writeFrameWindow(rec, first, last, dir / "frames", fo);
  writeTrace(rec, (dir / "trace.csv").string());
  writeTransitions(rec, (dir / "transitions.txt").string());

  const ExpectationResult& failed = r.expectations.at(*r.failed);
  std::ofstream html = openOrThrow((dir / "index.html").string());
  html << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>FAIL " << escapeHtml(s.name)
       << "</title>\n<style>" << kStyle << "</style></head><body>\n";
  html << "<h1><span class=\"FAIL\">FAIL</span> " << escapeHtml(s.name) << "</h1>\n<p>"
       << escapeHtml(s.description) << "</p>\n";
  html << "<div class=\"replay\">replay (seed " << s.seed << "): <code>"
       << escapeHtml(replayCommand(s, from, to)) << "</code></div>\n";
  html << "<table class=\"facts\"><tr><th>failed</th><td class=\"FAIL\">"
       << escapeHtml(failed.section) << ": " << escapeHtml(failed.description) << "</td></tr>"
       << "<tr><th>why</th><td>" << escapeHtml(failed.detail);
  if (const std::string bound = boundBroken(failed, failed_condition); !bound.empty()) {
    html << "<br><span class=\"bound\">" << escapeHtml(bound) << "</span>";
  }
  html << "</td></tr>"
       << "<tr><th>when</th><td>" << fmt("tick %lld, ", static_cast<double>(r.failure_tick), true)
       << seconds(r.failure_time) << " (frame "
       << (frames.marked ? std::to_string(*frames.marked) : "-") << ", marked below)</td></tr>"
       << "<tr><th>seed</th><td>" << s.seed << "</td></tr>"
       << "<tr><th>file</th><td><code>" << escapeHtml(s.file) << "</code></td></tr>"
       << "<tr><th>teams</th><td>blue " << escapeHtml(s.team(sim::Team::Blue).policy) << ", yellow "
       << escapeHtml(s.team(sim::Team::Yellow).policy) << "</td></tr>"
       << "<tr><th>vsss</th><td>" << escapeHtml(std::string(buildVersion()))
       << "</td></tr></table>\n";

  html << "<h2>Expectations</h2>\n<table><tr><th>status</th><th>section</th><th>expectation</th>"
          "<th>detail</th></tr>\n";
  for (std::size_t i = 0; i < r.expectations.size(); ++i) {
    const ExpectationResult& e = r.expectations[i];
    const Status st = statusOf(e, conditionOf(s, i), r.failure_time);
    html << "<tr><td class=\"" << st.css << "\">" << escapeHtml(st.text) << "</td><td>"
         << escapeHtml(e.section) << "</td><td>" << escapeHtml(e.description) << "</td><td>"
         << escapeHtml(e.detail) << "</td></tr>\n";
  }
  html << "</table>\n<p class=\"note\">Statuses: <b>held throughout</b> (always/never, the whole "
          "run); <b>held until T</b> (it had not broken when the run stopped at the failure); "
          "<b>met at T</b> (eventually); <b>not met</b> (eventually: its deadline passed); <b>not "
          "reached</b> (eventually: the run stopped at the failure before its deadline, so it "
          "neither passed nor failed; the console shows <code>----</code>); <b>failed at T</b> "
          "(always/never broke).</p>\n";

  html << "<h2>Timeline</h2>\n";
  writeTimeline(html, rec, r, from, to);
  if (!failed.series.empty()) {
    html << "<h2>" << escapeHtml(failed.quantity) << "</h2>\n";
    writePlot(html, failed, failed_condition, r.failure_time, from, to);
  }
  html << "<h2>Frames, " << seconds(frames.times.front()) << " to " << seconds(frames.times.back())
       << "</h2>\n<div class=\"frames\">";
  if (frames.marked) {
    const std::string name = frames.frames[*frames.marked];
    // At its own size (its labels are drawn 14 px tall), never shrunk by the page.
    html << "<figure><a href=\"frames/" << name << "\"><img class=\"big\" src=\"frames/" << name
         << "\" width=\"" << fo.frame.width << "\" height=\"" << fo.frame.height
         << "\" alt=\"the failing frame\"></a><figcaption>the failing tick, "
         << seconds(frames.times[*frames.marked]);
    if (fo.frame.subject) {
      html << "; ringed in cyan: " << sim::toString(fo.frame.subject->first) << " robot "
           << fo.frame.subject->second << ", whom the failed expectation is about";
    }
    html << "</figcaption></figure>";
  }
  html << "<figure><img src=\"frames/legend.png\" alt=\"legend\"><figcaption>what the marks "
          "mean</figcaption></figure></div>\n"
       << "<p><img src=\"frames/contact_sheet.png\" alt=\"contact sheet\"></p>\n"
       << "<p>Every frame (" << frames.frames.size() << ", " << 1.0 / (rec.info.dt * kEvery)
       << " per second):</p>\n<p class=\"links\">";
  for (std::size_t i = 0; i < frames.frames.size(); ++i) {
    const bool marked = frames.marked && *frames.marked == i;
    html << "<a" << (marked ? " class=\"FAIL\"" : "") << " href=\"frames/" << frames.frames[i]
         << "\">" << fmt("%.2f", frames.times[i]) << "</a> ";
  }
  html << "</p>\n";
  html << "<h2>Around the failure (" << seconds(r.failure_time - kTableBefore) << " to "
       << seconds(r.failure_time + kTableAfter) << ")</h2>\n";
  writeChanges(html, rec, r);

  html << "<p>Files: <a href=\"trace.csv\">trace.csv</a> (every tick: referee, ball, poses, "
          "roles), <a href=\"transitions.txt\">transitions.txt</a> (every behavior-tree and FSM "
          "transition).</p>\n";
  if (!tool_version.empty())
    html << "<p class=\"note\">Written by vsss " << escapeHtml(tool_version) << ".</p>\n";
  html << "</body></html>\n";
  return (dir / "index.html").string();
}

void writeJunit(const std::vector<ScenarioOutcome>& outcomes, const std::string& path) {
  std::ofstream out = openOrThrow(path);
  int failures = 0, errors = 0;
  for (const auto& o : outcomes) {
    failures += !o.passed && !o.bad_file ? 1 : 0;
    errors += o.bad_file ? 1 : 0;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"vsss scenarios\" tests=\""
      << outcomes.size() << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n";
  for (const auto& o : outcomes) {
    char time[32];
    std::snprintf(time, sizeof time, "%.3f", o.seconds);
    out << "  <testcase classname=\"" << escapeHtml(o.file) << "\" name=\"" << escapeHtml(o.name)
        << "\" time=\"" << time << "\">";
    if (o.bad_file)
      out << "<error message=\"" << escapeHtml(o.failure) << "\"/>";
    else if (!o.passed)
      out << "<failure message=\"" << escapeHtml(o.failure) << "\"/>";
    out << "</testcase>\n";
  }
  out << "</testsuite>\n";
}

}  // namespace vsss::app
