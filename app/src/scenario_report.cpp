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
    "img{max-width:100%}img.big{width:560px}.frames{display:flex;gap:1.5em;flex-wrap:wrap;"
    "align-items:flex-start}figure{margin:0}figcaption{color:#555;font-size:.9em}"
    ".links a{font-family:monospace;margin-right:.3em}tr.after td{color:#888}"
    "tr.failure td{background:#fdd;font-weight:bold}svg text{font-family:sans-serif}"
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

// What a person wants to know about an expectation in a failed run (see the page's note).
Status statusOf(const ExpectationResult& e, double failure_time) {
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
  return goal ? Status{"not met", "HELD"} : Status{"held until " + seconds(failure_time), "HELD"};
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
  html << "<svg width=\"" << w << "\" height=\"150\" viewBox=\"0 0 " << w
       << " 150\" role=\"img\" aria-label=\"timeline\">\n"
       << "<rect x=\"" << x(from) << "\" y=\"8\" width=\"" << x(to) - x(from)
       << "\" height=\"104\" fill=\"#eef\"><title>frames drawn</title></rect>\n";
  const char* lanes[] = {"referee", "goals", "roles"};
  for (int i = 0; i < 3; ++i) {
    const double y = 25 + 35 * i;
    html << "<text x=\"4\" y=\"" << y + 4 << "\" font-size=\"13\">" << lanes[i] << "</text>"
         << "<line x1=\"" << left << "\" x2=\"" << w - right << "\" y1=\"" << y << "\" y2=\"" << y
         << "\" stroke=\"#bbb\"/>\n";
  }
  double last_label = -1e9;
  for (const sim::Event& e : rec.events) {
    const double t = static_cast<double>(e.tick) * dt, px = x(t);
    if (e.kind == sim::EventKind::Referee) {
      html << "<g><title>" << seconds(t) << " " << escapeHtml(e.text) << "</title><rect x=\""
           << px - 2 << "\" y=\"17\" width=\"4\" height=\"16\" fill=\"#63c\"/>";
      if (px - last_label > 90) {  // labels that would overlap are left to the tooltip
        html << "<text x=\"" << px + 4 << "\" y=\"14\" font-size=\"11\" fill=\"#63c\">"
             << escapeHtml(e.text) << "</text>";
        last_label = px;
      }
      html << "</g>\n";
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
  const double fx = x(r.failure_time);
  html << "<line x1=\"" << fx << "\" x2=\"" << fx << "\" y1=\"4\" y2=\"118\" stroke=\"#d00\" "
       << "stroke-width=\"2.5\"/><text x=\"" << fx << "\" y=\"146\" font-size=\"13\" fill=\"#d00\" "
       << "text-anchor=\"middle\" font-weight=\"bold\">FAIL " << seconds(r.failure_time)
       << " (tick " << r.failure_tick << ")</text>\n";
  // Axis: a tick every "nice" step.
  const double step = end > 60 ? 10 : end > 20 ? 5 : end > 6 ? 1 : 0.5;
  for (double t = 0; t <= end + 1e-9; t += step) {
    html << "<line x1=\"" << x(t) << "\" x2=\"" << x(t) << "\" y1=\"112\" y2=\"117\" "
         << "stroke=\"#666\"/><text x=\"" << x(t) << "\" y=\"129\" font-size=\"11\" "
         << "text-anchor=\"middle\" fill=\"#444\">" << fmt("%g", t) << "</text>\n";
  }
  html
      << "</svg>\n<p class=\"note\">Purple: referee commands; orange: goals; blue/yellow: that "
         "team's role changes; shaded: the frames below. Hover a mark for its time and text.</p>\n";
}

// The failed quantity against time with its limit and the failure marked.
void writePlot(std::ostream& html, const ExpectationResult& e, double failure_time) {
  const double w = 640, h = 220, l = 60, rt = 20, top = 12, bottom = 34;
  double t0 = e.series.front().first, t1 = std::max(e.series.back().first, t0 + 1e-3);
  double v0 = 0, v1 = 0;
  for (const auto& [t, v] : e.series) {
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  if (e.threshold) {
    v0 = std::min(v0, *e.threshold);
    v1 = std::max(v1, *e.threshold);
  }
  if (v1 - v0 < 1e-9) v1 = v0 + 1;
  v1 += (v1 - v0) * 0.1;
  auto x = [&](double t) { return l + (w - l - rt) * (t - t0) / (t1 - t0); };
  auto y = [&](double v) { return top + (h - top - bottom) * (1 - (v - v0) / (v1 - v0)); };
  html << "<svg width=\"" << w << "\" height=\"" << h << "\" role=\"img\" aria-label=\"plot\">\n"
       << "<rect x=\"" << l << "\" y=\"" << top << "\" width=\"" << w - l - rt << "\" height=\""
       << h - top - bottom << "\" fill=\"#fafafa\" stroke=\"#999\"/>\n<polyline fill=\"none\" "
       << "stroke=\"#258\" stroke-width=\"2\" points=\"";
  const std::size_t stride = std::max<std::size_t>(1, e.series.size() / 600);
  for (std::size_t i = 0; i < e.series.size(); i += stride) {
    html << fmt("%.1f", x(e.series[i].first)) << "," << fmt("%.1f", y(e.series[i].second)) << " ";
  }
  html << fmt("%.1f", x(e.series.back().first)) << "," << fmt("%.1f", y(e.series.back().second))
       << "\"/>\n";
  if (e.threshold) {
    html << "<line x1=\"" << l << "\" x2=\"" << w - rt << "\" y1=\"" << y(*e.threshold)
         << "\" y2=\"" << y(*e.threshold) << "\" stroke=\"#d00\" stroke-dasharray=\"6 4\"/>"
         << "<text x=\"" << w - rt - 4 << "\" y=\"" << y(*e.threshold) - 5 << "\" font-size=\"12\" "
         << "fill=\"#d00\" text-anchor=\"end\">limit " << fmt("%g", *e.threshold) << "</text>\n";
  }
  const double fx = x(std::clamp(failure_time, t0, t1));
  html << "<line x1=\"" << fx << "\" x2=\"" << fx << "\" y1=\"" << top << "\" y2=\"" << h - bottom
       << "\" stroke=\"#d00\" stroke-width=\"2\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double t = t0 + (t1 - t0) * k / 4, v = v0 + (v1 - v0) * k / 4;
    html << "<text x=\"" << x(t) << "\" y=\"" << h - bottom + 16 << "\" font-size=\"11\" "
         << "text-anchor=\"middle\">" << fmt("%.2f", t) << "</text><text x=\"" << l - 6 << "\" y=\""
         << y(v) + 4 << "\" font-size=\"11\" text-anchor=\"end\">" << fmt("%.3g", v) << "</text>\n";
  }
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
  for (const sim::Event& e : rec.events) {
    if (e.tick < lo || e.tick > hi) continue;
    if (e.kind == sim::EventKind::Note) rows.push_back({e.tick, e.team, "transition", e.text});
    if (e.kind == sim::EventKind::Referee) rows.push_back({e.tick, e.team, "referee", e.text});
    if (e.kind == sim::EventKind::Goal) rows.push_back({e.tick, e.team, "goal", e.text});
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
                               const std::string& dir_name) {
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
       << "<tr><th>why</th><td>" << escapeHtml(failed.detail) << "</td></tr>"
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
  for (const auto& e : r.expectations) {
    const Status st = statusOf(e, r.failure_time);
    html << "<tr><td class=\"" << st.css << "\">" << escapeHtml(st.text) << "</td><td>"
         << escapeHtml(e.section) << "</td><td>" << escapeHtml(e.description) << "</td><td>"
         << escapeHtml(e.detail) << "</td></tr>\n";
  }
  html << "</table>\n<p class=\"note\">Statuses: <b>held throughout</b> (always/never, the whole "
          "run); <b>held until T</b> (it had not broken when the run stopped at the failure); "
          "<b>met at T</b> (eventually); <b>not met</b> (eventually, by its deadline or when the "
          "run stopped); <b>failed at T</b> (always/never broke).</p>\n";

  html << "<h2>Timeline</h2>\n";
  writeTimeline(html, rec, r, from, to);
  if (!failed.series.empty()) {
    html << "<h2>" << escapeHtml(failed.quantity) << "</h2>\n";
    writePlot(html, failed, r.failure_time);
  }
  html << "<h2>Frames, " << seconds(frames.times.front()) << " to " << seconds(frames.times.back())
       << "</h2>\n<div class=\"frames\">";
  if (frames.marked) {
    const std::string name = frames.frames[*frames.marked];
    html << "<figure><a href=\"frames/" << name << "\"><img class=\"big\" src=\"frames/" << name
         << "\" alt=\"the failing frame\"></a><figcaption>the failing tick, "
         << seconds(frames.times[*frames.marked]) << "</figcaption></figure>";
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
          "transition).</p>\n</body></html>\n";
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
