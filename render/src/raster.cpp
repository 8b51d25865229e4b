#include "raster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace vsss::render::detail {

namespace {

using std::int64_t;

constexpr int kSubpixelBits = 8;  // vertices snap to 1/256 px, as llvmpipe's do
constexpr int64_t kOne = int64_t{1} << kSubpixelBits;
constexpr int64_t kHalf = kOne / 2;
constexpr float kMaxCoordinate = 2097152.0f;  // 2^21 px: every product below fits in 62 bits

struct Point {
  int64_t x, y;  // 1/256 px
};

bool snap(const Vertex& v, Point& p) {
  if (!(std::abs(v.x) <= kMaxCoordinate) || !(std::abs(v.y) <= kMaxCoordinate)) return false;
  // To the nearest 1/256 px, halves away from zero (exact: a float times 256 fits a double).
  auto fixed = [](float c) {
    const double s = static_cast<double>(c) * kOne;
    return static_cast<int64_t>(s < 0 ? s - 0.5 : s + 0.5);
  };
  p = {fixed(v.x), fixed(v.y)};
  return true;
}

int64_t floorDiv(int64_t a, int64_t b) {  // b > 0
  const int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

// One edge of a triangle whose doubled signed area (below) is positive, walked down its rows.
// At the centre of column i on the current row the edge function is E(i) = a * i + b (the
// doubled area of the edge and the centre); the centre is inside the edge when E > 0, or E = 0
// on a left edge (going up the picture) or a top edge (horizontal, going right): the tie rule
// that gives a pixel centre on an edge shared by two triangles to exactly one of them.
struct Edge {
  int64_t a = 0;       // E per column: -dy * 256 (dx, dy in 1/256 px)
  int64_t b = 0;       // E at column 0 of the current row, less 1 unless the tie is inside
  int64_t step = 0;    // E per row: dx * 256
  int64_t column = 0;  // a > 0: the first column inside; a < 0: the last one
  int64_t value = 0;   // a * column + b, in [0, |a|) when a != 0
  // Per row the column moves by `shift` and the value by `remainder`; when the value then
  // reaches |a|, one column more (by `towards`) is inside.
  int64_t shift = 0;
  int64_t remainder = 0;
  int64_t magnitude = std::numeric_limits<int64_t>::max();  // |a|; never reached when a = 0
  int64_t towards = 0;

  Edge(Point from, Point to, int64_t row) {
    const int64_t dx = to.x - from.x, dy = to.y - from.y;
    const bool inclusive = dy < 0 || (dy == 0 && dx > 0);
    a = -dy * kOne;
    step = dx * kOne;
    b = (row * kOne + kHalf - from.y) * dx - (kHalf - from.x) * dy - (inclusive ? 0 : 1);
    if (a == 0) return;
    magnitude = a > 0 ? a : -a;
    column = a > 0 ? -floorDiv(b, magnitude) : floorDiv(b, magnitude);  // ceil(-b/a), floor(b/-a)
    value = a * column + b;
    // step = q * |a| + remainder, 0 <= remainder < |a|: the column moves by -q (a > 0) or q.
    const int64_t q = floorDiv(step, magnitude);
    remainder = step - q * magnitude;
    shift = a > 0 ? -q : q;
    towards = a > 0 ? -1 : 1;
  }
  void nextRow() {
    b += step;
    column += shift;
    value += remainder;
    if (value >= magnitude) {
      column += towards;
      value -= magnitude;
    }
  }
  // Narrows the columns [lo, hi] to those inside this edge on the current row.
  void clip(int64_t& lo, int64_t& hi) const {
    if (a > 0) {
      lo = std::max(lo, column);
    } else if (a < 0) {
      hi = std::min(hi, column);
    } else if (b < 0) {
      hi = lo - 1;
    }
  }
};

// x * y / 255 rounded to nearest, exactly, for x, y in 0..255.
int mul255(int x, int y) {
  const int t = x * y + 128;
  return (t + (t >> 8)) >> 8;
}

// A triangle's colour, ready to write: opaque colours replace pixels, translucent ones blend
// "over" them: channel = c * a / 255 + channel * (255 - a) / 255 (alpha: a + alpha * (255 - a)
// / 255), each product rounded to nearest as llvmpipe rounds its 8-bit products.
struct Paint {
  explicit Paint(Rgba c) : colour(c), keep(255u - c.a) {
    const int a = c.a;  // mul255(x, 255) is x: an opaque colour's bytes are its own
    const std::uint8_t bytes[4] = {static_cast<std::uint8_t>(mul255(c.r, a)),
                                   static_cast<std::uint8_t>(mul255(c.g, a)),
                                   static_cast<std::uint8_t>(mul255(c.b, a)), c.a};
    std::memcpy(&word, bytes, 4);  // in the pixels' own byte order, whatever the machine's
  }
  Rgba colour;
  std::uint32_t keep;  // 255 - alpha
  std::uint32_t word;  // the colour's bytes, premultiplied by its alpha when translucent
};

// n pixels from p painted with `paint`. Blending takes each byte into a 16-bit lane: a product
// and its rounding stay below 2^16, and a channel's two rounded terms add up to at most 255.
void fillSpan(std::uint8_t* p, std::size_t n, const Paint& paint) {
  if (paint.colour.a == 255) {
    if (n > 8) {
      fillPixels(p, n, paint.colour);
    } else {  // most spans of text and thin lines: a few pixels, not worth a call
      for (std::size_t i = 0; i < n; ++i) std::memcpy(p + 4 * i, &paint.word, 4);
    }
    return;
  }
  // Four pixels at a time in sixteen 16-bit lanes (GCC and Clang vector types; SIMD where the
  // target has it, plain code where not); a last 1-3 pixels go through a padded copy.
  using Bytes = std::uint8_t __attribute__((vector_size(16)));
  using Lanes = std::uint16_t __attribute__((vector_size(32)));
  std::uint8_t pattern[16];
  for (int k = 0; k < 16; k += 4) std::memcpy(pattern + k, &paint.word, 4);
  Bytes source_bytes;
  std::memcpy(&source_bytes, pattern, 16);
  const Lanes source = __builtin_convertvector(source_bytes, Lanes);
  const auto keep = static_cast<std::uint16_t>(paint.keep);
  auto blend = [&](Bytes bytes) {
    Lanes t = __builtin_convertvector(bytes, Lanes) * keep + 128;
    t = ((t + (t >> 8)) >> 8) + source;
    return __builtin_convertvector(t, Bytes);
  };
  for (; n >= 4; n -= 4, p += 16) {
    Bytes bytes;
    std::memcpy(&bytes, p, 16);
    bytes = blend(bytes);
    std::memcpy(p, &bytes, 16);
  }
  if (n > 0) {
    Bytes bytes{};
    std::memcpy(&bytes, p, 4 * n);
    bytes = blend(bytes);
    std::memcpy(p, &bytes, 4 * n);
  }
}

std::uint8_t* pixel(Image& image, int64_t column, int64_t row) {
  return image.rgba.data() +
         (static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
          static_cast<std::size_t>(column)) *
             4;
}

// The first column (or row) whose centre is at or after fixed-point coordinate c.
int64_t firstCentreFrom(int64_t c) {
  return -floorDiv(kHalf - c, kOne);
}

void drawTriangle(const Vertex* v, Image& image, TileMask* touched) {
  if (v[2].colour.a == 0) return;
  Point p[3];
  for (int k = 0; k < 3; ++k) {
    if (!snap(v[k], p[k])) return;
  }
  // Twice the signed area (positive: clockwise on the picture, whose y points down).
  const int64_t area =
      (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
  if (area == 0) return;
  if (area < 0) std::swap(p[1], p[2]);
  const auto [ymin, ymax] = std::minmax({p[0].y, p[1].y, p[2].y});
  const auto [xmin, xmax] = std::minmax({p[0].x, p[1].x, p[2].x});
  // Rows and columns whose centres lie in the bounding box, cut to the image.
  const int64_t row0 = std::max<int64_t>(0, firstCentreFrom(ymin));
  const int64_t row1 = std::min<int64_t>(image.height - 1, floorDiv(ymax - kHalf, kOne));
  const int64_t col0 = std::max<int64_t>(0, firstCentreFrom(xmin));
  const int64_t col1 = std::min<int64_t>(image.width - 1, floorDiv(xmax - kHalf, kOne));
  if (row0 > row1 || col0 > col1) return;
  if (touched != nullptr) touched->mark(col0, row0, col1, row1);
  Edge edges[3] = {{p[0], p[1], row0}, {p[1], p[2], row0}, {p[2], p[0], row0}};
  const Paint paint(v[2].colour);
  for (int64_t j = row0; j <= row1; ++j) {
    int64_t lo = col0, hi = col1;
    for (Edge& e : edges) e.clip(lo, hi);
    if (lo <= hi) fillSpan(pixel(image, lo, j), static_cast<std::size_t>(hi - lo + 1), paint);
    for (Edge& e : edges) e.nextRow();
  }
}

// Draws the triangle pair (a, b, c), (a, c, d) as one rectangle when it is an axis-aligned one of
// one colour, as the tessellator emits rectangles and text glyphs, and says whether it did. The
// pixels are those the two triangles cover: centres in [left, right) x [top, bottom).
bool drawRectangle(const Vertex* v, Image& image, TileMask* touched) {
  auto same = [](const Vertex& p, const Vertex& q) { return p.x == q.x && p.y == q.y; };
  const Vertex &a = v[0], &b = v[1], &c = v[2], &d = v[5];
  if (!same(v[3], a) || !same(v[4], c) || !(v[2].colour == v[5].colour)) return false;
  const bool upright = a.x == b.x && b.y == c.y && c.x == d.x && d.y == a.y;
  const bool lying = a.y == b.y && b.x == c.x && c.y == d.y && d.x == a.x;
  if (!upright && !lying) return false;
  Point p, q;
  if (!snap(a, p) || !snap(c, q)) return false;
  if (p.x == q.x || p.y == q.y || c.colour.a == 0) return true;  // nothing to draw
  const int64_t col0 = std::max<int64_t>(0, firstCentreFrom(std::min(p.x, q.x)));
  const int64_t col1 = std::min<int64_t>(image.width, firstCentreFrom(std::max(p.x, q.x)));
  const int64_t row0 = std::max<int64_t>(0, firstCentreFrom(std::min(p.y, q.y)));
  const int64_t row1 = std::min<int64_t>(image.height, firstCentreFrom(std::max(p.y, q.y)));
  if (row0 >= row1 || col0 >= col1) return true;
  if (touched != nullptr) touched->mark(col0, row0, col1 - 1, row1 - 1);
  const Paint paint(c.colour);
  for (int64_t j = row0; j < row1; ++j) {
    fillSpan(pixel(image, col0, j), static_cast<std::size_t>(col1 - col0), paint);
  }
  return true;
}

}  // namespace

void drawTriangles(const std::vector<Vertex>& triangles, Image& image, TileMask* touched) {
  const std::size_t n = triangles.size() - triangles.size() % 3;
  for (std::size_t i = 0; i < n;) {
    if (i + 6 <= n && drawRectangle(&triangles[i], image, touched)) {
      i += 6;
    } else {
      drawTriangle(&triangles[i], image, touched);
      i += 3;
    }
  }
}

void TileMask::reset(int width, int height) {
  width_ = width;
  height_ = height;
  columns_ = (width + kTile - 1) / kTile;
  rows_ = (height + kTile - 1) / kTile;
  marked_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0);
}

void TileMask::mark(int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
  for (int64_t ty = y0 / kTile; ty <= y1 / kTile; ++ty) {
    const auto row = static_cast<std::size_t>(ty) * static_cast<std::size_t>(columns_);
    for (int64_t tx = x0 / kTile; tx <= x1 / kTile; ++tx) {
      marked_[row + static_cast<std::size_t>(tx)] = 1;
    }
  }
}

void TileMask::copy(const Image& from, Image& to) const {
  const auto stride = static_cast<std::size_t>(width_) * 4;
  for (int ty = 0; ty < rows_; ++ty) {
    const std::uint8_t* marks = marked_.data() + static_cast<std::size_t>(ty) * columns_;
    for (int tx = 0; tx < columns_;) {
      if (!marks[tx]) {
        ++tx;
        continue;
      }
      const int first = tx;  // a run of marked tiles, copied row by row
      while (tx < columns_ && marks[tx]) ++tx;
      const auto x = static_cast<std::size_t>(first) * kTile * 4;
      const std::size_t bytes = std::min(stride, static_cast<std::size_t>(tx) * kTile * 4) - x;
      for (int y = ty * kTile; y < std::min(height_, (ty + 1) * kTile); ++y) {
        const std::size_t at = static_cast<std::size_t>(y) * stride + x;
        std::memcpy(to.rgba.data() + at, from.rgba.data() + at, bytes);
      }
    }
  }
}

}  // namespace vsss::render::detail
