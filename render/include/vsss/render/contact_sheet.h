#pragma once
// A contact sheet: many frames shrunk to tiles in a grid, each captioned with its time, in one
// picture. Layout and captions are a Scene drawn by a Backend; the tiles are pasted in after.
#include <cstddef>
#include <string>
#include <vector>

#include "vsss/render/backend.h"
#include "vsss/render/image.h"
#include "vsss/render/scene.h"

namespace vsss::render {

struct ContactSheetOptions {
  int columns = 0;       // tiles per row; 0 picks a near-square grid
  int tile_width = 320;  // px, every frame is scaled to this width, keeping its aspect
  int padding = 8;       // px around and between tiles
};

class ContactSheet {
 public:
  explicit ContactSheet(ContactSheetOptions options = {});

  // Shrinks `frame` to a tile right away (so a long window does not keep full frames; a frame
  // already tile_width wide is kept as it is) and captions it with `time` (s) and, on a second
  // line, `note`. A `marked` tile gets a thick red border and a red caption ending "<- here".
  void add(const Image& frame, double time, const std::string& note = {}, bool marked = false);
  std::size_t size() const { return tiles_.size(); }

  // Background, a caption ("t 12.35 s", the note below) and a border per tile, in pixels.
  Scene scene() const;
  // Top-left pixel of tile `i` in the sheet.
  Vec2 tileOrigin(std::size_t i) const;
  // The whole sheet: scene() through `backend`, then the tiles.
  Image compose(Backend& backend) const;

 private:
  int columns() const;
  int cellHeight() const;     // px, the tallest tile
  int captionHeight() const;  // px

  ContactSheetOptions options_;
  std::vector<Image> tiles_;
  std::vector<double> times_;  // s
  std::vector<std::string> notes_;
  std::vector<bool> marked_;
};

}  // namespace vsss::render
