#pragma once
// A histogram of goal differences per game with the fitted normal curve, as a tournament report
// shows it: bars of relative frequency per integer difference with their values printed above,
// a dashed normal fit (mean, sd) scaled to the bars, optionally a reference distribution, tick
// labels and a title. Built as a Scene in data units (x: goal difference, y: relative frequency)
// and drawn by a Backend like any frame.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "vsss/render/scene.h"

namespace vsss::render {

struct GoalDifferenceStats {
  std::size_t games = 0;
  double mean = 0.0;  // goals; 0 without games
  // Maximum-likelihood (population) deviation, as a normal fit gives; 0 with fewer than two
  // distinct values, and then no curve is drawn.
  double sd = 0.0;
};

GoalDifferenceStats goalDifferenceStats(const std::vector<int>& differences);

// Another distribution to compare with (the paper's), drawn over the bars as black outlines of
// its relative frequency per difference.
struct ReferenceDistribution {
  std::string label;                         // e.g. "paper: 250 games"
  std::vector<std::pair<int, double>> bins;  // difference, relative frequency
};

// The plot's scene. Tags: "bar D", "bar value D", "normal curve", "reference D", "x tick label
// D", "legend ...", "title"... Every text is at least the plot's text size (14 px at 800x600).
Scene buildHistogramScene(const std::vector<int>& differences, const std::string& title,
                          int width = 800, int height = 600,
                          const ReferenceDistribution* reference = nullptr);

// Draws the plot with the default backend and writes it as a PNG. Throws std::runtime_error if
// the file cannot be written, std::invalid_argument for an unusable size.
void writeGoalDifferenceHistogram(const std::vector<int>& differences, const std::string& title,
                                  const std::string& png_path, int width = 800, int height = 600,
                                  const ReferenceDistribution* reference = nullptr);

}  // namespace vsss::render
