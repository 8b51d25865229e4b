#pragma once
// Metrics and glyph quads of the built-in font (stb_easy_font: a 7-unit-tall segment font with
// lines 12 units apart). Sizes are px for a capital letter `height` px tall.
#include <string>
#include <string_view>
#include <vector>

#include "vsss/render/scene.h"
#include "vsss/render/tessellate.h"

namespace vsss::render {

// The text the font can draw: printable ASCII and '\n'; anything else becomes '?'.
std::string printable(std::string_view text);

// Width of the widest line and height from the top of the first line's capitals to the bottom
// of the last line's capitals, in px.
double textWidth(std::string_view text, double height);
double textHeight(std::string_view text, double height);

// Where `t` lands in pixels when its anchor is at `anchor` px: the top-left of its first capital
// (whole pixels, so glyph edges stay on the pixel grid) and the rectangle its backdrop box
// covers (the text's own extent when it has no box). What tessellation draws and what label
// placement keeps apart.
struct TextPlacement {
  Vec2 origin;  // px
  Rect box;     // px
};
TextPlacement placeText(const Text& t, Vec2 anchor);

// Appends the glyphs of `text` as triangles, the top-left of the first capital at (x, y) px.
void appendText(std::string_view text, double x, double y, double height, Rgba colour,
                std::vector<Vertex>& out);

}  // namespace vsss::render
