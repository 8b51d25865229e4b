#pragma once
// A scanline rasterizer for the tessellator's triangles: flat colour, alpha blended "over",
// integer arithmetic only after each vertex is snapped to 1/256 px. What the raster backend
// draws with (raster_backend.cpp); GL-free.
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
void drawTriangles(const std::vector<Vertex>& triangles, Image& image);

}  // namespace vsss::render::detail
