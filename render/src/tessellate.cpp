#include "vsss/render/tessellate.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "vsss/render/text.h"

namespace vsss::render {

namespace {

constexpr double kMaxCoordinate = 1e6;           // px; anything farther is garbage, not a picture
constexpr std::size_t kMaxEarClipPoints = 1024;  // ear clipping is O(n^2) or worse; beyond, fan
constexpr std::size_t kMaxTextChars = 4096;
constexpr double kMaxDashes = 1e5;        // per stroke; more is drawn solid
constexpr double kCircleTolerance = 0.1;  // px, most a circle's polygon may stray from its rim
// px: a polyline point this close to the line through its kept neighbours is dropped
constexpr double kPolylineTolerance = 0.25;

// Douglas-Peucker: the points of `p` needed to stay within kPolylineTolerance of it. Trails are
// hundreds of short segments that mostly lie on gentle curves.
std::vector<Vec2> simplify(const std::vector<Vec2>& p) {
  if (p.size() < 3) return p;
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, p.size() - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    const Vec2 d = p[b] - p[a];
    const double len = std::sqrt(d.x * d.x + d.y * d.y);
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const Vec2 q = p[i] - p[a];
      const double off =
          len > 1e-9 ? std::abs(cross(d, q)) / len : std::sqrt(q.x * q.x + q.y * q.y);
      if (off > worst) {
        worst = off;
        at = i;
      }
    }
    if (worst > kPolylineTolerance) {
      keep[at] = 1;
      todo.push_back({a, at});
      todo.push_back({at, b});
    }
  }
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (keep[i]) out.push_back(p[i]);
  }
  return out;
}

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) < kMaxCoordinate &&
         std::abs(p.y) < kMaxCoordinate;
}

// > 0 when a, b, c turn counter-clockwise in a y-up frame.
double turn(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - b);
}

double signedArea(const std::vector<Vec2>& p) {
  double twice = 0.0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) twice += cross(p[j], p[i]);
  return twice / 2;
}

// Inside or on the edges of triangle abc, whose orientation is `s` (+1 or -1).
bool inTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c, double s) {
  return s * cross(b - a, p - a) >= 0 && s * cross(c - b, p - b) >= 0 &&
         s * cross(a - c, p - c) >= 0;
}

// The part of triangle abc inside `box`, as a convex polygon of up to 7 points (Sutherland-
// Hodgman against the box's four sides); `n` is set to its point count (0 when outside).
std::array<Vec2, 9> clipTriangle(Vec2 a, Vec2 b, Vec2 c, const Rect& box, std::size_t& n) {
  std::array<Vec2, 9> poly{a, b, c}, next{};
  n = 3;
  // Each side: signed distance inside (>= 0 keeps the point).
  auto side = [&](int k, Vec2 p) {
    switch (k) {
      case 0:
        return p.x - box.x0;
      case 1:
        return box.x1 - p.x;
      case 2:
        return p.y - box.y0;
      default:
        return box.y1 - p.y;
    }
  };
  for (int k = 0; k < 4 && n > 0; ++k) {
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = poly[i], q = poly[(i + 1) % n];
      const double dp = side(k, p), dq = side(k, q);
      if (dp >= 0) next[m++] = p;
      if ((dp >= 0) != (dq >= 0)) next[m++] = p + (q - p) * (dp / (dp - dq));
    }
    poly = next;
    n = m;
  }
  return poly;
}

class Tessellator {
 public:
  Tessellator(const Scene& scene, std::vector<Vertex>& out)
      : view_(scene.view), clip_(scene.world_clip), out_(out) {}

  void item(const Item& item) {
    space_ = item.space;
    std::visit([this](const auto& shape) { draw(shape); }, item.shape);
  }

 private:
  Vec2 px(Vec2 p) const { return space_ == Space::World ? view_.toPixel(p) : p; }

  // The points in pixels, or empty if any of them is unusable.
  std::vector<Vec2> toPixels(const std::vector<Vec2>& points) const {
    std::vector<Vec2> out;
    out.reserve(points.size());
    for (Vec2 p : points) {
      const Vec2 q = px(p);
      if (!finite(q)) return {};
      out.push_back(q);
    }
    return out;
  }

