// vsss render: frames of a recording as numbered PNG files plus a contact sheet and a legend,
// and optionally a video, drawn off-screen (no display, no GPU).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/frames.h"
#include "vsss/app/input.h"
#include "vsss/app/output_dir.h"
#include "vsss/render/frame.h"
#include "vsss/sim/recording.h"

namespace vsss::app {
namespace {

constexpr int kMinSide = 64;        // px; smaller frames have no room for the header
constexpr int kMaxSide = 4096;      // px
constexpr int kMaxSheet = 64;       // frames on a contact sheet
constexpr double kMaxTrail = 60.0;  // s
constexpr long kMaxFrames = 36000;  // a whole 10-minute game at 60 Hz, frame by frame

// "800x700" -> {800, 700}; anything else is a usage error.
std::pair<int, int> parseSize(const std::string& text) {
  const auto bad = [&] {
    return UsageError("--size '" + text + "' is not WxH with each side in " +
                      std::to_string(kMinSide) + ".." + std::to_string(kMaxSide) + " px");
  };
  const auto x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == text.size() || x > 5 || text.size() - x > 6) {
    throw bad();
  }
  const auto number = [&](const std::string& digits) {
    if (digits.find_first_not_of("0123456789") != std::string::npos) throw bad();
    const int v = std::stoi(digits);  // at most 5 digits: cannot overflow
    if (v < kMinSide || v > kMaxSide) throw bad();
    return v;
  };
  return {number(text.substr(0, x)), number(text.substr(x + 1))};
}

render::Overlays parseOverlays(const std::string& list) {
  render::Overlays o;
  std::stringstream in(list);
  for (std::string word; std::getline(in, word, ',');) {
    if (word == "all") {
      o = render::Overlays::all();
    } else if (word == "none") {
      o = {};
    } else if (word == "ball-trail") {
      o.ball_trail = true;
    } else if (word == "robot-trails") {
      o.robot_trails = true;
    } else if (word == "targets") {
      o.targets = true;
    } else if (word == "path") {
      o.active_path = true;
    } else {
      throw UsageError("unknown overlay '" + word +
                       "' (ball-trail, robot-trails, targets, path, all, none)");
    }
  }
  return o;
}

}  // namespace

