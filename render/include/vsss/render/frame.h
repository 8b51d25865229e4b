#pragma once
// Step one of drawing a frame: what happened at one tick (a snapshot, the teams' labels and,
// for the overlays, the recent past) becomes a Scene in field coordinates. No GL here.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vsss/render/scene.h"
#include "vsss/sim/field.h"
#include "vsss/sim/recording.h"
#include "vsss/sim/sim_config.h"

namespace vsss::render {

// Optional layers on top of the field, robots, ball, labels and header.
struct Overlays {
  bool ball_trail = false;
  bool robot_trails = false;
  bool targets = false;      // where each robot's skill is heading (Snapshot::targets)
  bool active_path = false;  // each team's active decision path, in a footer band
  static constexpr Overlays all() { return {true, true, true, true}; }
};

// Recent positions, oldest first, in m. A jump longer than a robot could travel in a tick (a
// placement) splits a trail.
struct Trails {
  std::vector<Vec2> ball;
  std::array<std::array<std::vector<Vec2>, sim::kRobotsPerTeam>, sim::kTeams> robots;
};

struct FrameInput {
  sim::Snapshot snapshot;
  std::array<sim::TeamLabels, sim::kTeams> labels;  // [index(team)]: roles, team_state, path
  Trails trails;
  // The half's running clock (s of play into it) and how long the referee's current command has
  // been in force (s). frameInput() works them out from the recording; without it (0, -1) the
  // header shows the command's own half time and no duration.
  double half_clock = 0.0;
  double command_age = -1.0;
};

struct FrameOptions {
  int width = 800;   // px
  int height = 700;  // px
  Overlays overlays;
  bool header = true;   // false for contact-sheet tiles, captioned instead
  bool legend = false;  // a band at the bottom saying what each mark and overlay is
  // The robot a failed expectation is about (a report's frames): ringed in palette::kSubject.
  std::optional<std::pair<sim::Team, int>> subject;
  double robot_size = sim::RobotModel{}.size;    // m, side of the square
  double ball_radius = sim::BallModel{}.radius;  // m
};

// Where the field lands in a frame: below the header band, above the footer band (shown with
// the active-path overlay), scaled to fit with walls and goals in view.
View frameView(const sim::FieldModel& field, const FrameOptions& options);

// The frame's scene. Tags name what each item shows ("ball", "robot blue 0", "label yellow 2",
// "header score", ...); docs/RENDER.md lists them.
Scene buildFrameScene(const FrameInput& input, const sim::FieldModel& field,
                      const FrameOptions& options);

// The ticks of the recording's referee commands, in order: what frameInput() searches for the
// current command's start. Callers drawing many frames compute it once.
std::vector<std::int64_t> refereeTicks(const sim::Recording& recording);

// Snapshot `index` of `recording` (clamped to the last one) with the labels in force at its tick,
// the positions of the preceding `trail_seconds` (s) as trails, the half's clock and the age of
// the referee's command. `referee_ticks`: refereeTicks(recording), or null to work it out here.
// Throws std::invalid_argument for a recording without snapshots.
FrameInput frameInput(const sim::Recording& recording, std::size_t index,
                      double trail_seconds = 2.0,
                      const std::vector<std::int64_t>* referee_ticks = nullptr);

// What a frame's marks and overlays mean, as a band of samples with captions inside `area`
// (pixels) of `scene`, with `text` px capitals. Items are tagged "legend ...".
void addLegend(Scene& scene, const Rect& area, double text);
// The height (px) addLegend needs at `width` px and `text` px capitals.
double legendHeight(double width, double text);
// The legend alone, `width` px wide: what a report shows next to its frames.
Scene buildLegendScene(int width = 800);

// "1st half", "2nd half", "overtime 1", "overtime 2", "shoot-out" (or "no half").
std::string halfName(sim::Half half);

}  // namespace vsss::render
