// The raster backend's own rasterizer (render/src/raster.cpp): which pixels a triangle covers,
// how translucent colours blend, and that it draws what OSMesa draws.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "frame_fixtures.h"
#include "vsss/render/backend.h"
#include "vsss/render/frame.h"
#include "vsss/render/histogram.h"
#include "vsss/render/tessellate.h"

using namespace vsss::render;

namespace {

constexpr Rgba kBlack{0, 0, 0, 255};

Scene pixelScene(int w, int h, Rgba background = kBlack) {
  Scene s;
  s.width = w;
  s.height = h;
  s.background = background;
  return s;
}

std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Pixels whose bytes differ between two images of one size.
long differingPixels(const Image& a, const Image& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    n += !std::equal(a.rgba.begin() + static_cast<std::ptrdiff_t>(i),
                     a.rgba.begin() + static_cast<std::ptrdiff_t>(i + 4),
                     b.rgba.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return n;
}

int rounded(int x, int y) {  // x * y / 255 to nearest
  return static_cast<int>(std::lround(x * y / 255.0));
}

}  // namespace

TEST_CASE(
    "a rectangle covers the pixels whose centres lie inside it, left and top edges included") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> sixteenths(-64, 60 * 16);  // 1/16 px, a little off the image
  const auto backend = makeRasterBackend();
  for (int trial = 0; trial < 40; ++trial) {
    double x[2] = {sixteenths(rng) / 16.0, sixteenths(rng) / 16.0};
    double y[2] = {sixteenths(rng) / 16.0, sixteenths(rng) / 16.0};
    std::sort(x, x + 2);
    std::sort(y, y + 2);
    if (trial % 5 == 0) x[0] = std::floor(x[0]) + 0.5;  // an edge through a column of centres
    if (trial % 7 == 0) y[1] = std::floor(y[1]) + 0.5;  // and one through a row of centres
    INFO("x " << x[0] << ".." << x[1] << ", y " << y[0] << ".." << y[1]);
    Scene s = pixelScene(60, 60);
    s.add(Fill{rectangle(x[0], y[0], x[1], y[1]), {255, 0, 0}}, Space::Pixel);
    const Image image = backend->draw(s);
    long wrong = 0;
    for (int j = 0; j < 60; ++j) {
      for (int i = 0; i < 60; ++i) {
        const bool inside = x[0] <= i + 0.5 && i + 0.5 < x[1] && y[0] <= j + 0.5 && j + 0.5 < y[1];
        wrong += image.at(i, j) != (inside ? Rgba{255, 0, 0, 255} : kBlack);
      }
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("triangles that share edges and vertices blend every pixel once: no seams, no doubles") {
  // A concave polygon with vertices on pixel centres and corners (the tie cases), cut into
  // triangles by the tessellator, and a circle (a fan of thin triangles).
  Scene s = pixelScene(80, 80);
  const std::vector<Vec2> star = {{40.5, 2.5}, {48, 30}, {77.5, 30.5}, {52.5, 48}, {64, 77.5},
                                  {40.5, 58},  {16, 77}, {28.5, 48.5}, {3, 30},    {32.5, 30}};
  s.add(Fill{star, {255, 255, 255, 128}}, Space::Pixel);
  REQUIRE(tessellate(s).triangles.size() / 3 >= 8);
  Scene c = pixelScene(80, 80);
  c.add(Circle{{40.5, 40}, 30.25, {255, 255, 255, 128}}, Space::Pixel);
  REQUIRE(tessellate(c).triangles.size() / 3 >= 30);

  const auto backend = makeRasterBackend();
  for (const Scene* scene : {&s, &c}) {
    const Image image = backend->draw(*scene);
    long once = 0, other = 0;
    for (int j = 0; j < 80; ++j) {
      for (int i = 0; i < 80; ++i) {
        const Rgba p = image.at(i, j);
        if (p == Rgba{128, 128, 128, 255}) {
          ++once;
        } else if (p != kBlack) {
          ++other;  // blended twice (192) or a seam inside would show here or as black
        }
      }
    }
    CHECK(other == 0);
    CHECK(once > 1500);
  }
}

TEST_CASE("a translucent colour blends with each 8-bit product rounded to nearest") {
  const auto backend = makeRasterBackend();
  for (const Rgba below : {Rgba{10, 20, 30, 255}, Rgba{250, 128, 3, 255}, Rgba{90, 40, 200, 0}}) {
    for (const int alpha : {1, 64, 127, 128, 200, 254}) {
      const Rgba colour{200, 100, 255, static_cast<std::uint8_t>(alpha)};
      Scene s = pixelScene(8, 8, below);
      s.add(Fill{rectangle(0, 0, 8, 8), colour}, Space::Pixel);
      const Rgba p = backend->draw(s).at(3, 3);
      INFO("alpha " << alpha << " over " << int{below.r} << "," << int{below.g} << ","
                    << int{below.b} << "," << int{below.a});
      CHECK(p.r == rounded(colour.r, alpha) + rounded(below.r, 255 - alpha));
      CHECK(p.g == rounded(colour.g, alpha) + rounded(below.g, 255 - alpha));
      CHECK(p.b == rounded(colour.b, alpha) + rounded(below.b, 255 - alpha));
      CHECK(p.a == alpha + rounded(below.a, 255 - alpha));
    }
  }
}

TEST_CASE("the raster backend draws what OSMesa draws") {
  const auto raster = makeRasterBackend();
  const auto osmesa = makeOsmesaBackend();
  FrameOptions o;
  o.overlays = Overlays::all();
  o.legend = true;
  FrameInput in = test::sampleFrame();
  in.trails.ball = {{0.0, 0.0}, {0.1, 0.1}, {0.3, 0.2}, {0.35, 0.1}};
  in.snapshot.targets[0][2] = Vec2{0.4, -0.1};
  const std::vector<std::pair<const char*, Scene>> scenes = {
      {"a frame", buildFrameScene(in, {}, o)},
      {"the legend", buildLegendScene(640)},
      {"a histogram", buildHistogramScene({-3, -1, 0, 0, 1, 1, 1, 2, 4}, "goals", 800, 600)}};
  for (const auto& [what, scene] : scenes) {
    INFO(what);
    const Image a = raster->draw(scene), b = osmesa->draw(scene);
    REQUIRE(a.rgba.size() == b.rgba.size());
    // Equal on this machine's Mesa; a pixel centre exactly on an edge may go the other way
    // in another rasterizer, so allow 1 pixel in 10,000.
    CHECK(differingPixels(a, b) * 10'000 <= static_cast<long>(a.rgba.size() / 4));
  }

  // Random triangles of random colours, some translucent, vertices anywhere near the image.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-20, 220), y(-20, 170);
  std::uniform_int_distribution<int> byte(0, 255);
  Scene s = pixelScene(200, 150);
  for (int t = 0; t < 300; ++t) {
    std::vector<Vec2> corners;
    for (int k = 0; k < 3; ++k) corners.push_back({x(rng), y(rng)});
    const auto c = [&] { return static_cast<std::uint8_t>(byte(rng)); };
    s.add(Fill{corners, {c(), c(), c(), t % 2 ? std::uint8_t{255} : c()}}, Space::Pixel);
  }
  CHECK(differingPixels(raster->draw(s), osmesa->draw(s)) * 1'000 <= 200L * 150);
}

TEST_CASE("triangles far beyond the image are cut to it, and non-finite ones are skipped") {
  const auto backend = makeRasterBackend();
  Scene s = pixelScene(50, 40);
  s.add(Fill{{{-9e5, -9e5}, {9e5, -9e5}, {0, 9e5}}, {0, 255, 0}}, Space::Pixel);
  s.add(Fill{{{0, 0}, {std::nan(""), 10}, {20, 20}}, {255, 0, 0}}, Space::Pixel);
  s.add(Fill{{{0, 0}, {1e300, 10}, {20, 20}}, {255, 0, 0}}, Space::Pixel);
  const Image image = backend->draw(s);
  long green = 0;
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 50; ++i) green += image.at(i, j) == Rgba{0, 255, 0, 255};
  }
  CHECK(green == 50 * 40);
}
