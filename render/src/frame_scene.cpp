// Builds a frame's scene: the backdrop (field, header and footer bands, legend), then trails,
// targets, robots, ball and labels cut to the field's view, then the header and footer texts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "vsss/render/frame.h"
#include "vsss/render/palette.h"
#include "vsss/render/text.h"

namespace vsss::render {

namespace {

using sim::Team;

constexpr double kFieldMargin = 0.03;  // m of background around the walls
constexpr double kTrailJump = 0.3;     // m between two samples: a teleport, not a path
constexpr int kTrailShades = 8;        // a trail fades in this many steps towards the present
constexpr double kMarkRadius = 0.008;  // m, penalty and centre marks
constexpr double kCrossArm = 0.015;    // m, half the span of a free-ball mark or a target cross
constexpr int kHeaderRows = 3;
constexpr int kFooterRows = 2;
constexpr int kMaxLegendWidth = 4096;  // px
// m/s along the heading below which a robot counts as driving backwards (its arrow is drawn):
// well above the few mm/s a robot standing still jitters by.
constexpr double kBackwardsSpeed = 0.05;
constexpr double kArrowSeconds = 0.25;  // s: a velocity arrow is as long as 0.25 s of travel

// Text and line sizes grow with the frame: 2 font units per px-unit at 800x700.
struct Metrics {
  double unit = 2.0;                          // px per font unit, a whole number >= 1
  double text() const { return 7.0 * unit; }  // px, cap height
  double row() const { return 12.0 * unit; }  // px between text rows
  double pad() const { return 5.0 * unit; }   // px inside a band
  // px, a band of `rows` rows of text
  double band(int rows) const { return 2 * pad() + (rows - 1) * row() + text(); }
  double line() const { return unit; }  // px, field lines
};

Metrics metricsFor(const FrameOptions& o) {
  const double k = std::min(o.width / 800.0, o.height / 700.0) * 2.0;
  return {std::max(1.0, std::round(std::isfinite(k) ? k : 1.0))};
}

// px at the bottom of a frame for the legend band (0 without it).
double legendBand(const FrameOptions& o, const Metrics& m) {
  return o.legend ? legendHeight(o.width - 2 * m.pad(), m.text()) + 2 * m.pad() : 0.0;
}

std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

std::string teamName(Team t) {
  return std::string(sim::toString(t));
}

std::string refereeText(const sim::RefereeCommand& c) {
  std::string s(sim::toString(c.foul));
  if (c.team) s += " " + teamName(*c.team);
  if (c.quadrant != sim::Quadrant::None) s += " " + std::string(sim::toString(c.quadrant));
  return s;
}

// Shortens `text` with "..." until it is at most `width` px wide.
std::string fitText(std::string text, double height, double width) {
  // No glyph advances less than 3 font units: longer prefixes cannot fit, so a huge label from a
  // bad file costs no more than a short one.
  const double most = std::max(0.0, width / (3.0 * height / 7.0)) + 1;
  const bool cut = static_cast<double>(text.size()) > most;
  if (cut) text.resize(static_cast<std::size_t>(most));
  if (!cut && textWidth(text, height) <= width) return text;
  while (!text.empty() && textWidth(text + "...", height) > width) text.pop_back();
  return text + "...";
}

// Shortens `text` from the front ("... " and its end) until it is at most `width` px wide: a
// decision path's last steps (the active leaf and its result) are the ones that matter.
std::string fitTail(const std::string& text, double height, double width) {
  if (textWidth(text, height) <= width) return text;
  // As in fitText: no glyph advances less than 3 font units.
  const auto most = static_cast<std::size_t>(std::max(0.0, width / (3.0 * height / 7.0)) + 1);
  std::string tail = text.size() > most ? text.substr(text.size() - most) : text;
  while (!tail.empty() && textWidth("..." + tail, height) > width) tail.erase(0, 1);
  return "..." + tail;
}

// "A > A > B" as "A > B": a SubTree and its tree's root carry the same name.
std::string collapseRepeats(const std::string& path) {
  const std::string sep = " > ";
  std::string out, last;
  for (std::size_t at = 0; at <= path.size();) {
    std::size_t next = path.find(sep, at);
    if (next == std::string::npos) next = path.size();
    const std::string step = path.substr(at, next - at);
    // The last step carries ": RESULT"; compare names without it.
    const std::string name = step.substr(0, step.find(": "));
    if (out.empty() || name != last) {
      out += (out.empty() ? "" : sep) + step;
    } else if (step.size() > name.size()) {
      out += step.substr(name.size());  // keep the result of a repeated last step
    }
    last = name;
    at = next + sep.size();
  }
  return out;
}

class FrameBuilder {
 public:
  FrameBuilder(const FrameInput& in, const sim::FieldModel& f, const FrameOptions& o)
      : in_(in), f_(f), o_(o), m_(metricsFor(o)) {
    scene_.width = o.width;
    scene_.height = o.height;
    scene_.background = palette::kWall;  // see field()
    scene_.view = frameView(f, o);
  }

