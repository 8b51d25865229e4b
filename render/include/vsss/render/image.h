#pragma once
// An RGBA picture in memory and its PNG files: written by stb_image_write (deflate by zlib),
// read by stb_image.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsss/render/scene.h"

namespace vsss::render {

struct Image {
  int width = 0;                   // px
  int height = 0;                  // px
  std::vector<std::uint8_t> rgba;  // 4 bytes per pixel, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgba fill = {});
  // The pixel at column x, row y (0, 0 is the top-left); callers keep it inside the image.
  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
  bool operator==(const Image&) const = default;
};

// Sets n pixels from `rgba` (4 bytes each: r, g, b, a), e.g. an image's row span, to `colour`.
void fillPixels(std::uint8_t* rgba, std::size_t n, Rgba colour);

// How a PNG is compressed: the zlib level stb_image_write's deflate hook (STBIW_ZLIB_COMPRESS)
// asks zlib for. Level 1 is what frames use: a frame's big flat areas compress well at any
// level, and level 1 keeps drawing + writing above 60 frames/s (bench_render).
struct PngOptions {
  int compression = 1;  // zlib level, 0 (stored) .. 9; outside values are clamped
};

// Writes `image` as an 8-bit PNG through stb_image_write: RGB when every pixel is opaque, RGBA
// otherwise. Throws std::runtime_error naming the file when it cannot be written. Thread-safe.
void writePng(const Image& image, const std::string& path, const PngOptions& options = {});

// The bytes of that PNG file, for callers that store or send it themselves.
std::vector<std::uint8_t> encodePng(const Image& image, const PngOptions& options = {});

// Reads any PNG as RGBA (an animated one gives its first frame). Throws std::invalid_argument
// naming the file and stb's reason.
Image readPng(const std::string& path);

// Area-averaged resize (each output pixel is the mean of the input pixels it covers): what a
// thumbnail needs. Sizes below 1 px become 1 px.
Image resize(const Image& image, int width, int height);

// Copies `src` into `dst` with its top-left at (x, y); whatever falls outside `dst` is cut off.
void blit(const Image& src, Image& dst, int x, int y);

}  // namespace vsss::render
