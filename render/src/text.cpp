// The one file that includes stb_easy_font (header-only, static functions).
#include "vsss/render/text.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include <stb/stb_easy_font.h>

namespace vsss::render {

namespace {

constexpr double kCapUnits = 7.0;    // font units from the top to the bottom of a capital
constexpr double kLineUnits = 12.0;  // font units between lines (stb_easy_font's line feed)
// stb_easy_font writes each vertex as x, y, z floats and 4 colour bytes: 4 floats' worth.
constexpr std::size_t kFloatsPerVertex = 4;
constexpr std::size_t kMaxQuadsPerChar = 11;  // the busiest glyph of the font

}  // namespace

std::string printable(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c == '\t') c = ' ';
    // stb_easy_font indexes its tables with (c - 32): only 32..126 are safe.
    if (c != '\n' && (c < 32 || c > 126)) c = '?';
  }
  return out;
}

double textWidth(std::string_view text, double height) {
  std::string s = printable(text);
  const int units = stb_easy_font_width(s.data());
  // The advance includes the gap after the last glyph; one unit of it is ink-free.
  return std::max(0, units - 1) * height / kCapUnits;
}

double textHeight(std::string_view text, double height) {
  if (text.empty()) return 0.0;
  const auto lines = static_cast<double>(std::count(text.begin(), text.end(), '\n'));
  return (lines * kLineUnits + kCapUnits) * height / kCapUnits;
}

TextPlacement placeText(const Text& t, Vec2 anchor) {
  const double height = std::clamp(t.height, 1.0, 500.0);
  const double w = textWidth(t.text, height), h = textHeight(t.text, height);
  auto shift = [](Align a, double size) {
    return a == Align::Start ? 0.0 : a == Align::Centre ? size / 2 : size;
  };
  const double x = std::round(anchor.x - shift(t.horizontal, w));
  const double y = std::round(anchor.y - shift(t.vertical, h));
  const double pad = t.box ? std::round(height * 0.3) : 0.0;
  return {{x, y}, {x - pad, y - pad, x + w + pad, y + h + pad}};
}

void appendText(std::string_view text, double x, double y, double height, Rgba colour,
                std::vector<Vertex>& out) {
  std::string s = printable(text);
  if (s.empty()) return;
  // Floats, not chars: the font stores floats into the buffer, so keep it float-typed. One
  // buffer per thread, grown as needed and never cleared: the font writes every vertex it
  // reports (zeroing a fresh one per string cost as much as the rest of the text).
  thread_local std::vector<float> buffer;
  buffer.resize(std::max(buffer.size(), s.size() * kMaxQuadsPerChar * 4 * kFloatsPerVertex));
  const int quads = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(float)));
  const double scale = height / kCapUnits;
  auto vertex = [&](int q, int corner) {
    const float* v = buffer.data() + (static_cast<std::size_t>(q) * 4 + corner) * kFloatsPerVertex;
    return Vertex{static_cast<float>(x + v[0] * scale), static_cast<float>(y + v[1] * scale),
                  colour};
  };
  out.reserve(out.size() + static_cast<std::size_t>(quads) * 6);
  for (int q = 0; q < quads; ++q) {
    const Vertex a = vertex(q, 0), b = vertex(q, 1), c = vertex(q, 2), d = vertex(q, 3);
    out.insert(out.end(), {a, b, c, a, c, d});
  }
}

}  // namespace vsss::render