  Scene build() {
    // The backdrop first (field, bands, legend: the same in every frame of a window), then what
    // moves. World items are cut to the field's view, so the bands stay on top of them.
    field();
    const double top = o_.header ? m_.band(kHeaderRows) : 0.0;
    const double legend_top = o_.height - legendBand(o_, m_);
    const double bottom = legend_top - (o_.overlays.active_path ? m_.band(kFooterRows) : 0.0);
    const double w = o_.width;
    if (o_.header) band(0, top, "header");
    if (o_.overlays.active_path) band(bottom, legend_top, "footer");
    if (o_.legend) {
      band(legend_top, o_.height, "legend");
      addLegend(scene_, {m_.pad(), legend_top + m_.pad(), w - m_.pad(), o_.height - m_.pad()},
                m_.text());
    }
    scene_.backdrop = scene_.items.size();
    scene_.world_clip = Rect{0.0, top, w, std::max(top, bottom)};

    if (o_.overlays.ball_trail) trail(in_.trails.ball, palette::kBall, "trail ball");
    if (o_.overlays.robot_trails) {
      for (Team t : {Team::Blue, Team::Yellow}) {
        for (int id = 0; id < sim::kRobotsPerTeam; ++id) {
          trail(in_.trails.robots[sim::index(t)][id], palette::team(t), "trail " + name(t, id));
        }
      }
    }
    if (o_.overlays.targets) targets();
    for (Team t : {Team::Blue, Team::Yellow}) {
      for (int id = 0; id < sim::kRobotsPerTeam; ++id) robot(t, id);
    }
    for (Team t : {Team::Blue, Team::Yellow}) {
      for (int id = 0; id < sim::kRobotsPerTeam; ++id) backwardsArrow(t, id);
    }
    if (o_.subject) subjectRing(o_.subject->first, o_.subject->second);
    ball();
    labels();
    if (o_.header) header();
    if (o_.overlays.active_path) footer(bottom);
    return std::move(scene_);
  }

 private:
  static std::string name(Team t, int id) { return teamName(t) + " " + std::to_string(id); }
  const sim::WorldState& world() const { return in_.snapshot.world; }

  void add(Shape s, std::string tag) { scene_.add(std::move(s), Space::World, std::move(tag)); }
  // A full-width band of the background colour from y0 to y1 px.
  void band(double y0, double y1, std::string tag) {
    const double w = o_.width;
    addPx(Fill{{{0, y0}, {w, y0}, {w, y1}, {0, y1}}, palette::kBackground}, std::move(tag));
  }
  void addPx(Shape s, std::string tag) { scene_.add(std::move(s), Space::Pixel, std::move(tag)); }
  void line(Vec2 a, Vec2 b, std::string tag, double width) {
    add(Stroke{{a, b}, palette::kLine, width}, std::move(tag));
  }
  void cross(Vec2 c, Rgba colour, double width, const std::string& tag) {
    const double k = kCrossArm;
    add(Stroke{{c + Vec2{-k, -k}, c + Vec2{k, k}}, colour, width}, tag);
    add(Stroke{{c + Vec2{-k, k}, c + Vec2{k, -k}}, colour, width}, tag);
  }