int runRender(int argc, char** argv) {
  return guarded("render", [&] {
    cxxopts::Options options(
        "vsss render", "Draw frames of a recording as numbered PNG files and a contact sheet");
    options.positional_help("RECORDING");
    options.add_options()("recording", "Recording file (vsss match --record FILE)",
                          cxxopts::value<std::string>())(
        "from", "Start time T0, s (default: the recording's start)", cxxopts::value<std::string>())(
        "to", "End time T1 >= T0, s (default: the recording's end)", cxxopts::value<std::string>())(
        "every", "Draw every K-th tick, 1..100000",
        cxxopts::value<std::string>()->default_value("1"))(
        "size", "Frame size WxH, px", cxxopts::value<std::string>()->default_value("800x700"))(
        "out", "Output directory, created if missing", cxxopts::value<std::string>())(
        "force", "Replace the frames of another run in --out")(
        "overlays", "Comma list of ball-trail, robot-trails, targets, path, all, none",
        cxxopts::value<std::string>()->default_value("all"))(
        "trail", "Seconds of past positions in the trails (0..60)",
        cxxopts::value<std::string>()->default_value("2"))(
        "sheet", "Frames on the contact sheet (1..64)",
        cxxopts::value<std::string>()->default_value("16"))(
        "video",
        "Also write the window as a video (.mp4, .webm, .gif...) through ffmpeg; without "
        "ffmpeg the frames and contact sheet are written and a warning says so",
        cxxopts::value<std::string>());
    options.parse_positional({"recording"});
    cxxopts::ParseResult args;
    if (parseOrHelp(options, argc, argv, args)) return kExitOk;

    if (!args.count("recording")) throw UsageError("missing RECORDING");
    if (!args.count("out")) throw UsageError("--out DIR is required");
    FrameWindowOptions o;
    std::tie(o.frame.width, o.frame.height) = parseSize(args["size"].as<std::string>());
    o.frame.overlays = parseOverlays(args["overlays"].as<std::string>());
    o.every = static_cast<int>(flagWhole(args, "every", 1, 100000, "ticks"));
    o.sheet_frames = static_cast<int>(flagWhole(args, "sheet", 1, kMaxSheet, "frames"));
    o.trail = flagNumber(args, "trail", {0.0, kMaxTrail, "s"});
    o.progress = isatty(STDERR_FILENO) != 0;  // quiet in CI
    if (args.count("video")) {
      o.video = args["video"].as<std::string>();
      try {
        checkVideoPath(o.video);
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    }

    const std::string path = args["recording"].as<std::string>();
    checkInputFile(path, kMaxRecordingBytes);               // a regular file below the cap
    const sim::Recording rec = sim::Recording::load(path);  // RecordingError -> exit 2
    if (rec.snapshots.empty()) throw UsageError(path + ": the recording has no snapshots");
    const double t0 = args.count("from") ? flagNumber(args, "from", limits::kRecordingTime)
                                         : rec.snapshots.front().world.time;
    const double t1 = args.count("to") ? flagNumber(args, "to", limits::kRecordingTime)
                                       : rec.snapshots.back().world.time;
    const auto [first, last] = ticksBetween(rec, t0, t1);
    const long frames = static_cast<long>((last - first) / o.every) + 1;
    if (frames > kMaxFrames) {
      throw UsageError(std::to_string(frames) + " frames is more than " +
                       std::to_string(kMaxFrames) + ": narrow --from/--to or raise --every");
    }

    const std::string out = args["out"].as<std::string>();
    // --video FILE: never the recording, never another file without --force; written under a
    // temporary name (keeping the extension the encoder goes by) and renamed when complete.
    std::filesystem::path video_tmp;
    const std::string video = o.video;
    if (!video.empty()) {
      std::error_code ec;
      if (std::filesystem::equivalent(video, path, ec)) {
        throw UsageError("--video " + video + " is the recording itself");
      }
      if (std::filesystem::exists(video, ec) && !args.count("force")) {
        throw UsageError("--video " + video + " already exists; give --force to replace it");
      }
      const std::filesystem::path v(video);
      video_tmp = v.parent_path() / (".partial-" + std::to_string(static_cast<long>(getpid())) +
                                     "-" + v.filename().string());
      o.video = video_tmp.string();
    }
    struct RemoveUnlessMoved {
      std::filesystem::path p;
      ~RemoveUnlessMoved() {
        std::error_code ec;
        if (!p.empty()) std::filesystem::remove(p, ec);
      }
    } video_guard{video_tmp};
    const OutputLock lock(out, "--out");  // a second run into --out is refused until this ends
    OutputDir dir(out, "--out", kFrameFiles, args.count("force") > 0);
    FrameWindow w = writeFrameWindow(rec, first, last, dir.staging(), o);
    dir.commit();
    if (!video.empty() && !w.video_skipped) {
      std::error_code ec;
      std::filesystem::rename(video_tmp, video, ec);
      if (ec)
        throw EnvironmentError("cannot rename " + video_tmp.string() + " to " + video + ": " +
                               ec.message());
      video_guard.p.clear();
      o.video = video;
    }
    w.contact_sheet = (std::filesystem::path(out) / "contact_sheet.png").string();
    std::printf(
        "wrote %zu frames (t %.3f..%.3f s, every %d tick%s, %dx%d) to %s; contact sheet %s\n",
        w.frames.size(), w.times.front(), w.times.back(), o.every, o.every == 1 ? "" : "s",
        o.frame.width, o.frame.height, out.c_str(), w.contact_sheet.c_str());
    if (w.video_skipped) {
      std::fprintf(stderr,
                   "warning: --video %s: ffmpeg is not installed (apt-get install ffmpeg), so no "
                   "video; the frames and contact sheet are the window\n",
                   video.c_str());
    } else if (!o.video.empty()) {
      std::printf("video %s\n", o.video.c_str());
    }
    return kExitOk;
  });
}

}  // namespace vsss::app
