#pragma once
// Turns a Scene into coloured triangles in pixel coordinates: the only thing a backend has to
// draw. Shared by every backend (OSMesa today, EGL later), so they all produce the same geometry.
#include <array>
#include <cstdint>
#include <vector>

#include "vsss/render/scene.h"

namespace vsss::render {

struct Vertex {
  float x = 0.0f;  // px from the left edge
  float y = 0.0f;  // px from the top edge
  Rgba colour;
};
static_assert(sizeof(Vertex) == 12, "backends upload Vertex arrays as they are");

struct DrawList {
  int width = 0;   // px
  int height = 0;  // px
  Rgba background;
  std::vector<Vertex> triangles;  // three vertices per triangle, in painter's order
};

// Tessellates every item; items with non-finite or absurdly large coordinates are skipped.
// World-space items are cut to the scene's world_clip when it has one.
DrawList tessellate(const Scene& scene);
// Items [first, last) into `list`, keeping its memory (backends call this once per frame: the
// backdrop, when they draw it, and the rest).
void tessellate(const Scene& scene, DrawList& list, std::size_t first = 0,
                std::size_t last = static_cast<std::size_t>(-1));

// Splits a simple polygon (either winding, repeated and collinear points allowed) into
// triangles by ear clipping. A self-intersecting polygon still yields triangles (a fan for the
// part that cannot be clipped), never an endless loop.
std::vector<std::array<Vec2, 3>> triangulate(const std::vector<Vec2>& polygon);

}  // namespace vsss::render
