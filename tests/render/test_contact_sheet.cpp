#include <catch2/catch.hpp>

#include "vsss/render/contact_sheet.h"
#include "vsss/render/palette.h"

using namespace vsss::render;

namespace {

Backend& backend() {
  static const auto b = makeOsmesaBackend();
  return *b;
}

Rgba shade(int i) {
  return {static_cast<std::uint8_t>(40 * i), 200, 100, 255};
}

}  // namespace

TEST_CASE("a sheet of five frames is a 3 x 2 grid with a caption per frame") {
  ContactSheet sheet({0, 160, 8});
  for (int i = 0; i < 5; ++i) sheet.add(Image(800, 700, shade(i)), 0.5 * i);
  CHECK(sheet.size() == 5);
  const Scene s = sheet.scene();
  CHECK(s.width == 8 + 3 * (160 + 8));
  CHECK(s.findAll("caption ").size() == 5);
  CHECK(std::get<Text>(s.find("caption 3")->shape).text == "t 1.50 s");
  CHECK(sheet.tileOrigin(3).x == 8.0);  // second row, first column
  CHECK(sheet.tileOrigin(3).y > sheet.tileOrigin(2).y + 140);

  const Image image = sheet.compose(backend());
  CHECK(image.width == s.width);
  CHECK(image.height == s.height);
  for (std::size_t i = 0; i < 5; ++i) {
    const Vec2 o = sheet.tileOrigin(i);
    // Tiles are 160 x 140: 800 x 700 scaled to the tile width.
    CHECK(image.at(static_cast<int>(o.x) + 80, static_cast<int>(o.y) + 70) ==
          shade(static_cast<int>(i)));
    CHECK(image.at(static_cast<int>(o.x) + 159, static_cast<int>(o.y) + 139) ==
          shade(static_cast<int>(i)));
  }
  CHECK(image.at(s.width - 20, s.height - 20) == palette::kBackground);  // the empty sixth cell
}

TEST_CASE("the column count can be fixed") {
  ContactSheet sheet({2, 100, 4});
  for (int i = 0; i < 3; ++i) sheet.add(Image(100, 50, shade(i)), i);
  const Scene s = sheet.scene();
  CHECK(s.width == 4 + 2 * (100 + 4));
  CHECK(sheet.tileOrigin(2).x == 4.0);
}

TEST_CASE("an empty sheet is a small picture that says so") {
  const ContactSheet sheet;
  const Scene s = sheet.scene();
  CHECK(s.find("empty") != nullptr);
  const Image image = sheet.compose(backend());
  CHECK(image.width > 0);
  CHECK(image.height > 0);
}

TEST_CASE("odd options and frames are tamed, not trusted") {
  ContactSheet sheet({-3, 0, -5});
  sheet.add(Image{}, 0.0);
  sheet.add(Image(3, 3000, {}), 1.0);
  const Image image = sheet.compose(backend());
  CHECK(image.width >= 16);
  CHECK(image.height <= 2 * (4 * 16 + 64));
}

TEST_CASE("a marked tile has a red border and caption; notes go on a second caption line") {
  ContactSheet sheet({0, 100, 8});
  sheet.add(Image(100, 80, shade(1)), 1.0, "GAME_ON 1.0 s, 0-0");
  sheet.add(Image(100, 80, shade(2)), 1.5, "STOP 0.2 s, 0-0", true);
  const Scene s = sheet.scene();
  CHECK(std::get<Text>(s.find("caption 1")->shape).text == "t 1.50 s <- here");
  CHECK(std::get<Text>(s.find("note 0")->shape).text == "GAME_ON 1.0 s, 0-0");
  REQUIRE(s.find("marked tile 1") != nullptr);
  CHECK(s.find("marked tile 0") == nullptr);
  const Image image = sheet.compose(backend());
  const Vec2 o = sheet.tileOrigin(1);
  const Rgba border = image.at(static_cast<int>(o.x) - 2, static_cast<int>(o.y) + 40);
  CHECK(border.r > 200);
  CHECK(border.g < 80);
  // A frame already at the tile's size is kept pixel for pixel.
  CHECK(image.at(static_cast<int>(o.x), static_cast<int>(o.y)) == shade(2));
}
