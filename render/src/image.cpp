#include "vsss/render/image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include <zlib.h>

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

namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// A PNG chunk: length, type, data, CRC of type and data.
void appendChunk(std::vector<std::uint8_t>& out, const char* type, const std::uint8_t* data,
                 std::size_t size) {
  put32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  const auto crc = crc32(0L, out.data() + type_at, static_cast<uInt>(size + 4));
  put32(out, static_cast<std::uint32_t>(crc));
}

bool opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    if (image.rgba[i] != 255) return false;
  }
  return true;
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// The image's rows as PNG stores them before deflate: a filter byte, then the filtered bytes
// of `channels` (3: RGB, alpha dropped; 4: RGBA) per pixel.
// Written into `out`, whose memory is reused from frame to frame.
void filterRows(const Image& image, int channels, PngFilter filter,
                std::vector<std::uint8_t>& out) {
  const auto w = static_cast<std::size_t>(image.width);
  const std::size_t stride = w * static_cast<std::size_t>(channels);
  out.resize((stride + 1) * static_cast<std::size_t>(image.height));
  std::vector<std::uint8_t> row(stride), prev(stride, 0), trial(stride);
  const auto bpp = static_cast<std::size_t>(channels);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src = image.rgba.data() + static_cast<std::size_t>(y) * w * 4;
    if (channels == 4) {
      std::copy(src, src + stride, row.begin());
    } else {
      for (std::size_t x = 0; x < w; ++x) {
        row[3 * x] = src[4 * x];
        row[3 * x + 1] = src[4 * x + 1];
        row[3 * x + 2] = src[4 * x + 2];
      }
    }
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(y) * (stride + 1);
    // One plain loop per filter, so the compiler vectorises the common ones.
    auto apply = [&](int type, std::uint8_t* to) {
      const std::uint8_t* r = row.data();
      const std::uint8_t* up = prev.data();
      switch (type) {
        case 0:
          std::copy(r, r + stride, to);
          break;
        case 1:
          std::copy(r, r + bpp, to);
          for (std::size_t i = bpp; i < stride; ++i)
            to[i] = static_cast<std::uint8_t>(r[i] - r[i - bpp]);
          break;
        case 2:
          for (std::size_t i = 0; i < stride; ++i) to[i] = static_cast<std::uint8_t>(r[i] - up[i]);
          break;
        default:
          for (std::size_t i = 0; i < stride; ++i) {
            const int a = i >= bpp ? r[i - bpp] : 0, c = i >= bpp ? up[i - bpp] : 0;
            to[i] = static_cast<std::uint8_t>(r[i] - paeth(a, up[i], c));
          }
      }
    };
    int type = filter == PngFilter::None ? 0 : filter == PngFilter::Sub ? 1 : 2;
    if (filter == PngFilter::Adaptive) {
      // The usual heuristic: the filter whose bytes, read as signed, sum smallest.
      std::uint64_t best = UINT64_MAX;
      for (int t : {0, 1, 2, 4}) {
        apply(t, trial.data());
        std::uint64_t sum = 0;
        for (std::uint8_t v : trial) sum += static_cast<std::uint64_t>(v < 128 ? v : 256 - v);
        if (sum < best) {
          best = sum;
          type = t;
        }
      }
    }
    dst[0] = static_cast<std::uint8_t>(type);
    apply(type, dst + 1);
    std::swap(row, prev);
  }
}

// One zlib stream per thread, reset between images: starting a stream allocates (and the
// kernel zeroes) a quarter MiB of window and hash tables, which costs more than a frame's deflate.
class Deflater {
 public:
  ~Deflater() {
    if (started_) deflateEnd(&z_);
  }
  // Compresses `raw` into `out` (resized to the compressed size).
  void run(const std::vector<std::uint8_t>& raw, int level, std::vector<std::uint8_t>& out) {
    level = std::clamp(level, 0, 9);
    if (started_ && level == level_) {
      deflateReset(&z_);
    } else {
      if (started_) deflateEnd(&z_);
      z_ = {};
      started_ = deflateInit(&z_, level) == Z_OK;
      if (!started_) throw std::runtime_error("zlib could not start");
      level_ = level;
    }
    out.resize(deflateBound(&z_, static_cast<uLong>(raw.size())));
    z_.next_in = const_cast<Bytef*>(raw.data());
    z_.avail_in = static_cast<uInt>(raw.size());
    z_.next_out = out.data();
    z_.avail_out = static_cast<uInt>(out.size());
    const int rc = deflate(&z_, Z_FINISH);
    out.resize(z_.total_out);
    if (rc != Z_STREAM_END) throw std::runtime_error("zlib could not compress an image");
  }

 private:
  z_stream z_{};
  bool started_ = false;
  int level_ = 0;
};

// The image's filtered rows, deflated: a PNG's IDAT (or fdAT) data. Buffers are per thread.
const std::vector<std::uint8_t>& compressedRows(const Image& image, int channels,
                                                const PngOptions& options) {
  thread_local std::vector<std::uint8_t> raw, compressed;
  thread_local Deflater deflater;
  filterRows(image, channels, options.filter, raw);
  deflater.run(raw, options.compression, compressed);
  return compressed;
}

