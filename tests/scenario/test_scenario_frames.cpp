// Every scenario file's frames, as a failure report would draw them: no robot label covers
// another, read from the label boxes the scene builder placed.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vsss/app/scenario.h"
#include "vsss/app/scenario_runner.h"
#include "vsss/render/frame.h"
#include "vsss/render/text.h"

using namespace vsss;
namespace fs = std::filesystem;

TEST_CASE("no robot label overlaps another in any scenario file's frames") {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(VSSS_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 40);
  const sim::FieldModel field;
  render::FrameOptions options;  // a report's frames: 800x700, every overlay
  options.overlays = render::Overlays::all();
  std::size_t frames = 0;
  for (const fs::path& file : files) {
    const app::Scenario s = app::loadScenario(file.string());
    const app::ScenarioResult r = app::runScenario(s);
    const sim::Recording& rec = r.recording;
    const auto ticks = render::refereeTicks(rec);
    // A frame every 0.25 s (the start's line-up, every restart's), the failure's if any, the end.
    std::vector<std::size_t> picks;
    for (std::size_t i = 0; i < rec.snapshots.size(); i += 15) picks.push_back(i);
    picks.push_back(rec.snapshots.size() - 1);
    if (r.failed) picks.push_back(rec.indexAt(r.failure_time));
    for (std::size_t i : picks) {
      const render::Scene scene =
          render::buildFrameScene(render::frameInput(rec, i, 2.0, &ticks), field, options);
      std::vector<render::Rect> boxes;
      for (const render::Item* item : scene.findAll("label ")) {
        const auto& t = std::get<render::Text>(item->shape);
        boxes.push_back(render::placeText(t, scene.view.toPixel(t.anchor)).box);
      }
      REQUIRE(boxes.size() == 6);
      for (std::size_t a = 0; a < boxes.size(); ++a) {
        for (std::size_t b = a + 1; b < boxes.size(); ++b) {
          const auto &p = boxes[a], &q = boxes[b];
          const bool overlap = p.x0 < q.x1 && q.x0 < p.x1 && p.y0 < q.y1 && q.y0 < p.y1;
          if (overlap) {
            FAIL_CHECK(file.filename().string()
                       << " at " << rec.snapshots[i].world.time << " s: labels " << a << " and "
                       << b << " overlap");
          }
        }
      }
      ++frames;
    }
  }
  CHECK(frames > 500);
}
