#pragma once
// An RGBA picture in memory and its PNG files: written by our own encoder over zlib (still and
// animated PNG), read through stb_image from libstb.
#include <cstdint>
#include <cstdio>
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

// The PNG row filter: what each byte is stored as before deflate. Frames are large flat areas,
// so Up (the byte above) turns most rows into zeros; Adaptive tries None, Sub, Up and Paeth per
// row and keeps the smallest sum, a little smaller for a lot more time (bench_render).
enum class PngFilter : std::uint8_t { None, Sub, Up, Adaptive };

// How a PNG is encoded. Level 1 with the Up filter is what frames use: bench_render measured it
// several times faster than stb_image_write's level 5 at a similar size (docs/RENDER.md).
struct PngOptions {
  int compression = 1;  // zlib level, 0 (stored) .. 9; outside values are clamped
  PngFilter filter = PngFilter::Up;
};

// Writes `image` as an 8-bit PNG: RGB when every pixel is opaque, RGBA otherwise. Throws
// std::runtime_error naming the file when it cannot be written. Thread-safe.
void writePng(const Image& image, const std::string& path, const PngOptions& options = {});

// The bytes of that PNG file, for callers that store or send it themselves.
std::vector<std::uint8_t> encodePng(const Image& image, const PngOptions& options = {});

// An animated PNG (APNG), written a frame at a time so a long window never sits in memory.
// Frames are stored as RGB (alpha is dropped) and must all have the first frame's size; viewers
// without APNG support show the first frame. Browsers play it in a loop.
class ApngWriter {
 public:
  // Opens `path`; throws std::runtime_error naming it when it cannot be created, and
  // std::invalid_argument for frame_seconds outside (0, 60] s.
  ApngWriter(const std::string& path, double frame_seconds, const PngOptions& options = {});
  ~ApngWriter();  // closes the file (finish() first, or it is left incomplete)
  ApngWriter(const ApngWriter&) = delete;
  ApngWriter& operator=(const ApngWriter&) = delete;

  // Appends a frame. Throws std::invalid_argument for an empty frame or a size other than the
  // first frame's, std::runtime_error on a write error.
  void add(const Image& frame);
  // Writes the frame count and the end; throws std::runtime_error without frames or on error.
  void finish();
  int frames() const { return frames_; }

 private:
  void chunk(const char* type, const std::vector<std::uint8_t>& data);

  std::string path_;
  std::FILE* file_ = nullptr;
  PngOptions options_;
  std::uint16_t delay_num_ = 1;  // frame time = delay_num_ / delay_den_ s
  std::uint16_t delay_den_ = 20;
  int width_ = 0, height_ = 0;
  int frames_ = 0;
  std::uint32_t sequence_ = 0;  // fcTL and fdAT chunks are numbered
  long actl_offset_ = 0;        // where the frame count is patched in
};

// Reads any PNG as RGBA (an animated one gives its first frame). Throws std::invalid_argument
// naming the file and stb's reason.
Image readPng(const std::string& path);

// Area-averaged resize (each output pixel is the mean of the input pixels it covers): what a
// thumbnail needs. Sizes below 1 px become 1 px.
Image resize(const Image& image, int width, int height);

// Copies `src` into `dst` with its top-left at (x, y); whatever falls outside `dst` is cut off.
void blit(const Image& src, Image& dst, int x, int y);

}  // namespace vsss::render