  void triangle(Vec2 a, Vec2 b, Vec2 c, Rgba colour) {
    if (space_ == Space::World && clip_ &&
        !(clip_->contains(a) && clip_->contains(b) && clip_->contains(c))) {
      std::size_t n = 0;
      const auto poly = clipTriangle(a, b, c, *clip_, n);
      for (std::size_t i = 1; i + 1 < n; ++i) emit(poly[0], poly[i], poly[i + 1], colour);
      return;
    }
    emit(a, b, c, colour);
  }
  void emit(Vec2 a, Vec2 b, Vec2 c, Rgba colour) {
    for (Vec2 p : {a, b, c})
      out_.push_back({static_cast<float>(p.x), static_cast<float>(p.y), colour});
  }
  void quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgba colour) {
    triangle(a, b, c, colour);
    triangle(a, c, d, colour);
  }

  void draw(const Fill& f) {
    for (const auto& t : triangulate(toPixels(f.points))) triangle(t[0], t[1], t[2], f.colour);
  }

  void draw(const Stroke& s) {
    std::vector<Vec2> p = toPixels(s.points);
    if (p.size() < 2 || !(s.width > 0.0) || !std::isfinite(s.width)) return;
    if (s.closed) p.push_back(p.front());
    const double width = std::min(s.width, 1000.0);
    double length = 0.0;
    for (std::size_t i = 1; i < p.size(); ++i) length += distance(p[i - 1], p[i]);
    const bool dashed = std::isfinite(s.dash) && std::isfinite(s.gap) && s.dash >= 0.5 &&
                        s.gap >= 0.0 && length / (s.dash + s.gap) < kMaxDashes;
    if (!dashed) {
      polyline(s.closed ? p : simplify(p), width, s.colour);
      return;
    }
    // Walk the line, switching between ink and gap every `dash` and `gap` px.
    std::vector<Vec2> piece{p.front()};
    bool ink = true;
    double left = s.dash;  // px until the next switch
    for (std::size_t i = 1; i < p.size(); ++i) {
      Vec2 a = p[i - 1];
      double seg = distance(a, p[i]);
      while (seg > left) {
        const Vec2 cut = a + (p[i] - a) * (left / seg);
        if (ink) {
          piece.push_back(cut);
          polyline(piece, width, s.colour);
        }
        piece.assign({cut});
        seg -= left;
        a = cut;
        ink = !ink;
        left = ink ? s.dash : s.gap;
      }
      left -= seg;
      if (ink) piece.push_back(p[i]);
    }
    if (ink) polyline(piece, width, s.colour);
  }

  // A solid line: one quad per segment. Opaque lines get square caps, which also fill the
  // notches at the joints; translucent ones keep butt ends so overlaps do not darken.
  void polyline(const std::vector<Vec2>& p, double width, Rgba colour) {
    const double h = width / 2;
    for (std::size_t i = 1; i < p.size(); ++i) {
      Vec2 a = p[i - 1], b = p[i];
      const double len = distance(a, b);
      if (len < 1e-9) continue;
      const Vec2 d = (b - a) / len, n{-d.y * h, d.x * h};
      if (colour.a == 255) {
        a -= d * h;
        b += d * h;
      }
      quad(a + n, b + n, b - n, a - n, colour);
    }
  }

  void draw(const Circle& c) {
    const Vec2 centre = px(c.centre);
    const double scale = space_ == Space::World ? std::max(view_.scale_x, view_.scale_y) : 1.0;
    const double r = c.radius * scale;  // px
    if (!finite(centre) || !std::isfinite(r) || !(r > 0.0) || r > kMaxCoordinate) return;
    // As few segments as keep the polygon within kCircleTolerance of the true rim: a 94 px
    // centre circle needs 68, not the 256 that 2 px per segment gave (each triangle costs the
    // rasteriser about a microsecond, whatever its size).
    const double step = 2.0 * std::acos(std::max(-1.0, 1.0 - kCircleTolerance / std::max(r, 1.0)));
    const int n = std::clamp(static_cast<int>(std::ceil(2.0 * std::numbers::pi / step)), 12, 256);
    std::vector<Vec2> rim(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      rim[static_cast<std::size_t>(i)] =
          px(c.centre + Vec2{c.radius * std::cos(a), c.radius * std::sin(a)});
    }
    for (int i = 0; i < n; ++i) {
      const Vec2 p = rim[static_cast<std::size_t>(i)];
      const Vec2 q = rim[static_cast<std::size_t>((i + 1) % n)];
      if (!(c.width > 0.0)) {
        triangle(centre, p, q, c.colour);
        continue;
      }
      // A ring: a band of quads straddling the rim, `width` px across.
      const double h = std::min(c.width, 1000.0) / 2;
      auto inner = [&](Vec2 v) {
        const double d = distance(v, centre);
        return d > h ? centre + (v - centre) * ((d - h) / d) : centre;
      };
      auto outer = [&](Vec2 v) {
        const double d = distance(v, centre);
        return d > 0 ? centre + (v - centre) * ((d + h) / d) : v;
      };
      quad(outer(p), outer(q), inner(q), inner(p), c.colour);
    }
  }

  void draw(const Text& t) {
    const Vec2 anchor = px(t.anchor);
    if (!finite(anchor) || !std::isfinite(t.height) || t.text.empty()) return;
    const double height = std::clamp(t.height, 1.0, 500.0);
    const std::string_view text = std::string_view(t.text).substr(0, kMaxTextChars);
    Text cut = t;  // placed as drawn: at most kMaxTextChars
    if (cut.text.size() > text.size()) cut.text.resize(text.size());
    const TextPlacement placed = placeText(cut, anchor);
    const double x = placed.origin.x, y = placed.origin.y;
    if (t.box) {
      const Rect& b = placed.box;
      quad({b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}, *t.box);
    }
    if (space_ == Space::Pixel || !clip_) {
      appendText(text, x, y, height, t.colour, out_);
      return;
    }
    glyphs_.clear();  // world text (labels) is cut to the clip like any other world item
    appendText(text, x, y, height, t.colour, glyphs_);
    auto at = [&](std::size_t i) { return Vec2{glyphs_[i].x, glyphs_[i].y}; };
    for (std::size_t i = 0; i + 2 < glyphs_.size(); i += 3) {
      triangle(at(i), at(i + 1), at(i + 2), t.colour);
    }
  }

  const View& view_;
  const std::optional<Rect>& clip_;
  std::vector<Vertex>& out_;
  std::vector<Vertex> glyphs_;
  Space space_ = Space::World;
};

}  // namespace

