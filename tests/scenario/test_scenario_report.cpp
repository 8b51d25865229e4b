#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "vsss/app/scenario.h"
#include "vsss/app/scenario_report.h"
#include "vsss/app/scenario_runner.h"
#include "vsss/render/image.h"

using namespace vsss::app;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("a failing scenario's report has its frames, trace, transitions and HTML") {
  const Scenario s =
      loadScenario(std::string(VSSS_SOURCE_DIR) + "/tests/scenario/failing/idle_never_scores.yaml");
  const ScenarioResult r = runScenario(s);
  REQUIRE_FALSE(r.passed);
  REQUIRE(r.failed);
  CHECK(r.expectations[*r.failed].description == "a goal by blue");
  CHECK(r.failure_time == Approx(3.0).margin(0.05));
  // It played on 0.5 s after the failure for the report.
  CHECK(r.end_time == Approx(r.failure_time + 0.5).margin(0.02));

  const fs::path dir = fs::path(VSSS_BINARY_DIR) / "test-reports" / "idle_team_scores";
  fs::remove_all(dir);
  const std::string index = writeFailureReport(s, r, dir.string());
  CHECK(index == (dir / "index.html").string());

  // Frames from 3 s before the failure (here: from the start) to 0.5 s after, every 3 ticks.
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "frames")) {
    frames += e.path().filename().string().rfind("frame_", 0) == 0 ? 1 : 0;
  }
  CHECK(frames == r.recording.snapshots.size() / 3 + (r.recording.snapshots.size() % 3 ? 1 : 0));
  const vsss::render::Image frame =
      vsss::render::readPng((dir / "frames" / "frame_000000.png").string());
  CHECK(frame.width == 800);
  CHECK(frame.height == 700);
  CHECK(fs::file_size(dir / "frames" / "contact_sheet.png") > 1000);

  CHECK(fs::file_size(dir / "frames" / "legend.png") > 1000);
  const std::string html = slurp(dir / "index.html");
  CHECK(html.find("idle_team_scores") != std::string::npos);
  // Statuses a person can read: the unmet goal and the check that held until the failure.
  CHECK(html.find("not met (3.02 s)") != std::string::npos);
  CHECK(html.find("held until 3.02 s") != std::string::npos);
  // The console's "----" appears only where the status note explains it.
  const bool dashes_explained = html.find("----") == html.find("<code>----</code>") + 6;
  CHECK(dashes_explained);
  // The failing frame is shown at its own size, not shrunk by the page's CSS.
  CHECK(html.find("width:560px") == std::string::npos);
  CHECK(html.find("class=\"big\" src=\"frames/frame_") != std::string::npos);
  CHECK(html.find("width=\"800\" height=\"700\" alt=\"the failing frame\"") != std::string::npos);
  // The timeline scales with the page, says its unit, and labels the restart in force at 0 s.
  CHECK(html.find("<svg class=\"timeline\" viewBox=") != std::string::npos);
  CHECK(html.find("<svg width=\"1000\"") == std::string::npos);
  CHECK(html.find(">time (s)</text>") != std::string::npos);
  // Which bound broke, in words.
  CHECK(html.find("goals by blue had to reach &gt;= 1 by 3.00 s; it got no higher than 0") !=
        std::string::npos);
  // The replay command sits above everything else but the title and description.
  CHECK(html.find("class=\"replay\"") < html.find("<h2>"));
  // The timeline marks the failure; the plot shows blue's goals against the limit of one.
  CHECK(html.find("FAIL 3.02 s (tick 181)") != std::string::npos);
  CHECK(html.find("<h2>goals by blue</h2>") != std::string::npos);
  CHECK(html.find("limit 1") != std::string::npos);
  // Role changes and BT transitions of the window, inline, with the failure as a row.
  CHECK(html.find("<td>roles</td>") != std::string::npos);
  CHECK(html.find("<td>transition</td><td>bt Coach") != std::string::npos);
  CHECK(html.find("<tr class=\"failure\">") != std::string::npos);
  // Nodes going back to IDLE are one row per tick and team, not one row each.
  CHECK(html.find("-&gt; IDLE</td>") == std::string::npos);
  CHECK(html.find("back to IDLE (") != std::string::npos);
  // Every frame is linked, the failing one marked and shown large.
  CHECK(html.find("href=\"frames/frame_000000.png\"") != std::string::npos);
  CHECK(html.find("class=\"FAIL\" href=\"frames/frame_") != std::string::npos);
  CHECK(html.find("alt=\"the failing frame\"") != std::string::npos);
  CHECK(html.find("not met within 3.00 s") != std::string::npos);
  CHECK(html.find("vsss replay") != std::string::npos);
  CHECK(html.find("--seed 2 --from") != std::string::npos);  // replays the seed that failed
  CHECK(html.find("seed</th><td>2<") != std::string::npos);
  CHECK(html.find("frames/contact_sheet.png") != std::string::npos);

  std::istringstream trace(slurp(dir / "trace.csv"));
  std::string header, line;
  std::getline(trace, header);
  CHECK(header.rfind("tick,time,referee,ball_x,ball_y", 0) == 0);
  CHECK(header.find("yellow2_role") != std::string::npos);
  std::size_t rows = 0;
  while (std::getline(trace, line)) ++rows;
  CHECK(rows == r.recording.snapshots.size());

  const std::string transitions = slurp(dir / "transitions.txt");
  CHECK(transitions.find("yellow  bt Coach") != std::string::npos);
}