void checkImage(const Image& image, const std::string& what) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("cannot write PNG '" + what + "': the image is empty or malformed");
  }
}

constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

std::vector<std::uint8_t> header(int width, int height, int channels) {
  std::vector<std::uint8_t> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, static_cast<std::uint32_t>(height));
  // 8 bits per sample; colour type 2 (RGB) or 6 (RGBA); deflate, adaptive-capable, no interlace.
  ihdr.insert(ihdr.end(), {8, static_cast<std::uint8_t>(channels == 4 ? 6 : 2), 0, 0, 0});
  return ihdr;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, const PngOptions& options) {
  checkImage(image, "(in memory)");
  const int channels = opaque(image) ? 3 : 4;  // frames are opaque: a quarter less to deflate
  const auto& idat = compressedRows(image, channels, options);
  std::vector<std::uint8_t> out(std::begin(kSignature), std::end(kSignature));
  const auto ihdr = header(image.width, image.height, channels);
  appendChunk(out, "IHDR", ihdr.data(), ihdr.size());
  appendChunk(out, "IDAT", idat.data(), idat.size());
  appendChunk(out, "IEND", nullptr, 0);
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

ApngWriter::ApngWriter(const std::string& path, double frame_seconds, const PngOptions& options)
    : path_(path), options_(options) {
  if (!(frame_seconds > 0.0 && frame_seconds <= 60.0)) {
    throw std::invalid_argument("an animated PNG's frame time must be in (0, 60] s");
  }
  // Delays are a fraction num/den of a second: milliseconds are fine enough for any frame rate.
  delay_num_ = static_cast<std::uint16_t>(std::max(1L, std::lround(frame_seconds * 1000)));
  delay_den_ = 1000;
  if (frame_seconds > 30.0) {
    delay_num_ = static_cast<std::uint16_t>(std::lround(frame_seconds * 100));
    delay_den_ = 100;
  }
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error("cannot write animated PNG '" + path + "'");
}

ApngWriter::~ApngWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void ApngWriter::chunk(const char* type, const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> bytes;
  appendChunk(bytes, type, data.data(), data.size());
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error("cannot write animated PNG '" + path_ + "'");
  }
}

void ApngWriter::add(const Image& frame) {
  if (file_ == nullptr) throw std::runtime_error("animated PNG '" + path_ + "' is finished");
  if (frame.width < 1 || frame.height < 1 ||
      frame.rgba.size() != static_cast<std::size_t>(frame.width) * frame.height * 4 ||
      (frames_ > 0 && (frame.width != width_ || frame.height != height_))) {
    throw std::invalid_argument("animated PNG '" + path_ +
                                "': every frame must be a non-empty image of the first's size");
  }
  if (frames_ == 0) {
    width_ = frame.width;
    height_ = frame.height;
    std::vector<std::uint8_t> start(std::begin(kSignature), std::end(kSignature));
    if (std::fwrite(start.data(), 1, start.size(), file_) != start.size()) {
      throw std::runtime_error("cannot write animated PNG '" + path_ + "'");
    }
    chunk("IHDR", header(width_, height_, 3));
    actl_offset_ = std::ftell(file_);
    std::vector<std::uint8_t> actl;
    put32(actl, 0);  // frames: patched by finish()
    put32(actl, 0);  // plays: 0 loops forever
    chunk("acTL", actl);
  }
  std::vector<std::uint8_t> fctl;
  put32(fctl, sequence_++);
  put32(fctl, static_cast<std::uint32_t>(width_));
  put32(fctl, static_cast<std::uint32_t>(height_));
  put32(fctl, 0);  // x offset
  put32(fctl, 0);  // y offset
  fctl.insert(fctl.end(), {static_cast<std::uint8_t>(delay_num_ >> 8),
                           static_cast<std::uint8_t>(delay_num_ & 0xff),
                           static_cast<std::uint8_t>(delay_den_ >> 8),
                           static_cast<std::uint8_t>(delay_den_ & 0xff), 0, 0});  // replace
  chunk("fcTL", fctl);
  const auto& data = compressedRows(frame, 3, options_);
  if (frames_ == 0) {
    chunk("IDAT", data);  // the first frame doubles as the still image
  } else {
    std::vector<std::uint8_t> fdat;
    fdat.reserve(data.size() + 4);
    put32(fdat, sequence_++);
    fdat.insert(fdat.end(), data.begin(), data.end());
    chunk("fdAT", fdat);
  }
  ++frames_;
}

void ApngWriter::finish() {
  if (file_ == nullptr) return;
  if (frames_ == 0) throw std::runtime_error("animated PNG '" + path_ + "' has no frames");
  chunk("IEND", {});
  std::vector<std::uint8_t> actl;
  put32(actl, static_cast<std::uint32_t>(frames_));
  put32(actl, 0);
  std::vector<std::uint8_t> bytes;
  appendChunk(bytes, "acTL", actl.data(), actl.size());
  const bool ok = std::fseek(file_, actl_offset_, SEEK_SET) == 0 &&
                  std::fwrite(bytes.data(), 1, bytes.size(), file_) == bytes.size();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw std::runtime_error("cannot write animated PNG '" + path_ + "'");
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
