// bench_render: frames per second of the off-screen renderer at 800x700 with every overlay on,
// for each step of drawing (scene building, tessellation, our raster backend and OSMesa/llvmpipe),
// with the frame's backdrop kept from the last frame (a window of frames) and redrawn, and for
// drawing plus PNG encoding (our encoder over zlib) at several zlib levels and row filters. The
// project's default (PngOptions{}) is zlib level 1 with the Up filter. Usage: bench_render [frames
// per measurement, default 200] [output PNG, default /tmp/...]
#include <algorithm>
#include <chrono>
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

using Clock = std::chrono::steady_clock;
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
    best = std::max(best, frames / std::chrono::duration<double>(Clock::now() - start).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  const std::string png =
      argc > 2 ? argv[2]
               : (std::filesystem::temp_directory_path() / "bench_render_frame.png").string();
  const auto backend = makeBackend();  // the raster backend, which the tools use
  const auto osmesa = makeOsmesaBackend();
  FrameOptions options;  // 800 x 700
  options.overlays = Overlays::all();
  const vsss::sim::FieldModel field;

  (void)osmesa->draw(buildFrameScene(busyFrame(0), field, options));  // warm up llvmpipe's JIT
  std::printf(
      "backends: %s; %s\nframe: %dx%d, all overlays; best of %d rounds of %d frames\n"
      "(the PNG lines after the backends': the raster backend)\n\n",
      backend->name().c_str(), osmesa->name().c_str(), options.width, options.height, kRounds,
      frames);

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
  Image image;
  for (Backend* b : {backend.get(), osmesa.get()}) {
    const std::string kind = b == backend.get() ? "raster" : "osmesa";
    auto line = [&](const std::string& what, double fps) {
      std::printf("%-50s %8.1f frames/s  (%.2f ms/frame)\n", (kind + ": " + what).c_str(), fps,
                  1e3 / fps);
    };
    // What the tools do: every frame of a window into the backend's own image.
    line("drawing (scene + tessellation + pixels)", bestFps(frames, [&](int k) {
           (void)b->drawFrame(buildFrameScene(inputs[k], field, options));
         }));
    line("drawing into the caller's reused image", bestFps(frames, [&](int k) {
           b->draw(buildFrameScene(inputs[k], field, options), image);
         }));
    line("drawing, the backdrop redrawn each frame", bestFps(frames, [&](int k) {
           b->draw(buildFrameScene(swapping[k], field, options), image);
         }));
    line("drawing into a new image each frame", bestFps(frames, [&](int k) {
           (void)b->draw(buildFrameScene(inputs[k], field, options));
         }));
    line("drawing + PNG (default: zlib 1, Up filter)", bestFps(frames, [&](int k) {
           writePng(b->drawFrame(buildFrameScene(inputs[k], field, options)), png);
         }));
  }
  auto filterName = [](PngFilter f) {
    switch (f) {
      case PngFilter::None:
        return "no filter";
      case PngFilter::Sub:
        return "Sub filter";
      case PngFilter::Up:
        return "Up filter";
      case PngFilter::Adaptive:
        return "adaptive filter";
    }
    return "?";
  };
  for (const PngOptions& png_options :
       {PngOptions{}, PngOptions{1, PngFilter::None}, PngOptions{1, PngFilter::Sub},
        PngOptions{3, PngFilter::Up}, PngOptions{6, PngFilter::Up},
        PngOptions{1, PngFilter::Adaptive}}) {
    const double both = bestFps(frames, [&](int k) {
      writePng(backend->drawFrame(buildFrameScene(inputs[k], field, options)), png, png_options);
    });
    char label[64];
    const bool is_default = png_options.compression == PngOptions{}.compression &&
                            png_options.filter == PngOptions{}.filter;
    std::snprintf(label, sizeof label, "drawing + PNG, zlib %d, %s%s", png_options.compression,
                  filterName(png_options.filter), is_default ? " (default)" : "");
    std::printf("%-50s %8.1f frames/s  (%.2f ms/frame, %.0f KiB/frame)\n", label, both, 1e3 / both,
                static_cast<double>(std::filesystem::file_size(png)) / 1024);
  }
  const double encode = bestFps(frames, [&](int) { (void)encodePng(image); });
  std::printf("%-50s %8.1f frames/s  (%.2f ms/frame)\n", "PNG encoding alone (default)", encode,
              1e3 / encode);
  std::filesystem::remove(png);
  return 0;
}