TEST_CASE("the failure report renders in headless Chromium as a page with content") {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    WARN("chromium is not installed (scripts/install-deps.sh installs it): skipped");
    return;
  }
  const Scenario s =
      loadScenario(std::string(VSSS_SOURCE_DIR) + "/tests/scenario/failing/idle_never_scores.yaml");
  const ScenarioResult r = runScenario(s);
  const fs::path dir = fs::path(VSSS_BINARY_DIR) / "test-reports" / "chromium" / "report";
  fs::remove_all(dir.parent_path());
  const std::string index = writeFailureReport(s, r, dir.string());
  const fs::path shot = dir.parent_path() / "screenshot.png";
  const fs::path profile = dir.parent_path() / "profile";  // fresh: no state from other runs
  // As root Chromium needs --no-sandbox; the rest keeps it off the network and quiet.
  const std::string command =
      "timeout 240 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--hide-scrollbars --window-size=1280,2400 --user-data-dir='" +
      profile.string() + "' --screenshot='" + shot.string() + "' 'file://" +
      fs::absolute(index).string() + "' >'" + (dir.parent_path() / "chromium.log").string() +
      "' 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  const vsss::render::Image image = vsss::render::readPng(shot.string());
  REQUIRE(image.width == 1280);
  REQUIRE(image.height == 2400);
  // Not blank: plenty of ink and of colours, the dark replay bar near the top, the failure's red.
  std::size_t ink = 0, red = 0, dark_top = 0;
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height; y += 2) {
    for (int x = 0; x < image.width; x += 2) {
      const auto c = image.at(x, y);
      if (c.r < 200 || c.g < 200 || c.b < 200) ++ink;
      if (c.r > 150 && c.g < 60 && c.b < 60) ++red;
      if (y < 200 && c.r < 60 && c.g < 60 && c.b < 60) ++dark_top;
      if (colours.size() < 5000) colours.insert(c.r << 16 | c.g << 8 | c.b);
    }
  }
  const std::size_t samples = static_cast<std::size_t>(image.width / 2) * (image.height / 2);
  CHECK(ink > samples / 20);  // the page measured about 8 % ink
  CHECK(colours.size() > 200);
  CHECK(red > 100);
  CHECK(dark_top > 2000);
}

namespace {
// The timeline's FAIL label: where its text starts and ends, in the SVG's px, at 8 px per
// character (13 px bold sans-serif averages less), whatever its text-anchor.
std::pair<double, double> failLabelExtent(const std::string& html) {
  const auto at = html.find("font-weight=\"bold\">FAIL ");
  REQUIRE(at != std::string::npos);
  const auto tag = html.rfind("<text x=\"", at);
  REQUIRE(tag != std::string::npos);
  const double x = std::stod(html.substr(tag + 9));
  const auto a = html.find("text-anchor=\"", tag) + 13;
  const std::string anchor = html.substr(a, html.find('"', a) - a);
  const auto text = html.find('>', at) + 1;
  const double width = 8.0 * static_cast<double>(html.find('<', text) - text);
  const double start = anchor == "start" ? x : anchor == "end" ? x - width : x - width / 2;
  return {start, start + width};
}
}  // namespace

