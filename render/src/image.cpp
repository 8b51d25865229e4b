#include "vsss/render/image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

// libstb carries the implementation; this is a declaration only.
#include <stb/stb_image.h>

namespace vsss::render {

namespace {

std::size_t offset(const Image& image, int x, int y) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
          static_cast<std::size_t>(x)) *
         4;
}

}  // namespace

Image::Image(int w, int h, Rgba fill) : width(std::max(0, w)), height(std::max(0, h)) {
  rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  fillPixels(rgba.data(), rgba.size() / 4, fill);
}

void fillPixels(std::uint8_t* rgba, std::size_t n, Rgba colour) {
  if (n == 0) return;
  const std::uint8_t pixel[4] = {colour.r, colour.g, colour.b, colour.a};
  std::memcpy(rgba, pixel, 4);
  for (std::size_t done = 1; done < n;) {  // doubling copies of what is already written
    const std::size_t more = std::min(done, n - done);
    std::memcpy(rgba + 4 * done, rgba, 4 * more);
    done += more;
  }
}

Rgba Image::at(int x, int y) const {
  const std::size_t i = offset(*this, x, y);
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void Image::set(int x, int y, Rgba c) {
  const std::size_t i = offset(*this, x, y);
  rgba[i] = c.r;
  rgba[i + 1] = c.g;
  rgba[i + 2] = c.b;
  rgba[i + 3] = c.a;
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (data == nullptr) {
    const char* why = stbi_failure_reason();
    throw std::invalid_argument("cannot read image '" + path +
                                "': " + (why != nullptr ? why : "unknown error"));
  }
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return image;
}

Image resize(const Image& image, int width, int height) {
  Image out(std::max(1, width), std::max(1, height));
  if (image.width < 1 || image.height < 1) return out;
  // Source span [lo, hi) covered by destination pixel i of n, at least one pixel wide.
  auto span = [](int i, int n, int src) {
    const auto s = static_cast<std::int64_t>(src);
    int lo = static_cast<int>(i * s / n);
    int hi = static_cast<int>((i + 1) * s / n);
    lo = std::min(lo, src - 1);
    return std::pair{lo, std::max(hi, lo + 1)};
  };
  for (int y = 0; y < out.height; ++y) {
    const auto [y0, y1] = span(y, out.height, image.height);
    for (int x = 0; x < out.width; ++x) {
      const auto [x0, x1] = span(x, out.width, image.width);
      std::uint64_t sum[4] = {0, 0, 0, 0};
      for (int sy = y0; sy < y1; ++sy) {
        for (int sx = x0; sx < x1; ++sx) {
          const std::size_t i = offset(image, sx, sy);
          for (int c = 0; c < 4; ++c) sum[c] += image.rgba[i + static_cast<std::size_t>(c)];
        }
      }
      const auto n = static_cast<std::uint64_t>(y1 - y0) * static_cast<std::uint64_t>(x1 - x0);
      // Integer rounding keeps thumbnails bit-identical everywhere.
      auto mean = [&](int c) { return static_cast<std::uint8_t>((sum[c] + n / 2) / n); };
      out.set(x, y, {mean(0), mean(1), mean(2), mean(3)});
    }
  }
  return out;
}

void blit(const Image& src, Image& dst, int x, int y) {
  // 64-bit so far-off positions cannot overflow.
  const auto clampTo = [](std::int64_t v, int hi) {
    return static_cast<int>(std::clamp<std::int64_t>(v, 0, hi));
  };
  const int x0 = clampTo(x, dst.width), x1 = clampTo(std::int64_t{x} + src.width, dst.width);
  const int y0 = clampTo(y, dst.height), y1 = clampTo(std::int64_t{y} + src.height, dst.height);
  if (x0 >= x1) return;
  for (int row = y0; row < y1; ++row) {
    const auto from = src.rgba.begin() + static_cast<std::ptrdiff_t>(offset(src, x0 - x, row - y));
    std::copy(from, from + (x1 - x0) * 4,
              dst.rgba.begin() + static_cast<std::ptrdiff_t>(offset(dst, x0, row)));
  }
}

}  // namespace vsss::render
