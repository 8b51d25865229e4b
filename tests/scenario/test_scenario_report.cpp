#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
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

  const std::string html = slurp(dir / "index.html");
  CHECK(html.find("idle_team_scores") != std::string::npos);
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
