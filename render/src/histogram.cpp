#include "vsss/render/histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>

#include "vsss/render/backend.h"
#include "vsss/render/image.h"
#include "vsss/render/text.h"

namespace vsss::render {

namespace {

// matplotlib's default look: white paper, "tab:blue" bars, black axes.
constexpr Rgba kPaper{255, 255, 255};
constexpr Rgba kBar{31, 119, 180};
constexpr Rgba kBarEdge{20, 60, 100};
constexpr Rgba kCurve{214, 39, 40};
constexpr Rgba kInk{0, 0, 0};
constexpr Rgba kFrame{200, 200, 200};  // the legend's border
constexpr int kCurveSamples = 400;
constexpr double kMinSpan = 6.0;  // goals shown on the x axis at least, so one bar is not a wall

std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 9), v);
  return std::string(buffer) == "-0" ? "0" : buffer;
}

// The smallest of 1, 2, 2.5, 5 x 10^k that is at least `raw`.
double niceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * base >= raw * (1 - 1e-9)) return m * base;
  }
  return 10.0 * base;
}

// The smallest of 1, 2, 5 x 10^k (integers) that is at least `raw`.
std::int64_t integerStep(double raw) {
  std::int64_t step = 1;
  for (int i = 0; i < 54 && static_cast<double>(step) < raw; ++i) {
    step = i % 3 == 1 ? step / 2 * 5 : step * 2;  // 1, 2, 5, 10, 20, 50, ...
  }
  return step;
}

// Decimals that print every multiple of `step` exactly (0.25 -> 2, 0.05 -> 2, 2 -> 0).
int decimalsFor(double step) {
  for (int d = 0; d < 6; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6) return d;
  }
  return 6;
}

double normalPdf(double x, double mean, double sd) {
  const double z = (x - mean) / sd;
  return std::exp(-0.5 * z * z) / (sd * std::sqrt(2.0 * std::numbers::pi));
}

struct Layout {
  double unit;  // px per font unit
  double text() const { return 7.0 * unit; }
};

}  // namespace

GoalDifferenceStats goalDifferenceStats(const std::vector<int>& differences) {
  GoalDifferenceStats s;
  s.games = differences.size();
  if (differences.empty()) return s;
  double sum = 0.0;
  for (int d : differences) sum += d;
  s.mean = sum / static_cast<double>(differences.size());
  double squares = 0.0;
  for (int d : differences) squares += (d - s.mean) * (d - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(differences.size()));
  const auto [lo, hi] = std::minmax_element(differences.begin(), differences.end());
  if (*lo == *hi) s.sd = 0.0;  // exactly: rounding must not invent a spread
  return s;
}

