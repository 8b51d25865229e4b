#include <algorithm>
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "vsss/render/tessellate.h"
#include "vsss/sim/field.h"

using namespace vsss::render;

namespace {

double area(const std::vector<std::array<Vec2, 3>>& triangles) {
  double sum = 0.0;
  for (const auto& t : triangles) sum += std::abs(cross(t[1] - t[0], t[2] - t[0])) / 2;
  return sum;
}

double polygonArea(const std::vector<Vec2>& p) {
  double twice = 0.0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) twice += cross(p[j], p[i]);
  return std::abs(twice) / 2;
}

// Area covered by the triangles of a draw list, px^2 (no overlap assumed).
double listArea(const DrawList& list) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 2 < list.triangles.size(); i += 3) {
    const auto& a = list.triangles[i];
    const auto& b = list.triangles[i + 1];
    const auto& c = list.triangles[i + 2];
    sum += std::abs(cross(Vec2{b.x - a.x, b.y - a.y}, Vec2{c.x - a.x, c.y - a.y})) / 2;
  }
  return sum;
}

Scene pixelScene(Shape shape) {
  Scene s;
  s.width = 100;
  s.height = 100;
  s.add(std::move(shape), Space::Pixel);
  return s;
}

}  // namespace

TEST_CASE("triangulating the concave field boundary covers exactly its area, either winding") {
  std::vector<Vec2> boundary = vsss::sim::FieldModel{}.boundary();
  const double expected = polygonArea(boundary);
  CHECK(area(triangulate(boundary)) == Approx(expected));
  std::reverse(boundary.begin(), boundary.end());
  CHECK(area(triangulate(boundary)) == Approx(expected));
  CHECK(triangulate(boundary).size() == boundary.size() - 2);
}

TEST_CASE("repeated and collinear points do not change the triangulated area") {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}};
  CHECK(area(triangulate(square)) == Approx(4.0));
}

TEST_CASE("degenerate and self-intersecting polygons give few or no triangles, and return") {
  CHECK(triangulate({}).empty());
  CHECK(triangulate({{0, 0}, {1, 1}}).empty());
  CHECK(triangulate({{0, 0}, {1, 1}, {2, 2}}).empty());  // no area
  const std::vector<Vec2> bowtie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  CHECK(triangulate(bowtie).size() <= 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(triangulate({{0, 0}, {1, 0}, {nan, 1}}).empty());
}

TEST_CASE("a solid stroke becomes one quad per segment with square caps when opaque") {
  const DrawList opaque = tessellate(pixelScene(Stroke{{{10, 10}, {50, 10}}, {255, 0, 0}, 2.0}));
  CHECK(opaque.triangles.size() == 6);
  CHECK(listArea(opaque) == Approx(42.0 * 2.0));  // 40 px long + 1 px cap at each end
  const DrawList faint =
      tessellate(pixelScene(Stroke{{{10, 10}, {50, 10}}, {255, 0, 0, 100}, 2.0}));
  CHECK(listArea(faint) == Approx(40.0 * 2.0));  // butt ends: no overlap to darken
}

TEST_CASE("a dashed stroke inks only its dashes") {
  // 100 px with 10 px dashes and 10 px gaps: 5 dashes, 50 px of ink.
  Stroke s{{{0, 50}, {100, 50}}, {0, 0, 0, 128}, 2.0, false, 10.0, 10.0};
  CHECK(listArea(tessellate(pixelScene(s))) == Approx(50.0 * 2.0));
  s.dash = 1e-9;  // absurd pattern: drawn solid instead of a billion dashes
  CHECK(listArea(tessellate(pixelScene(s))) == Approx(100.0 * 2.0));
}

TEST_CASE("a disc and a ring cover about their geometric area") {
  const double disc = listArea(tessellate(pixelScene(Circle{{50, 50}, 20.0, {}})));
  CHECK(disc == Approx(std::acos(-1.0) * 400.0).epsilon(0.01));
  const double ring = listArea(tessellate(pixelScene(Circle{{50, 50}, 20.0, {}, 2.0})));
  CHECK(ring == Approx(2.0 * std::acos(-1.0) * 20.0 * 2.0).epsilon(0.01));
}

TEST_CASE("world items go through the view and pixel items do not") {
  Scene s;
  s.width = s.height = 100;
  s.view = View::fit({-1, -1, 1, 1}, {0, 0, 100, 100});
  s.add(Fill{{{0, 0}, {1, 0}, {1, 1}}, {}}, Space::World);
  s.add(Fill{{{0, 0}, {1, 0}, {1, 1}}, {}}, Space::Pixel);
  const DrawList list = tessellate(s);
  REQUIRE(list.triangles.size() == 6);
  CHECK(list.triangles[1].x == Approx(100.0f));  // world (1, 0) -> px (100, 50)
  CHECK(list.triangles[1].y == Approx(50.0f));
  CHECK(list.triangles[4].x == Approx(1.0f));
}

TEST_CASE("items with non-finite or absurd coordinates are skipped, the rest is kept") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Scene s;
  s.width = s.height = 100;
  s.add(Circle{{nan, 0}, 1.0, {}}, Space::Pixel);
  s.add(Circle{{0, 0}, inf, {}}, Space::Pixel);
  s.add(Stroke{{{0, 0}, {1e300, 0}}, {}, 1.0}, Space::Pixel);
  s.add(Stroke{{{0, 0}, {10, 0}}, {}, nan}, Space::Pixel);
  s.add(Text{{inf, 0}, "x", {}}, Space::Pixel);
  s.add(Fill{{{0, 0}, {10, 0}, {0, 10}}, {}}, Space::Pixel);
  CHECK(tessellate(s).triangles.size() == 3);
}

