#pragma once
// Numbered PNG frames of a window of a recording plus a contact sheet, shared by `vsss render`,
// `vsss replay` and the scenario failure reports.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsss/render/frame.h"
#include "vsss/sim/recording.h"

namespace vsss::app {

struct FrameWindowOptions {
  int every = 1;               // draw every K-th tick, >= 1
  render::FrameOptions frame;  // size and overlays
  double trail = 2.0;          // s of past positions in the trails
  int sheet_frames = 16;       // frames on the contact sheet, >= 1
  bool progress = false;       // redraw a progress line on stderr
  // A snapshot index to mark (a failure): the frames are aligned so it is drawn, it is on the
  // contact sheet (evenly spaced frames around it) and its tile is marked.
  std::optional<std::size_t> mark;
  // Also the window as a video in any format ffmpeg knows (e.g. .mp4, .webm, .gif), through
  // Debian's ffmpeg. Without ffmpeg no video is written (FrameWindow::video_skipped): the frames
  // and the contact sheet are the window.
  std::string video;
};

struct FrameWindow {
  std::vector<std::string> frames;    // file names, in order, relative to the output directory
  std::vector<double> times;          // s, of each frame
  std::vector<std::size_t> indices;   // snapshot index of each frame
  std::string contact_sheet;          // path
  std::vector<std::size_t> sheet;     // snapshot index of each tile on the contact sheet
  std::string legend;                 // path of legend.png: what each mark and overlay means
  std::optional<std::size_t> marked;  // frame number of the marked snapshot
  bool video_skipped = false;         // a video was asked for but ffmpeg is not installed
};

// Throws std::invalid_argument for a video path ffmpeg would not make a video of here: one
// ending in .png (an animated PNG would need our own PNG writer; stb_image_write writes stills).
void checkVideoPath(const std::string& path);
// Whether ffmpeg is on the PATH.
bool ffmpegInstalled();

// Snapshot indices [first, last] of `rec` into `out` (created if missing) as frame_000000.png...,
// contact_sheet.png and legend.png. Throws std::invalid_argument for an empty or out-of-range
// window, an output that cannot be written, or a video path checkVideoPath refuses.
FrameWindow writeFrameWindow(const sim::Recording& rec, std::size_t first, std::size_t last,
                             const std::filesystem::path& out, const FrameWindowOptions& options);

// The snapshot indices whose times lie in [t0, t1] (one tick of slack at the recording's ends).
// Throws std::invalid_argument naming the recording's span when the window misses it.
std::pair<std::size_t, std::size_t> ticksBetween(const sim::Recording& rec, double t0, double t1);

}  // namespace vsss::app