Scene buildHistogramScene(const std::vector<int>& differences, const std::string& title, int width,
                          int height, const ReferenceDistribution* reference) {
  const GoalDifferenceStats stats = goalDifferenceStats(differences);
  std::map<int, std::size_t> counts;  // only the values that occur: any range stays cheap
  for (int d : differences) ++counts[d];

  Scene s;
  s.width = width;
  s.height = height;
  s.background = kPaper;
  const double k = std::min(width / 800.0, height / 600.0) * 2.0;
  const Layout L{std::max(1.0, std::round(std::isfinite(k) ? k : 1.0))};
  const double th = L.text(), u = L.unit;
  const double curve_w = 1.5 * u;  // px

  // Data ranges. x: half a goal beyond the extreme bars, at least kMinSpan wide.
  double xmin = -kMinSpan / 2, xmax = kMinSpan / 2;
  const bool has_reference = reference != nullptr && !reference->bins.empty();
  if (!counts.empty() || has_reference) {
    xmin = 1e300;
    xmax = -1e300;
    for (const auto& [d, c] : counts) {
      xmin = std::min(xmin, d - 0.5);
      xmax = std::max(xmax, d + 0.5);
    }
    if (has_reference) {
      for (const auto& [d, f] : reference->bins) {
        xmin = std::min(xmin, d - 0.5);
        xmax = std::max(xmax, d + 0.5);
      }
    }
    if (xmax - xmin < kMinSpan) {
      const double mid = (xmin + xmax) / 2;
      xmin = mid - kMinSpan / 2;
      xmax = mid + kMinSpan / 2;
    }
    const double margin = 0.04 * (xmax - xmin);
    xmin -= margin;
    xmax += margin;
  }
  const bool curve = stats.games > 0 && stats.sd > 0.0;
  double peak = 0.0;
  for (const auto& [d, c] : counts) {
    peak = std::max(peak, static_cast<double>(c) / static_cast<double>(stats.games));
  }
  if (curve) peak = std::max(peak, normalPdf(stats.mean, stats.mean, stats.sd));
  if (has_reference) {
    for (const auto& [d, f] : reference->bins) peak = std::max(peak, f);
  }
  // Head room for the values printed above the bars.
  const double ymax = peak > 0.0 ? peak * 1.15 : 1.0;
  const double ystep = niceStep(ymax / 6);
  const int ydecimals = decimalsFor(ystep);

  // Pixel layout: title on top, y tick labels left, x tick labels and axis label below.
  const int yticks = static_cast<int>(std::floor(ymax / ystep + 1e-9));  // above 0
  double ylabel_w = 0.0;
  for (int i = 0; i <= yticks; ++i) {
    ylabel_w = std::max(ylabel_w, textWidth(fixed(i * ystep, ydecimals), th));
  }
  const double tick = 3 * u;
  const Rect plot{8 * u + ylabel_w + 3 * u + tick, 8 * u + th + 12 * u + th + 6 * u, width - 12 * u,
                  height - (tick + 4 * u + th + 8 * u + th + 8 * u)};
  s.view = View::stretch({xmin, 0.0, xmax, ymax}, plot);
  const View& v = s.view;

  // Bars of relative frequency, one goal wide, centred on their difference.
  for (const auto& [d, c] : counts) {
    const double f = static_cast<double>(c) / static_cast<double>(stats.games);
    const std::string tag = std::to_string(d);
    const std::vector<Vec2> box{{d - 0.5, 0.0}, {d + 0.5, 0.0}, {d + 0.5, f}, {d - 0.5, f}};
    s.add(Fill{box, kBar}, Space::World, "bar " + tag);
    s.add(Stroke{box, kBarEdge, 1.0, true}, Space::World, "bar edge " + tag);
  }

  if (curve) {
    std::vector<Vec2> pts;
    for (int i = 0; i <= kCurveSamples; ++i) {
      const double x = xmin + (xmax - xmin) * i / kCurveSamples;
      pts.push_back({x, normalPdf(x, stats.mean, stats.sd)});  // bins are 1 goal wide
    }
    s.add(Stroke{pts, kCurve, curve_w, false, 6 * u, 4 * u}, Space::World, "normal curve");
  } else if (stats.games == 0) {
    s.add(Text{{(plot.x0 + plot.x1) / 2, (plot.y0 + plot.y1) / 2},
               "no games",
               kInk,
               th,
               Align::Centre,
               Align::Centre},
          Space::Pixel, "no games");
  }

  // The reference distribution: a black outline per difference at its frequency.
  if (has_reference) {
    for (const auto& [d, f] : reference->bins) {
      if (!(f > 0.0)) continue;
      const std::vector<Vec2> box{{d - 0.5, 0.0}, {d + 0.5, 0.0}, {d + 0.5, f}, {d - 0.5, f}};
      s.add(Stroke{box, kInk, 2.0 * u, true}, Space::World, "reference " + std::to_string(d));
    }
  }

  // Values above the bars, over the curve so it never hides them.
  for (const auto& [d, c] : counts) {
    const double f = static_cast<double>(c) / static_cast<double>(stats.games);
    const std::string tag = std::to_string(d);
    // The value above the bar at the plot's text size, with fewer digits when it must fit a
    // narrow bar ("0.320", ".32", "32%"); left out rather than shrunk to an unreadable size.
    const double bar_px = v.scale_x;
    std::string two = fixed(f, 2);
    if (two.rfind("0.", 0) == 0) two.erase(0, 1);
    for (const std::string& value : {fixed(f, 3), two, fixed(100 * f, 0) + "%"}) {
      if (textWidth(value, th) <= bar_px - 2) {
        const Vec2 top = v.toPixel({static_cast<double>(d), f});
        s.add(Text{top - Vec2{0, 3 * u}, value, kInk, th, Align::Centre, Align::End}, Space::Pixel,
              "bar value " + tag);
        break;
      }
    }
  }

  // Axes: a box round the plot, ticks outside it.
  s.add(Stroke{{{plot.x0, plot.y0}, {plot.x1, plot.y0}, {plot.x1, plot.y1}, {plot.x0, plot.y1}},
               kInk,
               1.0,
               true},
        Space::Pixel, "axes");
  for (int i = 0; i <= yticks; ++i) {
    const double y = i * ystep;
    const double py = v.toPixel({0.0, y}).y;
    s.add(Stroke{{{plot.x0 - tick, py}, {plot.x0, py}}, kInk, 1.0}, Space::Pixel, "y tick");
    s.add(
        Text{
            {plot.x0 - tick - 3 * u, py}, fixed(y, ydecimals), kInk, th, Align::End, Align::Centre},
        Space::Pixel, "y tick label " + fixed(y, ydecimals));
  }
  // Integer x ticks, as sparse as the labels need.
  const auto first = static_cast<std::int64_t>(std::ceil(xmin));
  const auto last = static_cast<std::int64_t>(std::floor(xmax));
  double label_w = 0.0;
  for (std::int64_t x : {first, last})
    label_w = std::max(label_w, textWidth(std::to_string(x), th));
  const std::int64_t xstep = integerStep((label_w + 6 * u) / v.scale_x);
  // The first multiple of xstep at or after `first` (division truncates towards zero).
  std::int64_t start = first / xstep * xstep;
  if (start < first) start += xstep;
  for (std::int64_t x = start; x <= last; x += xstep) {
    const double px = v.toPixel({static_cast<double>(x), 0.0}).x;
    s.add(Stroke{{{px, plot.y1}, {px, plot.y1 + tick}}, kInk, 1.0}, Space::Pixel, "x tick");
    s.add(Text{{px, plot.y1 + tick + 4 * u}, std::to_string(x), kInk, th, Align::Centre},
          Space::Pixel, "x tick label " + std::to_string(x));
  }
  s.add(Text{{(plot.x0 + plot.x1) / 2, plot.y1 + tick + 4 * u + th + 8 * u},
             "goal difference per game",
             kInk,
             th,
             Align::Centre},
        Space::Pixel, "x label");
  s.add(Text{{plot.x0, plot.y0 - 6 * u}, "relative frequency", kInk, th, Align::Start, Align::End},
        Space::Pixel, "y label");

  // Legend on a white box, in the top corner where the data stay lower.
  if (stats.games > 0) {
    const std::string fit =
        "normal fit: mean " + fixed(stats.mean, 3) + ", sd " + fixed(stats.sd, 3);
    const std::string games = std::to_string(stats.games) + " games";
    const std::string ref = has_reference ? reference->label : std::string();
    const double text_w = std::max({textWidth(games, th), curve ? textWidth(fit, th) : 0.0,
                                    has_reference ? textWidth(ref, th) : 0.0});
    const double box_w = 12 * u + 4 * u + text_w + 8 * u;
    const double box_h =
        6 * u + th + (curve ? 6 * u + th : 0.0) + (has_reference ? 6 * u + th : 0.0) + 6 * u;
    const double third = (xmax - xmin) / 3;
    auto highest = [&](double lo, double hi) {
      double m = 0.0;
      for (const auto& [d, c] : counts) {
        if (d + 0.5 >= lo && d - 0.5 <= hi) m = std::max(m, static_cast<double>(c));
      }
      return m;
    };
    const bool right = highest(xmax - third, xmax) <= highest(xmin, xmin + third);
    const double bx = right ? plot.x1 - 6 * u - box_w : plot.x0 + 6 * u;
    const double by = plot.y0 + 6 * u;
    s.add(Fill{{{bx, by}, {bx + box_w, by}, {bx + box_w, by + box_h}, {bx, by + box_h}}, kPaper},
          Space::Pixel, "legend");
    s.add(Stroke{{{bx, by}, {bx + box_w, by}, {bx + box_w, by + box_h}, {bx, by + box_h}},
                 kFrame,
                 1.0,
                 true},
          Space::Pixel, "legend");
    const double lx = bx + 4 * u;
    double ly = by + 6 * u;
    s.add(Fill{{{lx, ly}, {lx + 12 * u, ly}, {lx + 12 * u, ly + th}, {lx, ly + th}}, kBar},
          Space::Pixel, "legend bars");
    s.add(Text{{lx + 16 * u, ly}, games, kInk, th}, Space::Pixel, "legend bars");
    if (curve) {
      ly += th + 6 * u;
      s.add(Stroke{{{lx, ly + th / 2}, {lx + 12 * u, ly + th / 2}},
                   kCurve,
                   curve_w,
                   false,
                   3 * u,
                   2 * u},
            Space::Pixel, "legend curve");
      s.add(Text{{lx + 16 * u, ly}, fit, kInk, th}, Space::Pixel, "legend curve");
    }
    if (has_reference) {
      ly += th + 6 * u;
      s.add(Stroke{{{lx, ly}, {lx + 12 * u, ly}, {lx + 12 * u, ly + th}, {lx, ly + th}},
                   kInk,
                   2.0 * u,
                   true},
            Space::Pixel, "legend reference");
      s.add(Text{{lx + 16 * u, ly}, ref, kInk, th}, Space::Pixel, "legend reference");
    }
  }

  // The title, shrunk to the small font if it is too wide.
  const double title_h = textWidth(title, th) <= width - 16 * u ? th : 7.0;
  s.add(Text{{width / 2.0, 8 * u}, title, kInk, title_h, Align::Centre}, Space::Pixel, "title");
  return s;
}

void writeGoalDifferenceHistogram(const std::vector<int>& differences, const std::string& title,
                                  const std::string& png_path, int width, int height,
                                  const ReferenceDistribution* reference) {
  const auto backend = makeBackend();
  writePng(backend->draw(buildHistogramScene(differences, title, width, height, reference)),
           png_path);
}

}  // namespace vsss::render
