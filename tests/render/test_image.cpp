#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "vsss/render/image.h"

using namespace vsss::render;

namespace {

std::string outPath(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(VSSS_BINARY_DIR) / "test-output" / "render";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

Image gradient(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.set(x, y,
                {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 5),
                 static_cast<std::uint8_t>((x + y) % 256), static_cast<std::uint8_t>(255 - x)});
    }
  }
  return image;
}

}  // namespace

TEST_CASE("an image starts filled and reads back what was set") {
  Image image(3, 2, {9, 8, 7, 6});
  CHECK(image.rgba.size() == 24);
  CHECK(image.at(2, 1) == Rgba{9, 8, 7, 6});
  image.set(1, 0, {1, 2, 3, 4});
  CHECK(image.at(1, 0) == Rgba{1, 2, 3, 4});
  CHECK(Image(-3, 5).rgba.empty());
}

TEST_CASE("a PNG round trip keeps size and every pixel, at any compression level") {
  const Image image = gradient(37, 23);
  Image opaque_image = image;
  for (std::size_t i = 3; i < opaque_image.rgba.size(); i += 4) opaque_image.rgba[i] = 255;
  for (const PngOptions& o : {PngOptions{0}, PngOptions{}, PngOptions{6}, PngOptions{-4}}) {
    const std::string path = outPath("roundtrip_" + std::to_string(o.compression) + ".png");
    writePng(image, path, o);
    const Image back = readPng(path);
    CHECK(back.width == 37);
    CHECK(back.height == 23);
    CHECK(back == image);
    // Opaque images are stored as RGB (colour type 2 in IHDR) and read back the same.
    writePng(opaque_image, path, o);
    CHECK(readPng(path) == opaque_image);
    const std::vector<std::uint8_t> bytes = encodePng(opaque_image, o);
    REQUIRE(bytes.size() > 26);
    CHECK(bytes[25] == 2);
  }
}

TEST_CASE("a higher zlib level gives a smaller file for the same pixels") {
  const Image image = gradient(200, 120);
  CHECK(encodePng(image, PngOptions{9}).size() < encodePng(image, PngOptions{0}).size());
}

TEST_CASE("reading a missing or non-PNG file is bad input naming the file") {
  const std::string junk = outPath("not_a.png");
  std::ofstream(junk) << "hello";
  for (const std::string& path : {junk, outPath("missing.png")}) {
    try {
      (void)readPng(path);
      FAIL("no exception");
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
  }
}

TEST_CASE("writing where no file can be created, or an empty image, throws") {
  CHECK_THROWS_AS(writePng(gradient(4, 4), outPath("no/such/dir/x.png")), std::runtime_error);
  CHECK_THROWS_AS(writePng(Image{}, outPath("empty.png")), std::runtime_error);
}

TEST_CASE("resizing averages the pixels each output pixel covers") {
  Image image(4, 2, {0, 0, 0, 255});
  image.set(0, 0, {200, 100, 40, 255});
  image.set(1, 0, {0, 100, 40, 255});
  const Image half = resize(image, 2, 1);
  CHECK(half.width == 2);
  CHECK(half.height == 1);
  CHECK(half.at(0, 0) == Rgba{50, 50, 20, 255});  // mean of a 2x2 block
  CHECK(half.at(1, 0) == Rgba{0, 0, 0, 255});
  const Image up = resize(image, 8, 4);  // enlarging repeats pixels
  CHECK(up.at(0, 0) == Rgba{200, 100, 40, 255});
  CHECK(resize(Image{}, 0, -1).width == 1);
}

TEST_CASE("blit copies into place and cuts off what falls outside") {
  Image dst(5, 5, {0, 0, 0, 255});
  const Image src(3, 3, {255, 255, 255, 255});
  blit(src, dst, 3, -1);
  CHECK(dst.at(4, 0) == Rgba{255, 255, 255, 255});
  CHECK(dst.at(3, 1) == Rgba{255, 255, 255, 255});
  CHECK(dst.at(3, 2) == Rgba{0, 0, 0, 255});
  CHECK(dst.at(2, 0) == Rgba{0, 0, 0, 255});
  blit(src, dst, 2'000'000'000, 2'000'000'000);  // nowhere near: nothing happens
  blit(src, dst, -2'000'000'000, 0);
}