std::vector<std::array<Vec2, 3>> triangulate(const std::vector<Vec2>& polygon) {
  std::vector<Vec2> p;
  p.reserve(polygon.size());
  for (Vec2 v : polygon) {
    if (!finite(v)) return {};
    if (p.empty() || !(v == p.back())) p.push_back(v);
  }
  while (p.size() > 1 && p.front() == p.back()) p.pop_back();
  std::vector<std::array<Vec2, 3>> out;
  if (p.size() < 3) return out;
  const double area = signedArea(p);
  if (!(std::abs(area) > 1e-12)) return out;
  const double s = area > 0 ? 1.0 : -1.0;

  std::vector<std::size_t> idx(p.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  auto fanRest = [&] {
    for (std::size_t k = 1; k + 1 < idx.size(); ++k)
      out.push_back({p[idx[0]], p[idx[k]], p[idx[k + 1]]});
  };
  if (p.size() > kMaxEarClipPoints) {
    fanRest();
    return out;
  }
  while (idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      const Vec2 a = p[idx[(i + m - 1) % m]], b = p[idx[i]], c = p[idx[(i + 1) % m]];
      const double t = s * turn(a, b, c);
      if (t == 0.0) {  // collinear (or a zero-width spike): b adds no area
        idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
        clipped = true;
        break;
      }
      if (t < 0.0) continue;  // reflex corner
      bool ear = true;
      for (std::size_t j = 0; j < m && ear; ++j) {
        const Vec2 q = p[idx[j]];
        if (q == a || q == b || q == c) continue;
        ear = !inTriangle(q, a, b, c, s);
      }
      if (!ear) continue;
      out.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) {  // self-intersecting: no ear left
      fanRest();
      return out;
    }
  }
  if (idx.size() == 3 && turn(p[idx[0]], p[idx[1]], p[idx[2]]) != 0.0) fanRest();
  return out;
}

void tessellate(const Scene& scene, DrawList& list, std::size_t first, std::size_t last) {
  list.width = scene.width;
  list.height = scene.height;
  list.background = scene.background;
  list.triangles.clear();
  Tessellator t(scene, list.triangles);
  last = std::min(last, scene.items.size());
  for (std::size_t i = first; i < last; ++i) t.item(scene.items[i]);
}

DrawList tessellate(const Scene& scene) {
  DrawList list;
  tessellate(scene, list);
  return list;
}

}  // namespace vsss::render
