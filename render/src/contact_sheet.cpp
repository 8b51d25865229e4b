#include "vsss/render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vsss/render/palette.h"

namespace vsss::render {

namespace {
constexpr double kCaptionText = 14.0;  // px, cap height of the captions
constexpr double kCaptionRow = 24.0;   // px between caption lines (the font's 12-unit line feed)
constexpr Rgba kBorder{90, 90, 100};
constexpr Rgba kMark{235, 50, 50};  // the marked tile's border and caption
}  // namespace

ContactSheet::ContactSheet(ContactSheetOptions options) : options_(options) {
  options_.tile_width = std::clamp(options_.tile_width, 16, 2048);
  options_.padding = std::clamp(options_.padding, 0, 256);
  options_.columns = std::max(0, options_.columns);
}

void ContactSheet::add(const Image& frame, double time, const std::string& note, bool marked) {
  const int w = options_.tile_width;
  const double aspect = frame.width > 0 ? static_cast<double>(frame.height) / frame.width : 1.0;
  const int h = std::clamp(static_cast<int>(std::lround(w * aspect)), 1, 4 * w);
  tiles_.push_back(frame.width == w && frame.height == h ? frame : resize(frame, w, h));
  times_.push_back(time);
  notes_.push_back(note);
  marked_.push_back(marked);
}

int ContactSheet::columns() const {
  if (options_.columns > 0) return options_.columns;
  const auto n = static_cast<double>(std::max<std::size_t>(1, tiles_.size()));
  return static_cast<int>(std::ceil(std::sqrt(n)));
}

int ContactSheet::cellHeight() const {
  int h = 1;
  for (const auto& t : tiles_) h = std::max(h, t.height);
  return h;
}

int ContactSheet::captionHeight() const {
  const bool notes =
      std::any_of(notes_.begin(), notes_.end(), [](const auto& n) { return !n.empty(); });
  return static_cast<int>(kCaptionText) + 10 + (notes ? static_cast<int>(kCaptionRow) : 0);
}

Vec2 ContactSheet::tileOrigin(std::size_t i) const {
  const auto cols = static_cast<std::size_t>(columns());
  const int pad = options_.padding;
  const auto col = static_cast<int>(i % cols), row = static_cast<int>(i / cols);
  return {static_cast<double>(pad + col * (options_.tile_width + pad)),
          static_cast<double>(pad + row * (cellHeight() + captionHeight() + pad))};
}

Scene ContactSheet::scene() const {
  const int cols = columns();
  const int rows = std::max<int>(1, static_cast<int>((tiles_.size() + cols - 1) / cols));
  const int pad = options_.padding;
  Scene s;
  s.width = pad + cols * (options_.tile_width + pad);
  s.height = pad + rows * (cellHeight() + captionHeight() + pad);
  s.background = palette::kBackground;
  if (tiles_.empty()) {
    s.add(Text{{s.width / 2.0, s.height / 2.0},
               "no frames",
               palette::kText,
               kCaptionText,
               Align::Centre,
               Align::Centre},
          Space::Pixel, "empty");
  }
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    const Vec2 o = tileOrigin(i);
    const double w = tiles_[i].width, h = tiles_[i].height;
    // The border sits just outside the tile, which is pasted over its inside.
    const double b = marked_[i] ? 3.0 : 1.0;  // px, half the border's width
    s.add(
        Stroke{{o + Vec2{-b, -b}, o + Vec2{w + b, -b}, o + Vec2{w + b, h + b}, o + Vec2{-b, h + b}},
               marked_[i] ? kMark : kBorder,
               2 * b,
               true},
        Space::Pixel, (marked_[i] ? "marked tile " : "tile ") + std::to_string(i));
    char caption[48];
    std::snprintf(caption, sizeof caption, "t %.2f s%s", times_[i], marked_[i] ? " <- here" : "");
    const Rgba colour = marked_[i] ? kMark : palette::kText;
    s.add(Text{o + Vec2{w / 2, h + 7}, caption, colour, kCaptionText, Align::Centre}, Space::Pixel,
          "caption " + std::to_string(i));
    if (!notes_[i].empty()) {
      s.add(Text{o + Vec2{w / 2, h + 7 + kCaptionRow}, notes_[i], colour, kCaptionText,
                 Align::Centre},
            Space::Pixel, "note " + std::to_string(i));
    }
  }
  return s;
}

Image ContactSheet::compose(Backend& backend) const {
  Image sheet = backend.draw(scene());
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    const Vec2 o = tileOrigin(i);
    blit(tiles_[i], sheet, static_cast<int>(o.x), static_cast<int>(o.y));
  }
  return sheet;
}

}  // namespace vsss::render
