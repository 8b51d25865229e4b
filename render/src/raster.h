#pragma once
// A scanline rasterizer for the tessellator's triangles: flat colour, alpha blended "over",
// integer arithmetic only after each vertex is snapped to 1/256 px. What the raster backend
// draws with (raster_backend.cpp); GL-free.
#include <cstdint>
#include <vector>

#include "vsss/render/image.h"
#include "vsss/render/tessellate.h"

namespace vsss::render::detail {

// Draws `triangles` (three vertices per triangle, in order) into `image`, as GL draws them with
// flat shading and blend function (SRC_ALPHA, ONE_MINUS_SRC_ALPHA; alpha ONE, ONE_MINUS_SRC_ALPHA):
// - a pixel is covered when its centre (i + 0.5, j + 0.5) is inside the triangle; a centre on an
//   edge shared by two triangles belongs to exactly one of them, so a mesh covers each pixel once;
// - the colour is the third vertex's (GL's provoking vertex); an opaque colour replaces the pixel,
//   a translucent one blends with 8-bit products rounded as llvmpipe rounds them.
// Triangles with a vertex that is not finite or lies beyond +-2^21 px are skipped (the tessellator
// never makes one).
class TileMask;
void drawTriangles(const std::vector<Vertex>& triangles, Image& image, TileMask* touched = nullptr);

// Which 16 x 16 px tiles of an image a drawing may have changed (each triangle marks the tiles
// under its bounding box), so they alone can be restored afterwards.
class TileMask {
 public:
  static constexpr int kTile = 16;  // px
  // No tile of a width x height image marked.
  void reset(int width, int height);
  // Marks the tiles under pixels [x0, x1] x [y0, y1], which lie inside the image.
  void mark(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1);
  // Copies the marked tiles' pixels from `from` into `to`, both of the mask's size.
  void copy(const Image& from, Image& to) const;

 private:
  int width_ = 0, height_ = 0;        // px
  int columns_ = 0, rows_ = 0;        // tiles
  std::vector<std::uint8_t> marked_;  // row-major, one per tile
};

}  // namespace vsss::render::detail