TEST_CASE("the draw list carries the scene's size and background") {
  Scene s;
  s.width = 320;
  s.height = 200;
  s.background = {1, 2, 3, 255};
  const DrawList list = tessellate(s);
  CHECK(list.width == 320);
  CHECK(list.height == 200);
  CHECK(list.background == Rgba{1, 2, 3, 255});
  CHECK(list.triangles.empty());
}

TEST_CASE("world items are cut to the scene's world clip, pixel items are not") {
  Scene s;
  s.width = s.height = 100;
  s.view = View::stretch({0, 0, 100, 100}, {0, 0, 100, 100});  // world = px, y flipped
  s.world_clip = Rect{20, 30, 70, 80};
  // A world square over px (10..60, 10..60): 40 x 30 px of it lies inside the clip.
  s.add(Fill{{{10, 40}, {60, 40}, {60, 90}, {10, 90}}, {9, 9, 9, 255}}, Space::World);
  const DrawList cut = tessellate(s);
  CHECK(listArea(cut) == Approx(40.0 * 30.0));
  for (const Vertex& v : cut.triangles) {
    CHECK(v.x >= 20.0f - 1e-4f);
    CHECK(v.x <= 70.0f + 1e-4f);
    CHECK(v.y >= 30.0f - 1e-4f);
    CHECK(v.y <= 80.0f + 1e-4f);
  }
  s.add(Text{{5, 5}, "label", {}}, Space::World);  // world text outside the clip: all cut away
  CHECK(tessellate(s).triangles.size() == cut.triangles.size());
  s.items.clear();
  s.add(Fill{{{10, 10}, {60, 10}, {60, 60}, {10, 60}}, {}}, Space::Pixel);
  CHECK(listArea(tessellate(s)) == Approx(50.0 * 50.0));
}

TEST_CASE("a range of items tessellates only those items") {
  Scene s;
  s.width = s.height = 100;
  for (int i = 0; i < 3; ++i) {
    const double x = 10.0 * i;
    s.add(Fill{{{x, 0}, {x + 5, 0}, {x, 5}}, {}}, Space::Pixel);
  }
  DrawList list;
  tessellate(s, list, 1, 2);
  REQUIRE(list.triangles.size() == 3);
  CHECK(list.triangles[0].x == Approx(10.0f));
  tessellate(s, list, 2);
  REQUIRE(list.triangles.size() == 3);
  CHECK(list.triangles[0].x == Approx(20.0f));
}