TEST_CASE("a failure at the first tick: the goal not reached, the robot ringed, a readable plot") {
  const Scenario s =
      loadScenario(std::string(VSSS_SOURCE_DIR) + "/tests/scenario/failing/fails_at_once.yaml");
  const ScenarioResult r = runScenario(s);
  REQUIRE(r.failed);
  REQUIRE(r.failure_tick <= 2);
  const fs::path dir = fs::path(VSSS_BINARY_DIR) / "test-reports" / "fails_at_once";
  fs::remove_all(dir);
  writeFailureReport(s, r, dir.string());
  const std::string html = slurp(dir / "index.html");
  // The goal whose deadline (5 s) the run never reached is not a second failure.
  CHECK(html.find("not reached: the run stopped at ") != std::string::npos);
  CHECK(html.find("before its deadline 5.00 s") != std::string::npos);
  CHECK(html.find("class=\"FAIL\">not met") == std::string::npos);
  CHECK(html.find("<b>not reached</b>") != std::string::npos);
  // The robot it is about is named under the frame and ringed in it.
  CHECK(html.find("ringed in cyan: blue robot 1") != std::string::npos);
  const vsss::render::Image frame =
      vsss::render::readPng((dir / "frames" / "frame_000000.png").string());
  std::size_t ring = 0;
  for (std::size_t i = 0; i + 3 < frame.rgba.size(); i += 4) {
    ring += frame.rgba[i] == 0 && frame.rgba[i + 1] == 235 && frame.rgba[i + 2] == 255 ? 1 : 0;
  }
  CHECK(ring > 100);
  // The bound: the distance outside the box had to stay <= 0.
  CHECK(html.find("had to stay &lt;= 0; it was ") != std::string::npos);
  // The plot: one sample at the start, but a time axis over the frames' window with distinct
  // tick labels, and a value axis on round steps.
  const auto plot = html.find("aria-label=\"plot\"");
  REQUIRE(plot != std::string::npos);
  const std::string svg = html.substr(plot, html.find("</svg>", plot) - plot);
  std::set<std::string> labels;
  for (auto at = svg.find("text-anchor=\"middle\">"); at != std::string::npos;
       at = svg.find("text-anchor=\"middle\">", at + 1)) {
    labels.insert(svg.substr(at + 21, svg.find('<', at) - at - 21));
  }
  CHECK(labels.size() >= 4);
  CHECK(svg.find("0.000") == std::string::npos);
  CHECK(svg.find("<circle") != std::string::npos);  // the few samples are dots
  // The FAIL label stays inside the picture.
  const auto [x0, x1] = failLabelExtent(html);
  CHECK(x0 >= 0);
  CHECK(x1 <= 1000);
}

TEST_CASE("the timeline's FAIL label near the right end reads to the left, inside the picture") {
  const Scenario s =
      loadScenario(std::string(VSSS_SOURCE_DIR) + "/tests/scenario/failing/idle_never_scores.yaml");
  ScenarioResult r = runScenario(s);
  r.failure_time = r.end_time;  // as when the failure is the last thing recorded
  const fs::path dir = fs::path(VSSS_BINARY_DIR) / "test-reports" / "fail_at_end";
  fs::remove_all(dir);
  writeFailureReport(s, r, dir.string());
  const auto [x0, x1] = failLabelExtent(slurp(dir / "index.html"));
  CHECK(x0 >= 0);
  CHECK(x1 <= 1000);  // centred on the failure at the right end, it reached 1060
}

TEST_CASE("JUnit XML counts failures and errors") {
  const fs::path path = fs::path(VSSS_BINARY_DIR) / "test-reports" / "junit.xml";
  fs::create_directories(path.parent_path());
  writeJunit({{"a.yaml", "a", true},
              {"b.yaml", "b", false, "eventually: x <y>"},
              {"c.yaml", "c", false, "bad", true}},
             path.string());
  const std::string xml = slurp(path);
  CHECK(xml.find("tests=\"3\" failures=\"1\" errors=\"1\"") != std::string::npos);
  CHECK(xml.find("<failure message=\"eventually: x &lt;y&gt;\"/>") != std::string::npos);
}

TEST_CASE("JUnit time is the wall time a run took, not the simulated seconds") {
  const fs::path dir = fs::path(VSSS_BINARY_DIR) / "test-reports" / "junit-time";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string xml = (dir / "junit.xml").string();
  // idle_never_scores simulates 3.5 s; running it takes a fraction of that here.
  const std::string command =
      std::string("'") + VSSS_BINARY_DIR + "/app/vsss' scenario '" + VSSS_SOURCE_DIR +
      "/tests/scenario/failing/idle_never_scores.yaml' --junit '" + xml + "' >/dev/null 2>&1";
  CHECK(WEXITSTATUS(std::system(command.c_str())) == 1);
  const std::string text = slurp(xml);
  const auto at = text.find("time=\"");
  REQUIRE(at != std::string::npos);
  const double seconds = std::stod(text.substr(at + 6));
  CHECK(seconds > 0.0);
  CHECK(seconds < 3.0);  // a simulated time would read 3.5
}

TEST_CASE("a scenario ends early once every eventually goal holds") {
  const Scenario s = loadScenario(std::string(VSSS_SOURCE_DIR) + "/scenarios/bt/kickoff_for.yaml");
  const ScenarioResult r = runScenario(s);
  CHECK(r.passed);
  CHECK(r.end_time < s.time_limit);
}
