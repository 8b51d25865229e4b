#pragma once
// An abstract 2D picture: shapes, colours and text placed in world coordinates (field metres, or a
// plot's data units) or in pixels, plus the view that maps one onto the other. No GL here: a
// Backend (backend.h) draws a Scene, and tests can inspect one without drawing it.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "vsss/sim/geometry.h"

namespace vsss::render {

using sim::Vec2;

struct Rgba {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;  // 255 opaque, 0 invisible
  bool operator==(const Rgba&) const = default;
};

constexpr Rgba withAlpha(Rgba c, std::uint8_t a) {
  c.a = a;
  return c;
}

// An axis-aligned box from (x0, y0) to (x1, y1), x0 <= x1 and y0 <= y1.
struct Rect {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  bool operator==(const Rect&) const = default;
};

// World to pixel: px = origin_x + scale_x * x, py = origin_y - scale_y * y. World y points up,
// pixel y points down; pixel (0, 0) is the top-left corner of the image and pixel (i, j) covers
// [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5).
struct View {
  double origin_x = 0.0;  // px, where world x = 0 lands
  double origin_y = 0.0;  // px, where world y = 0 lands
  double scale_x = 1.0;   // px per world unit, > 0
  double scale_y = 1.0;   // px per world unit, > 0

  Vec2 toPixel(Vec2 w) const { return {origin_x + scale_x * w.x, origin_y - scale_y * w.y}; }
  Vec2 toWorld(Vec2 px) const { return {(px.x - origin_x) / scale_x, (origin_y - px.y) / scale_y}; }

  // The largest view with one scale for x and y that shows all of `world` inside `pixels`,
  // centred there. Degenerate boxes give scale 1.
  static View fit(const Rect& world, const Rect& pixels);
  // Maps `world` exactly onto `pixels`, with independent x and y scales (plots).
  static View stretch(const Rect& world, const Rect& pixels);
  bool operator==(const View&) const = default;
};

// Coordinates of an item: through the scene's view, or directly in pixels (headers, captions).
enum class Space : std::uint8_t { World, Pixel };

// A filled simple polygon (concave allowed, either winding).
struct Fill {
  std::vector<Vec2> points;
  Rgba colour;
  bool operator==(const Fill&) const = default;
};

// A line through `points`; `width`, `dash` and `gap` are in px whatever the space.
struct Stroke {
  std::vector<Vec2> points;
  Rgba colour;
  double width = 1.0;  // px, > 0
  bool closed = false;
  double dash = 0.0;  // px of ink per dash; 0 draws a solid line
  double gap = 0.0;   // px between dashes
  bool operator==(const Stroke&) const = default;
};

// A disc, or a ring when `width` > 0. The radius is in the item's units, the ring width in px.
struct Circle {
  Vec2 centre;
  double radius = 0.0;
  Rgba colour;
  double width = 0.0;  // px; 0 fills the disc
  bool operator==(const Circle&) const = default;
};

enum class Align : std::uint8_t { Start, Centre, End };

// Text in the built-in font (stb_easy_font): printable ASCII, '\n' starts a new line, other
// characters show as '?'. The anchor is placed through the view; the glyphs are always in px.
struct Text {
  Vec2 anchor;
  std::string text;
  Rgba colour;
  double height = 14.0;             // px, of a capital letter; multiples of 7 stay crisp
  Align horizontal = Align::Start;  // Start: the anchor is the left edge
  Align vertical = Align::Start;    // Start: the anchor is the top of the capitals
  std::optional<Rgba> box;          // a backdrop behind the text, for readability
  bool operator==(const Text&) const = default;
};

using Shape = std::variant<Fill, Stroke, Circle, Text>;

struct Item {
  Shape shape;
  Space space = Space::World;
  std::string tag;  // what it depicts, e.g. "ball" or "robot blue 2"; for tests and tools
  bool operator==(const Item&) const = default;
};

struct Scene {
  int width = 0;   // px
  int height = 0;  // px
  Rgba background;
  View view;
  std::vector<Item> items;  // painter's order: later items cover earlier ones
  // Items [0, backdrop) are the part of the picture that consecutive frames share (a frame's
  // field, bands and legend). A backend may keep their pixels from an earlier draw whose size,
  // background, view, clip and backdrop items were the same: the picture is identical.
  std::size_t backdrop = 0;
  // px: World-space items are cut to this box (a frame's field view between its bands).
  std::optional<Rect> world_clip;

  void add(Shape shape, Space space, std::string tag = {}) {
    items.push_back({std::move(shape), space, std::move(tag)});
  }
  // The first item whose tag equals `tag`, or nullptr.
  const Item* find(std::string_view tag) const;
  // Every item whose tag starts with `prefix`.
  std::vector<const Item*> findAll(std::string_view prefix) const;
};

}  // namespace vsss::render
