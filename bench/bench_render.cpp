// bench_render: frames per second of the off-screen renderer at 800x700 with every overlay on,
// for each step (scene building, tessellation, OSMesa/llvmpipe drawing with the frame's
// backdrop kept from the last frame, as a window of frames draws, and redrawn), and for drawing
// plus a PNG written by stb_image_write with zlib at several levels (the project's default,
// PngOptions{}, is level 1). Set LP_NUM_THREADS=0 to keep llvmpipe on the calling thread (one
// core). Usage: bench_render [frames per measurement, default 200] [output PNG, default /tmp/...]
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "vsss/render/backend.h"
#include "vsss/render/frame.h"
#include "vsss/render/image.h"
#include "vsss/render/tessellate.h"

namespace {

// CPU time of the process, not wall time: on a machine shared with other jobs the wall clock
// mostly measures the others. With LP_NUM_THREADS=0 all the drawing is on this thread, so this
// is one core's time per frame.
struct Clock {
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};
using namespace vsss::render;
using vsss::sim::Team;

// A busy mid-game moment: six robots, two seconds of trails, targets and labels.
FrameInput busyFrame(int k) {
  FrameInput in;
  auto& w = in.snapshot.world;
  w.tick = 1000 + k;
  w.time = w.tick / 60.0;
  const double phase = 0.05 * k;
  w.ball.position = {0.5 * std::cos(phase), 0.4 * std::sin(phase)};
  for (int t = 0; t < vsss::sim::kTeams; ++t) {
    for (int id = 0; id < vsss::sim::kRobotsPerTeam; ++id) {
      const double a = phase + t * 1.3 + id * 2.1;
      w.robots[t][id].pose = {{0.6 * std::cos(a), 0.5 * std::sin(1.3 * a)}, a};
      in.snapshot.targets[t][id] = vsss::sim::Vec2{0.3 * std::sin(a), 0.3 * std::cos(a)};
      for (int s = 0; s < 120; ++s) {
        const double b = a - 0.01 * (120 - s);
        in.trails.robots[t][id].push_back({0.6 * std::cos(b), 0.5 * std::sin(1.3 * b)});
      }
    }
    in.labels[t] = {{"goalkeeper", "supporter", "attacker"}, "attacking", "Root > Play > Attack"};
  }
  for (int s = 0; s < 120; ++s) {
    const double b = phase - 0.005 * (120 - s);
    in.trails.ball.push_back({0.5 * std::cos(b), 0.4 * std::sin(b)});
  }
  return in;
}

constexpr int kRounds = 3;  // the machine is shared: report the best of a few rounds

// Best frames/s over kRounds rounds of `frames` calls of draw(k).
double bestFps(int frames, auto&& draw) {
  double best = 0.0;
  for (int r = 0; r < kRounds; ++r) {
    const auto start = Clock::now();
    for (int k = 0; k < frames; ++k) draw(k);
    best = std::max(best, frames / (Clock::now() - start));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  const std::string png =
      argc > 2 ? argv[2]
               : (std::filesystem::temp_directory_path() / "bench_render_frame.png").string();
  const auto backend = makeBackend();  // OSMesa, which the tools use
  FrameOptions options;                // 800 x 700
  options.overlays = Overlays::all();
  const vsss::sim::FieldModel field;

  (void)backend->draw(buildFrameScene(busyFrame(0), field, options));  // warm up llvmpipe's JIT
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf(
      "backend: %s; LP_NUM_THREADS=%s\nframe: %dx%d, all overlays; best of %d rounds of %d "
      "frames\n\n",
      backend->name().c_str(), threads != nullptr ? threads : "(unset: one per core)",
      options.width, options.height, kRounds, frames);

  std::vector<FrameInput> inputs;  // made beforehand: their cost is not the renderer's
  for (int k = 0; k < frames; ++k) inputs.push_back(busyFrame(k));
  const Scene sample = buildFrameScene(inputs[0], field, options);
  const std::size_t triangles = tessellate(sample).triangles.size() / 3;

  const double build =
      bestFps(frames, [&](int k) { (void)buildFrameScene(inputs[k], field, options); });
  std::printf("%-50s %8.0f frames/s  (%.1f us/frame, %zu items)\n", "scene building", build,
              1e6 / build, sample.items.size());
  DrawList list;
  const double tess = bestFps(frames, [&](int) { tessellate(sample, list); });
  std::printf("%-50s %8.0f frames/s  (%.1f us/frame, %zu triangles)\n", "tessellation", tess,
              1e6 / tess, triangles);
  // The first frame of a window, or a window whose field changes every frame: the goals' tints
  // follow the ends, so alternating ends gives every frame a backdrop the last one lacked.
  std::vector<FrameInput> swapping = inputs;
  for (int k = 1; k < frames; k += 2) swapping[k].snapshot.world.left_team = Team::Yellow;
  auto line = [&](const std::string& what, double fps) {
    std::printf("%-50s %8.1f frames/s  (%.2f ms/frame)\n", what.c_str(), fps, 1e3 / fps);
  };
  Image image;
  // What the tools do: every frame of a window into the backend's own image.
  line("drawing (scene + tessellation + pixels)", bestFps(frames, [&](int k) {
         (void)backend->drawFrame(buildFrameScene(inputs[k], field, options));
       }));
  line("drawing, the backdrop redrawn each frame", bestFps(frames, [&](int k) {
         backend->draw(buildFrameScene(swapping[k], field, options), image);
       }));
  for (int level : {1, 3, 6}) {
    const double both = bestFps(frames, [&](int k) {
      writePng(backend->drawFrame(buildFrameScene(inputs[k], field, options)), png,
               PngOptions{level});
    });
    char label[64];
    std::snprintf(label, sizeof label, "drawing + PNG (stb_image_write, zlib %d%s)", level,
                  level == PngOptions{}.compression ? ", default" : "");
    std::printf("%-50s %8.1f frames/s  (%.2f ms/frame, %.0f KiB/frame)\n", label, both, 1e3 / both,
                static_cast<double>(std::filesystem::file_size(png)) / 1024);
  }
  image = backend->drawFrame(buildFrameScene(inputs[0], field, options));
  line("PNG encoding alone (default)", bestFps(frames, [&](int) { (void)encodePng(image); }));
  std::filesystem::remove(png);
  return 0;
}