  void field() {
    const double hx = f_.halfLength(), hy = f_.halfWidth(), gy = f_.goal_width / 2;
    const double gx = hx + f_.goal_depth, wt = f_.wall_thickness;
    // The scene's background is the wall colour and the margin outside the walls is painted
    // over it in four strips: the same picture as a wall rectangle over a dark background, with
    // most of a frame's pixels filled once fewer (bench_render).
    const Vec2 a = scene_.view.toPixel({-gx - wt, hy + wt}),
               b = scene_.view.toPixel({gx + wt, -hy - wt});
    const double w = o_.width, h = o_.height;
    for (const Rect& r :
         {Rect{0, 0, w, a.y}, Rect{0, b.y, w, h}, Rect{0, a.y, a.x, b.y}, Rect{b.x, a.y, w, b.y}}) {
      if (r.width() <= 0 || r.height() <= 0) continue;
      addPx(Fill{{{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}, palette::kBackground},
            "margin");
    }
    add(Fill{f_.boundary(), palette::kField}, "field");
    // Each goal pocket is tinted with the colour of the team defending it.
    for (sim::Side side : {sim::Side::Left, sim::Side::Right}) {
      const double s = sim::sign(side);
      const Team defender =
          side == sim::Side::Left ? world().left_team : sim::other(world().left_team);
      const std::string which = side == sim::Side::Left ? "left" : "right";
      add(Fill{{{s * hx, -gy}, {s * gx, -gy}, {s * gx, gy}, {s * hx, gy}},
               withAlpha(palette::team(defender), 70)},
          "goal " + which);
    }
    const double lw = m_.line();
    add(Stroke{f_.boundary(), palette::kLine, lw, true}, "line boundary");
    line({0.0, -hy}, {0.0, hy}, "line centre", lw);
    add(Circle{{0.0, 0.0}, f_.centre_circle_radius, palette::kLine, lw}, "centre circle");
    add(Circle{{0.0, 0.0}, kMarkRadius, palette::kLine}, "centre mark");
    const double ax = hx - f_.goal_area_depth, ay = f_.goal_area_width / 2;
    for (sim::Side side : {sim::Side::Left, sim::Side::Right}) {
      const double s = sim::sign(side);
      const std::string which = side == sim::Side::Left ? "left" : "right";
      line({s * hx, -gy}, {s * hx, gy}, "goal line " + which, std::max(1.0, lw / 2));
      add(Stroke{{{s * hx, -ay}, {s * ax, -ay}, {s * ax, ay}, {s * hx, ay}}, palette::kLine, lw},
          "goal area " + which);
      add(Circle{f_.penaltyMark(side), kMarkRadius, palette::kLine}, "penalty mark " + which);
    }
    for (sim::Quadrant q :
         {sim::Quadrant::Q1, sim::Quadrant::Q2, sim::Quadrant::Q3, sim::Quadrant::Q4}) {
      cross(f_.freeBallMark(q), palette::kLine, lw,
            "free-ball mark " + std::string(sim::toString(q)));
    }
  }

  // Older parts are fainter: the trail is cut into shades of rising opacity.
  void trail(const std::vector<Vec2>& points, Rgba colour, const std::string& tag) {
    if (points.size() < 2) return;
    std::vector<std::vector<Vec2>> pieces{{points.front()}};
    for (std::size_t i = 1; i < points.size(); ++i) {
      if (distance(points[i - 1], points[i]) > kTrailJump) pieces.push_back({});
      pieces.back().push_back(points[i]);
    }
    const double n = static_cast<double>(points.size() - 1);
    std::size_t seen = 0;  // points before the current piece
    for (const auto& piece : pieces) {
      for (std::size_t i = 0; i + 1 < piece.size();) {
        const auto shade = static_cast<int>((static_cast<double>(seen + i) / n) * kTrailShades);
        std::size_t j = i + 1;  // extend while the shade stays the same
        while (j + 1 < piece.size() &&
               static_cast<int>((static_cast<double>(seen + j) / n) * kTrailShades) == shade) {
          ++j;
        }
        const auto alpha = static_cast<std::uint8_t>(40 + (200 - 40) * (shade + 1) / kTrailShades);
        add(Stroke{std::vector<Vec2>(piece.begin() + static_cast<std::ptrdiff_t>(i),
                                     piece.begin() + static_cast<std::ptrdiff_t>(j) + 1),
                   withAlpha(colour, alpha), 2.0 * m_.line()},
            tag);
        i = j;
      }
      seen += piece.size();
    }
  }

  void targets() {
    for (Team t : {Team::Blue, Team::Yellow}) {
      for (int id = 0; id < sim::kRobotsPerTeam; ++id) {
        const auto& target = in_.snapshot.targets[sim::index(t)][id];
        if (!target) continue;
        const std::string tag = "target " + name(t, id);
        const Rgba c = withAlpha(palette::teamText(t), 200);
        add(Stroke{{world().robot(t, id).pose.position, *target},
                   c,
                   m_.line(),
                   false,
                   4.0 * m_.line(),
                   3.0 * m_.line()},
            tag);
        cross(*target, c, m_.line() * 1.5, tag);
      }
    }
  }

  void robot(Team t, int id) {
    const auto& r = world().robot(t, id);
    const double s = o_.robot_size;
    const Vec2 p = r.pose.position;
    const double a = r.pose.heading;
    // Robot frame: x forward. Corners counter-clockwise from the front-left.
    auto at = [&](double x, double y) { return p + sim::rotate({x * s, y * s}, a); };
    const std::vector<Vec2> body{at(0.5, 0.5), at(-0.5, 0.5), at(-0.5, -0.5), at(0.5, -0.5)};
    const Rgba colour = r.enabled ? palette::team(t) : palette::disabled(palette::team(t));
    const Rgba patch = r.enabled ? palette::id(id) : palette::disabled(palette::id(id));
    add(Fill{body, colour}, "robot " + name(t, id));
    add(Stroke{body, palette::kRobotEdge, 1.0, true}, "robot edge " + name(t, id));
    // The id patch sits on the back half, so the team colour shows at the front corners.
    add(Fill{{at(-0.05, 0.2), at(-0.45, 0.2), at(-0.45, -0.2), at(-0.05, -0.2)}, patch},
        "id " + name(t, id));
    add(Stroke{{at(0.0, 0.0), at(0.5, 0.0)}, palette::kHeading, 1.5 * m_.line()},
        "heading " + name(t, id));
  }

  void ball() {
    const Vec2 b = world().ball.position;
    add(Circle{b, o_.ball_radius, palette::kBall}, "ball");
    add(Circle{b, o_.ball_radius, palette::kBallEdge, 1.0}, "ball edge");
  }

  // A ring around the robot the failed expectation is about.
  void subjectRing(Team t, int id) {
    if (id < 0 || id >= sim::kRobotsPerTeam) return;
    add(Circle{world().robot(t, id).pose.position, o_.robot_size * 0.95, palette::kSubject,
               3.0 * m_.line()},
        "subject " + name(t, id));
  }

  // An arrow along the velocity of a robot moving against its heading: the heading mark alone
  // would say it drives the other way.
  void backwardsArrow(Team t, int id) {
    const auto& r = world().robot(t, id);
    const Vec2 v = r.velocity;
    const Vec2 forward{std::cos(r.pose.heading), std::sin(r.pose.heading)};
    if (!r.enabled || !(v.x * forward.x + v.y * forward.y < -kBackwardsSpeed)) return;
    const double speed = std::sqrt(v.x * v.x + v.y * v.y);
    const Vec2 dir = v / speed;
    const Vec2 from = r.pose.position + dir * (o_.robot_size / 2);
    const Vec2 tip = from + dir * std::max(o_.robot_size, speed * kArrowSeconds);
    const double head = o_.robot_size * 0.4;
    const Vec2 side{-dir.y * head * 0.6, dir.x * head * 0.6};
    const std::string tag = "backwards " + name(t, id);
    const double w = 2.0 * m_.line();
    add(Stroke{{from, tip}, palette::kBackwards, w}, tag);
    add(Stroke{{tip - dir * head + side, tip, tip - dir * head - side}, palette::kBackwards, w},
        tag);
  }

  // Each robot's label: below it when there is room, else at the first of a ring of places
  // around it that overlaps no label placed before, no robot and no band, with a leader line
  // back to the robot (greedy, blue 0..2 then yellow 0..2).
  void labels() {
    const View& view = scene_.view;
    const Rect clip = *scene_.world_clip;
    std::vector<Rect> robots, placed;
    for (Team t : {Team::Blue, Team::Yellow}) {
      for (int id = 0; id < sim::kRobotsPerTeam; ++id) {
        const Vec2 c = view.toPixel(world().robot(t, id).pose.position);
        const double h = o_.robot_size * 0.71 * view.scale_x;  // half the diagonal, px
        robots.push_back({c.x - h, c.y - h, c.x + h, c.y + h});
      }
    }
    constexpr double kGap = 2.0;  // px kept between two labels (rounding to whole px included)
    auto overlaps = [](const Rect& a, const Rect& b, double gap) {
      return a.x0 < b.x1 + gap && b.x0 < a.x1 + gap && a.y0 < b.y1 + gap && b.y0 < a.y1 + gap;
    };
    auto inside = [&](const Rect& b) {
      return b.x0 >= clip.x0 && b.x1 <= clip.x1 && b.y0 >= clip.y0 && b.y1 <= clip.y1;
    };
    for (Team t : {Team::Blue, Team::Yellow}) {
      for (int id = 0; id < sim::kRobotsPerTeam; ++id) {
        const auto& r = world().robot(t, id);
        const std::string& role = in_.labels[sim::index(t)].robots[id];
        Text text{{},
                  std::to_string(id) + (role.empty() ? "" : ": " + role),
                  palette::teamText(t),
                  m_.text(),
                  Align::Centre,
                  Align::Start,
                  palette::kLabelBox};
        const Vec2 c = view.toPixel(r.pose.position);
        const double d = o_.robot_size * 0.75 * view.scale_x;  // px from the centre
        const TextPlacement probe = placeText(text, {0, 0});
        const double bw = probe.box.width(), bh = probe.box.height();
        // Candidate top-centre anchors, nearest first: below (the default), above, right,
        // left, then the diagonals, then the same twice and three times as far.
        std::vector<Vec2> candidates;
        for (double k : {1.0, 2.0, 3.0}) {
          const double e = d * k, pad = probe.origin.y - probe.box.y0;
          candidates.push_back({c.x, c.y + e + pad});
          candidates.push_back({c.x, c.y - e - bh + pad});
          candidates.push_back({c.x + e + bw / 2, c.y - bh / 2 + pad});
          candidates.push_back({c.x - e - bw / 2, c.y - bh / 2 + pad});
          candidates.push_back({c.x + e + bw / 2, c.y + e + pad});
          candidates.push_back({c.x - e - bw / 2, c.y + e + pad});
          candidates.push_back({c.x + e + bw / 2, c.y - e - bh + pad});
          candidates.push_back({c.x - e - bw / 2, c.y - e - bh + pad});
        }
        std::size_t best = candidates.size();
        for (int strict = 1; strict >= 0 && best == candidates.size(); --strict) {
          for (std::size_t i = 0; i < candidates.size(); ++i) {
            const Rect box = placeText(text, candidates[i]).box;
            bool free = inside(box);
            for (const Rect& p : placed) free = free && !overlaps(box, p, kGap);
            if (strict) {
              for (const Rect& b : robots) free = free && !overlaps(box, b, 0.0);
            }
            if (free) {
              best = i;
              break;
            }
          }
        }
        if (best == candidates.size()) best = 0;  // nowhere free: the default place
        const TextPlacement at = placeText(text, candidates[best]);
        placed.push_back(at.box);
        if (best != 0) {
          // From the robot's edge to the nearest point of the label's box.
          const Vec2 near{std::clamp(c.x, at.box.x0, at.box.x1),
                          std::clamp(c.y, at.box.y0, at.box.y1)};
          addPx(Stroke{{c, near}, withAlpha(palette::teamText(t), 200), m_.line()},
                "leader " + name(t, id));
        }
        // The anchor in metres at the placed whole-pixel spot.
        text.anchor = view.toWorld(candidates[best]);
        text.horizontal = Align::Centre;
        add(std::move(text), "label " + name(t, id));
      }
    }
  }

  // Row 1: the half and its clock | score | match time; row 2: the referee's command and how
  // long it has lasted; row 3: each team's end and state, the team defending the left goal on
  // the left. Texts are cut to their share of the width.
  void header() {
    const double w = o_.width, x0 = m_.pad(), x1 = w - m_.pad();
    const double third = w / 3 - 2 * m_.pad(), half = w / 2 - 2 * m_.pad();
    auto text = [&](int row, double x, Align align, double width, const std::string& s, Rgba colour,
                    std::string tag) {
      const Vec2 at{x, m_.pad() + row * m_.row()};
      addPx(Text{at, fitText(s, m_.text(), width), colour, m_.text(), align}, std::move(tag));
    };
    const auto& c = in_.snapshot.command;
    const Team left = world().left_team, right = sim::other(left);
    const double clock = in_.command_age >= 0.0 ? in_.half_clock : c.half_time;
    text(0, x0, Align::Start, third, halfName(c.half) + " " + format("%.1f", clock) + " s",
         palette::kText, "header half");
    text(0, w / 2, Align::Centre, third,
         teamName(left) + " " + std::to_string(world().score.of(left)) + " - " +
             std::to_string(world().score.of(right)) + " " + teamName(right),
         palette::kText, "header score");
    text(0, x1, Align::End, third, "t " + format("%.2f", world().time) + " s", palette::kText,
         "header time");
    const std::string age =
        in_.command_age >= 0.0 ? " for " + format("%.1f", in_.command_age) + " s" : "";
    text(1, w / 2, Align::Centre, w - 2 * m_.pad(), "referee: " + refereeText(c) + age,
         palette::kText, "header referee");
    auto state = [&](Team t) {
      const std::string& s = in_.labels[sim::index(t)].team_state;
      return teamName(t) + " defends " + (t == left ? "left" : "right") + ": " +
             (s.empty() ? "-" : s);
    };
    text(2, x0, Align::Start, half, "< " + state(left), palette::teamText(left),
         "header state " + teamName(left));
    text(2, x1, Align::End, half, state(right) + " >", palette::teamText(right),
         "header state " + teamName(right));
  }

  // The active paths, in the footer band that starts at `top` px.
  void footer(double top) {
    const double w = o_.width;
    double y = top + m_.pad();
    for (Team t : {Team::Blue, Team::Yellow}) {
      const std::string path = collapseRepeats(in_.labels[sim::index(t)].active_path);
      const std::string head = teamName(t) + " path: ";
      const double room = w - 2 * m_.pad() - textWidth(head, m_.text());
      addPx(Text{{m_.pad(), y},
                 head + (path.empty() ? "-" : fitTail(path, m_.text(), room)),
                 palette::teamText(t),
                 m_.text()},
            "path " + teamName(t));
      y += m_.row();
    }
  }

  const FrameInput& in_;
  const sim::FieldModel& f_;
  const FrameOptions& o_;
  Metrics m_;
  Scene scene_;
};

// One legend entry: a sample drawn in a square of `size` px at `at` (top-left), then a caption.
struct LegendEntry {
  std::string caption;
  void (*sample)(Scene&, Vec2 at, double size);
};

void legendLine(Scene& s, Vec2 a, Vec2 b, Rgba c, double w, double dash = 0, double gap = 0) {
  s.add(Stroke{{a, b}, c, w, false, dash, gap}, Space::Pixel, "legend sample");
}

void legendCross(Scene& s, Vec2 c, double k, Rgba colour, double w) {
  legendLine(s, c + Vec2{-k, -k}, c + Vec2{k, k}, colour, w);
  legendLine(s, c + Vec2{-k, k}, c + Vec2{k, -k}, colour, w);
}

void legendRobot(Scene& s, Vec2 at, double size, bool enabled) {
  const double u = size / 14.0;
  auto colour = [&](Rgba c) { return enabled ? c : palette::disabled(c); };
  const Vec2 c = at + Vec2{size / 2, size / 2};
  auto box = [&](double x0, double y0, double x1, double y1, Rgba col) {
    s.add(Fill{{c + Vec2{x0, y0}, c + Vec2{x1, y0}, c + Vec2{x1, y1}, c + Vec2{x0, y1}}, col},
          Space::Pixel, "legend sample");
  };
  box(-7 * u, -7 * u, 7 * u, 7 * u, colour(palette::kBlue));
  box(-6 * u, -3 * u, -1 * u, 3 * u, colour(palette::id(0)));
  legendLine(s, c, c + Vec2{7 * u, 0}, palette::kHeading, 2 * u);
}

const std::vector<LegendEntry>& legendEntries() {
  static const std::vector<LegendEntry> entries{
      {"ball",
       [](Scene& s, Vec2 at, double size) {
         s.add(Circle{at + Vec2{size / 2, size / 2}, size * 0.3, palette::kBall}, Space::Pixel,
               "legend sample");
       }},
      {"robot: team colour, id patch, heading",
       [](Scene& s, Vec2 at, double size) { legendRobot(s, at, size, true); }},
      {"id 0 red, 1 green, 2 magenta",
       [](Scene& s, Vec2 at, double size) {
         for (int id = 0; id < 3; ++id) {
           const double x = at.x + id * size / 3, w = size / 3 - 1;
           s.add(Fill{{{x, at.y + size * 0.25},
                       {x + w, at.y + size * 0.25},
                       {x + w, at.y + size * 0.75},
                       {x, at.y + size * 0.75}},
                      palette::id(id)},
                 Space::Pixel, "legend sample");
         }
       }},
      {"switched off", [](Scene& s, Vec2 at, double size) { legendRobot(s, at, size, false); }},
      {"robot's target (dashed from the robot)",
       [](Scene& s, Vec2 at, double size) {
         const Rgba c = withAlpha(palette::kBlueText, 200);
         legendLine(s, at + Vec2{0, size}, at + Vec2{size * 0.7, size * 0.3}, c, size / 14,
                    4 * size / 14, 3 * size / 14);
         legendCross(s, at + Vec2{size * 0.7, size * 0.3}, size * 0.25, c, 1.5 * size / 14);
       }},
      {"trail: last seconds, fading",
       [](Scene& s, Vec2 at, double size) {
         for (int k = 0; k < 4; ++k) {
           const auto alpha = static_cast<std::uint8_t>(60 + 45 * k);
           legendLine(s, at + Vec2{k * size / 4, size * (0.8 - 0.15 * k)},
                      at + Vec2{(k + 1) * size / 4, size * (0.65 - 0.15 * k)},
                      withAlpha(palette::kYellow, alpha), size / 7);
         }
       }},
      {"failed expectation's robot",
       [](Scene& s, Vec2 at, double size) {
         legendRobot(s, at + Vec2{size * 0.2, size * 0.2}, size * 0.6, true);
         s.add(Circle{at + Vec2{size / 2, size / 2}, size * 0.48, palette::kSubject, size / 7},
               Space::Pixel, "legend sample");
       }},
      {"driving backwards: velocity arrow",
       [](Scene& s, Vec2 at, double size) {
         const double y = size / 2, w = size / 7;
         legendLine(s, at + Vec2{size, y}, at + Vec2{0, y}, palette::kBackwards, w);
         legendLine(s, at + Vec2{size * 0.35, y - size * 0.25}, at + Vec2{0, y},
                    palette::kBackwards, w);
         legendLine(s, at + Vec2{size * 0.35, y + size * 0.25}, at + Vec2{0, y},
                    palette::kBackwards, w);
       }},
      {"free-ball mark",
       [](Scene& s, Vec2 at, double size) {
         legendCross(s, at + Vec2{size / 2, size / 2}, size * 0.3, palette::kLine, size / 14);
       }},
      {"penalty / centre mark",
       [](Scene& s, Vec2 at, double size) {
         s.add(Circle{at + Vec2{size / 2, size / 2}, size * 0.15, palette::kLine}, Space::Pixel,
               "legend sample");
       }},
      {"goal, tinted by its defender",
       [](Scene& s, Vec2 at, double size) {
         s.add(Fill{{at, at + Vec2{size, 0}, at + Vec2{size, size}, at + Vec2{0, size}},
                    withAlpha(palette::kYellow, 70)},
               Space::Pixel, "legend sample");
         legendLine(s, at, at + Vec2{0, size}, palette::kLine, size / 14);
       }},
  };
  return entries;
}

// Where each entry goes: rows filled left to right. Returns the entries' top-left corners.
std::vector<Vec2> legendLayout(double width, double text, double* height) {
  const double size = text * 1.5, gap = text, row = size + text * 0.6;
  std::vector<Vec2> at;
  double x = 0, y = 0;
  for (const auto& e : legendEntries()) {
    const double w = size + text * 0.6 + textWidth(e.caption, text);
    if (x > 0 && x + w > width) {
      x = 0;
      y += row;
    }
    at.push_back({x, y});
    x += w + gap;
  }
  if (height) *height = y + size;
  return at;
}

}  // namespace

std::string halfName(sim::Half half) {
  switch (half) {
    case sim::Half::First:
      return "1st half";
    case sim::Half::Second:
      return "2nd half";
    case sim::Half::OvertimeFirst:
      return "overtime 1";
    case sim::Half::OvertimeSecond:
      return "overtime 2";
    case sim::Half::PenaltyShootouts:
      return "shoot-out";
    case sim::Half::None:
      break;
  }
  return "no half";
}

double legendHeight(double width, double text) {
  double h = 0;
  (void)legendLayout(width, text, &h);
  return h;
}

void addLegend(Scene& scene, const Rect& area, double text) {
  const double size = text * 1.5;
  const auto at = legendLayout(area.width(), text, nullptr);
  const auto& entries = legendEntries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Vec2 o{area.x0 + at[i].x, area.y0 + at[i].y};
    entries[i].sample(scene, o, size);
    scene.add(Text{o + Vec2{size + text * 0.6, size / 2}, entries[i].caption, palette::kText, text,
                   Align::Start, Align::Centre},
              Space::Pixel, "legend " + entries[i].caption);
  }
}

Scene buildLegendScene(int width) {
  constexpr double kText = 14.0, kPad = 10.0;  // px
  width = std::clamp(width, 64, kMaxLegendWidth);
  Scene s;
  s.width = width;
  s.height = static_cast<int>(std::ceil(legendHeight(width - 2 * kPad, kText) + 2 * kPad));
  s.background = palette::kBackground;
  addLegend(s, {kPad, kPad, width - kPad, s.height - kPad}, kText);
  return s;
}

View frameView(const sim::FieldModel& f, const FrameOptions& o) {
  const Metrics m = metricsFor(o);
  const double top = o.header ? m.band(kHeaderRows) : 0.0;
  const double bottom =
      o.height - (o.overlays.active_path ? m.band(kFooterRows) : 0.0) - legendBand(o, m);
  const double hx = f.halfLength() + f.goal_depth + f.wall_thickness + kFieldMargin;
  const double hy = f.halfWidth() + f.wall_thickness + kFieldMargin;
  return View::fit({-hx, -hy, hx, hy}, {0.0, top, static_cast<double>(o.width), bottom});
}

Scene buildFrameScene(const FrameInput& input, const sim::FieldModel& field,
                      const FrameOptions& options) {
  return FrameBuilder(input, field, options).build();
}

}  // namespace vsss::render
