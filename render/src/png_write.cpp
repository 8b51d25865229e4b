// PNG files through stb_image_write (Debian's libstb-dev), its deflate handed to zlib at the
// caller's level through stb's documented STBIW_ZLIB_COMPRESS hook: stb's own deflate is
// several times slower than zlib's level 1 for the same size (bench_render). The writer is
// compiled here with static linkage, so it cannot clash with the copy inside libstb.
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "vsss/render/image.h"

namespace {

thread_local int zlib_level = 1;  // the level of the PNG this thread is writing

// One zlib stream per thread, reset between images: starting a stream allocates (and the
// kernel zeroes) a quarter MiB of window and hash tables, more than a frame's deflate costs.
// The default strategy: Z_RLE took as long on an Up-filtered frame (4.8 against 4.6 ms of
// CPU) for a file 60 % larger.
class Deflater {
 public:
  ~Deflater() {
    if (started_) deflateEnd(&z_);
  }
  unsigned char* run(const unsigned char* data, int size, int* out_size, int level) {
    if (started_ && level == level_) {
      deflateReset(&z_);
    } else {
      if (started_) deflateEnd(&z_);
      z_ = {};
      started_ = deflateInit(&z_, level) == Z_OK;
      if (!started_) return nullptr;
      level_ = level;
    }
    const uLong bound = deflateBound(&z_, static_cast<uLong>(size));
    auto* out = static_cast<unsigned char*>(std::malloc(bound));
    if (out == nullptr) return nullptr;
    z_.next_in = const_cast<Bytef*>(data);
    z_.avail_in = static_cast<uInt>(size);
    z_.next_out = out;
    z_.avail_out = static_cast<uInt>(bound);
    if (deflate(&z_, Z_FINISH) != Z_STREAM_END) {
      std::free(out);
      return nullptr;
    }
    *out_size = static_cast<int>(z_.total_out);
    return out;
  }

 private:
  z_stream z_{};
  bool started_ = false;
  int level_ = 0;
};

// stb's hook: deflates `data` into a malloc'd buffer (stb frees it with STBIW_FREE, free()).
unsigned char* zlibCompress(unsigned char* data, int data_len, int* out_len, int /*stb level*/) {
  thread_local Deflater deflater;
  return deflater.run(data, data_len, out_len, zlib_level);
}

}  // namespace

#define STBIW_ZLIB_COMPRESS zlibCompress
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace vsss::render {

namespace {

// stb tries all five row filters per row unless one is forced; a frame's flat areas make Up
// (each byte minus the one above) as small as the best, for a fifth of the work (bench_render).
// Set once before main, so threads only read it.
constexpr int kUpFilter = 2;
const bool kFilterForced = (stbi_write_force_png_filter = kUpFilter, true);

void checkImage(const Image& image, const std::string& what) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("cannot write PNG '" + what + "': the image is empty or malformed");
  }
}

bool opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    if (image.rgba[i] != 255) return false;
  }
  return true;
}

void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, const PngOptions& options) {
  checkImage(image, "(in memory)");
  (void)kFilterForced;
  zlib_level = std::clamp(options.compression, 0, 9);
  std::vector<std::uint8_t> out;
  int ok = 0;
  if (opaque(image)) {  // frames are opaque: a quarter less to filter and deflate
    thread_local std::vector<std::uint8_t> rgb;
    rgb.resize(image.rgba.size() / 4 * 3);
    for (std::size_t i = 0, j = 0; i < image.rgba.size(); i += 4, j += 3) {
      rgb[j] = image.rgba[i];
      rgb[j + 1] = image.rgba[i + 1];
      rgb[j + 2] = image.rgba[i + 2];
    }
    ok = stbi_write_png_to_func(append, &out, image.width, image.height, 3, rgb.data(),
                                image.width * 3);
  } else {
    ok = stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4);
  }
  if (ok == 0) throw std::runtime_error("stb_image_write could not encode a PNG");
  return out;
}

void writePng(const Image& image, const std::string& path, const PngOptions& options) {
  checkImage(image, path);
  const std::vector<std::uint8_t> bytes = encodePng(image, options);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot write PNG '" + path + "'");
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write PNG '" + path + "'");
}

}  // namespace vsss::render
