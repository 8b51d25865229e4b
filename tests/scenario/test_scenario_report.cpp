#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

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
  CHECK(html.find("----") == std::string::npos);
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

TEST_CASE("a scenario ends early once every eventually goal holds") {
  const Scenario s = loadScenario(std::string(VSSS_SOURCE_DIR) + "/scenarios/bt/kickoff_for.yaml");
  const ScenarioResult r = runScenario(s);
  CHECK(r.passed);
  CHECK(r.end_time < s.time_limit);
}
