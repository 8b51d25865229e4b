// `vsss render`, run in-process on a recording made here.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "vsss/app/frames.h"
#include "vsss/render/image.h"
#include "vsss/sim/recording.h"

namespace vsss::app {
int runRender(int argc, char** argv);
}

namespace fs = std::filesystem;

namespace {

fs::path outDir(const std::string& name) {
  const fs::path dir = fs::path(VSSS_BINARY_DIR) / "test-output" / "render-cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

int render(std::vector<std::string> args) {
  args.insert(args.begin(), "render");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return vsss::app::runRender(static_cast<int>(argv.size()), argv.data());
}

// Two seconds at 60 Hz with the ball rolling and a role change half way.
const std::string& recordingFile() {
  static const std::string path = [] {
    vsss::sim::Recording rec;
    rec.info.description = "test_cmd_render";
    for (int k = 0; k < 120; ++k) {
      vsss::sim::Snapshot s;
      s.world.tick = k;
      s.world.time = k / 60.0;
      s.world.ball.position = {-0.3 + 0.005 * k, 0.1};
      s.world.robot(vsss::sim::Team::Blue, 0).pose.position = {-0.6, 0.0};
      s.world.robot(vsss::sim::Team::Yellow, 0).pose = {{0.6, 0.0}, 3.14};
      rec.snapshots.push_back(s);
    }
    rec.label_changes.push_back(
        {60, vsss::sim::Team::Blue, {{"goalkeeper", "", ""}, "attacking", "Root"}});
    const fs::path file =
        fs::path(VSSS_BINARY_DIR) / "test-output" / "render-cli" / "two_seconds.vsssrec";
    fs::create_directories(file.parent_path());
    // ctest runs test cases as parallel processes: write aside, then rename (atomic), so no
    // process ever reads a half-written file.
    const fs::path aside = file.string() + "." + std::to_string(getpid());
    rec.save(aside.string());
    fs::rename(aside, file);
    return file.string();
  }();
  return path;
}

}  // namespace

TEST_CASE("render writes numbered frames of the window and a contact sheet") {
  const fs::path out = outDir("window");
  REQUIRE(render({recordingFile(), "--from", "0.5", "--to", "1.0", "--every", "6", "--size",
                  "320x280", "--out", out.string()}) == 0);
  // Ticks 30, 36, ..., 60: six frames.
  for (int i = 0; i < 6; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    INFO(name);
    REQUIRE(fs::exists(out / name));
  }
  CHECK_FALSE(fs::exists(out / "frame_000006.png"));
  const auto frame = vsss::render::readPng((out / "frame_000003.png").string());
  CHECK(frame.width == 320);
  CHECK(frame.height == 280);
  CHECK(fs::exists(out / "contact_sheet.png"));
}

TEST_CASE("render defaults to the whole recording and limits the contact sheet") {
  const fs::path out = outDir("whole");
  REQUIRE(render({recordingFile(), "--every", "30", "--sheet", "2", "--overlays", "ball-trail,path",
                  "--out", out.string()}) == 0);
  CHECK(fs::exists(out / "frame_000003.png"));  // ticks 0, 30, 60, 90
  CHECK_FALSE(fs::exists(out / "frame_000004.png"));
  const auto sheet = vsss::render::readPng((out / "contact_sheet.png").string());
  CHECK(sheet.width == 8 + 2 * (320 + 8));  // two tiles side by side
}

TEST_CASE("render --video goes through ffmpeg; without it the frames and sheet are the window") {
  const fs::path out = outDir("video");
  // An animated PNG is refused before anything is drawn, saying what to ask for instead.
  CHECK(render({recordingFile(), "--from", "0.5", "--to", "0.6", "--out", out.string(), "--video",
                (out.parent_path() / "window.png").string()}) == 2);
  CHECK_FALSE(fs::exists(out / "frame_000000.png"));
  const std::string mp4 = (out.parent_path() / "video_window.mp4").string();
  fs::remove(mp4);
  const int rc = render({recordingFile(), "--from", "0.5", "--to", "1.0", "--every", "6", "--size",
                         "320x280", "--out", out.string(), "--video", mp4});
  CHECK(rc == 0);
  CHECK(fs::exists(out / "frame_000005.png"));
  CHECK(fs::exists(out / "contact_sheet.png"));
  CHECK(fs::exists(mp4) == vsss::app::ffmpegInstalled());
}

TEST_CASE("render rejects missing or unreadable files with exit code 2") {
  const fs::path out = outDir("bad-files");
  CHECK(render({(out / "missing.vsssrec").string(), "--out", out.string()}) == 2);
  const fs::path junk = fs::path(VSSS_BINARY_DIR) / "test-output" / "render-cli" / "junk.vsssrec";
  std::ofstream(junk) << "not a recording";
  CHECK(render({junk.string(), "--out", out.string()}) == 2);
  CHECK(render({junk.parent_path().string(), "--out", out.string()}) == 2);  // a directory
  CHECK(render({"--out", out.string()}) == 2);                               // no recording at all
  CHECK(render({recordingFile()}) == 2);                                     // no --out
  std::ofstream(out.string() + "_file") << "x";
  CHECK(render({recordingFile(), "--out", out.string() + "_file"}) == 2);  // --out is a file
}

TEST_CASE("render rejects bad ranges, steps, sizes and overlays with exit code 2") {
  const fs::path out = outDir("bad-args");
  const std::string rec = recordingFile();
  const std::vector<std::vector<std::string>> bad = {
      {"--from", "1.5", "--to", "1.0"},      // T0 > T1
      {"--from", "-1", "--to", "1.0"},       // before the start
      {"--from", "0", "--to", "5"},          // after the end
      {"--from", "0.501", "--to", "0.502"},  // between two ticks
      {"--from", "nan"},
      {"--from", "soon"},
      {"--every", "0"},
      {"--every", "-3"},
      {"--size", "800"},
      {"--size", "800x"},
      {"--size", "x700"},
      {"--size", "10x10"},
      {"--size", "99999x700"},
      {"--size", "800x700x3"},
      {"--size", "+800x700"},
      {"--overlays", "ball-trail,fireworks"},
      {"--sheet", "0"},
      {"--trail", "-1"},
      {"extra-positional"},
  };
  for (auto args : bad) {
    std::string what;
    for (const auto& a : args) what += a + " ";
    INFO(what);
    args.insert(args.begin(), rec);
    args.insert(args.end(), {"--out", out.string()});
    CHECK(render(args) == 2);
  }
  CHECK_FALSE(fs::exists(out / "frame_000000.png"));
}

TEST_CASE("render --help succeeds without touching anything") {
  CHECK(render({"--help"}) == 0);
}

TEST_CASE("the contact sheet spends one tile on a line-up that stands still, the rest on play") {
  // Three seconds of a STOP line-up standing still, then a second of the ball rolling.
  vsss::sim::Recording rec;
  rec.info.dt = 1.0 / 60.0;
  for (int k = 0; k < 240; ++k) {
    vsss::sim::Snapshot s;
    s.world.tick = k;
    s.world.time = k / 60.0;
    s.command.foul = k < 180 ? vsss::sim::Foul::Stop : vsss::sim::Foul::GameOn;
    s.world.ball.position = {k < 180 ? 0.0 : 0.01 * (k - 180), 0.0};
    rec.snapshots.push_back(s);
  }
  vsss::app::FrameWindowOptions o;
  o.every = 3;
  o.sheet_frames = 12;
  o.frame.width = 320;
  o.frame.height = 280;
  const fs::path out = outDir("still_lineup");
  const vsss::app::FrameWindow w = vsss::app::writeFrameWindow(rec, 0, 239, out, o);
  REQUIRE(w.sheet.size() >= 8);
  const auto still =
      std::count_if(w.sheet.begin(), w.sheet.end(), [](std::size_t i) { return i < 180; });
  CHECK(still == 1);  // (evenly spaced over all 80 frames, 9 of the 12 tiles were the line-up)
  CHECK(w.frames.size() == 80);  // every frame is still written
}
