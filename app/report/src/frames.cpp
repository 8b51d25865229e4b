#include "vsss/app/frames.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "vsss/render/backend.h"
#include "vsss/render/contact_sheet.h"
#include "vsss/render/image.h"

namespace vsss::app {
namespace {

// Up to `n` of `count` frame numbers, evenly spaced (one stride throughout) and including
// `keep`: the stride is the smallest that fits n frames into the window, and the picks are
// every stride-th frame counted from `keep` both ways.
std::vector<std::size_t> sheetPicks(std::size_t count, std::size_t n, std::size_t keep) {
  std::vector<std::size_t> picks;
  const std::size_t stride = std::max<std::size_t>(1, (count + n - 1) / n);
  for (std::size_t i = keep % stride; i < count && picks.size() < n; i += stride) {
    picks.push_back(i);
  }
  return picks;
}

// Whether anything a tile would show differs between two ticks: the referee's command, or the
// ball or a robot moved more than kSheetMove since.
constexpr double kSheetMove = 0.01;  // m: a tenth of a robot's side, a few px on a tile
bool tileDiffers(const sim::Snapshot& a, const sim::Snapshot& b) {
  const sim::RefereeCommand &x = a.command, &y = b.command;
  if (x.foul != y.foul || x.team != y.team || x.quadrant != y.quadrant ||
      a.world.score.of(sim::Team::Blue) != b.world.score.of(sim::Team::Blue) ||
      a.world.score.of(sim::Team::Yellow) != b.world.score.of(sim::Team::Yellow)) {
    return true;
  }
  if (distance(a.world.ball.position, b.world.ball.position) > kSheetMove) return true;
  for (int t = 0; t < sim::kTeams; ++t) {
    for (int id = 0; id < sim::kRobotsPerTeam; ++id) {
      const auto& p = a.world.robots[t][id].pose;
      const auto& q = b.world.robots[t][id].pose;
      if (distance(p.position, q.position) > kSheetMove ||
          std::abs(sim::wrapAngle(p.heading - q.heading)) > 0.1) {
        return true;
      }
    }
  }
  return false;
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Pipes frames to ffmpeg.
class VideoOut {
 public:
  VideoOut(const std::string& path, int width, int height, double fps) : path_(path) {
    char args[160];
    std::snprintf(args, sizeof args,
                  "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgba -s %dx%d -r %.3f -i - ",
                  width, height, fps);
    // H.264 and friends want even sizes and yuv420p; a GIF takes the frames as they are.
    const bool gif = std::filesystem::path(path).extension() == ".gif";
    const std::string command = std::string(args) +
                                (gif ? "" : "-vf pad=ceil(iw/2)*2:ceil(ih/2)*2 -pix_fmt yuv420p ") +
                                shellQuote(path);
    std::signal(SIGPIPE, SIG_IGN);  // an ffmpeg that stops early is an error, not our death
    pipe_ = popen(command.c_str(), "w");
    if (pipe_ == nullptr) throw std::invalid_argument("--video " + path + ": cannot start ffmpeg");
  }
  ~VideoOut() {
    if (pipe_ != nullptr) pclose(pipe_);
  }
  VideoOut(const VideoOut&) = delete;
  VideoOut& operator=(const VideoOut&) = delete;

  void add(const render::Image& frame) {
    if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size()) {
      throw std::invalid_argument("--video " + path_ + ": ffmpeg stopped reading");
    }
  }
  void finish() {
    const int rc = pclose(pipe_);
    pipe_ = nullptr;
    if (rc != 0) throw std::invalid_argument("--video " + path_ + ": ffmpeg failed");
  }

 private:
  std::string path_;
  std::FILE* pipe_ = nullptr;
};

std::string scoreText(const sim::WorldState& w) {
  return std::to_string(w.score.of(w.left_team)) + "-" +
         std::to_string(w.score.of(sim::other(w.left_team)));
}

void write(const render::Image& image, const std::string& path) {
  try {
    render::writePng(image, path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // an unwritable output is bad input, not a bug
  }
}

}  // namespace

void checkVideoPath(const std::string& path) {
  if (path.empty()) throw std::invalid_argument("--video needs a file name");
  if (std::filesystem::path(path).extension() == ".png") {
    throw std::invalid_argument("--video " + path +
                                ": animated PNGs are not written (stb_image_write writes still "
                                "images); ask ffmpeg for .mp4, .webm or .gif, or use the frames "
                                "and contact_sheet.png");
  }
}

bool ffmpegInstalled() {
  return std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
}

std::pair<std::size_t, std::size_t> ticksBetween(const sim::Recording& rec, double t0, double t1) {
  if (rec.snapshots.empty()) throw std::invalid_argument("the recording has no snapshots");
  const double start = rec.snapshots.front().world.time, end = rec.snapshots.back().world.time;
  const double slack = std::isfinite(rec.info.dt) && rec.info.dt > 0.0 ? rec.info.dt : 0.0;
  char span[96];
  std::snprintf(span, sizeof span, "[%.3f, %.3f] s", start, end);
  if (!std::isfinite(t0) || !std::isfinite(t1))
    throw std::invalid_argument("--from and --to must be finite");
  if (t0 > t1) throw std::invalid_argument("--from must not be after --to");
  if (t0 < start - slack || t1 > end + slack) {
    throw std::invalid_argument("the window is outside the recording " + std::string(span));
  }
  constexpr double kEps = 1e-9;  // s
  std::size_t first = rec.indexAt(t0 - kEps);
  if (rec.snapshots[first].world.time < t0 - kEps) ++first;
  const std::size_t last = rec.indexAt(t1 + kEps);
  if (first >= rec.snapshots.size() || first > last || rec.snapshots[last].world.time > t1 + kEps) {
    throw std::invalid_argument("no tick between --from and --to");
  }
  return {first, last};
}

FrameWindow writeFrameWindow(const sim::Recording& rec, std::size_t first, std::size_t last,
                             const std::filesystem::path& out, const FrameWindowOptions& o) {
  if (rec.snapshots.empty() || first > last || last >= rec.snapshots.size()) {
    throw std::invalid_argument("no frames to draw in that window");
  }
  if (o.every < 1 || o.sheet_frames < 1)
    throw std::invalid_argument("every and sheet frames must be >= 1");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (!std::filesystem::is_directory(out)) {
    throw std::invalid_argument("cannot create the output directory '" + out.string() + "'");
  }
  // One backend for the frames and one for the sheet's tiles: each keeps its own backdrop.
  const auto backend = render::makeBackend();
  const auto tile_backend = render::makeBackend();
  const sim::FieldModel field;  // recordings are of the standard field
  const auto every = static_cast<std::size_t>(o.every);
  // Start on the grid of the marked tick so that tick is one of the frames.
  if (o.mark && *o.mark >= first && *o.mark <= last) first += (*o.mark - first) % every;
  const std::size_t count = (last - first) / every + 1;
  const std::size_t keep =
      o.mark && *o.mark >= first && *o.mark <= last ? (*o.mark - first) / every : count - 1;
  // The sheet chooses among frames that show something new: a line-up standing still for
  // seconds is one tile, not most of them. The first frame and the marked one always count.
  std::vector<std::size_t> showing;  // frame numbers
  for (std::size_t n = 0; n < count; ++n) {
    const sim::Snapshot& s = rec.snapshots[first + n * every];
    if (n == 0 || n == keep || tileDiffers(rec.snapshots[first + showing.back() * every], s)) {
      showing.push_back(n);
    }
  }
  const std::size_t keep_at =
      static_cast<std::size_t>(std::find(showing.begin(), showing.end(), keep) - showing.begin());
  std::vector<std::size_t> picks;
  for (std::size_t i :
       sheetPicks(showing.size(), static_cast<std::size_t>(o.sheet_frames), keep_at)) {
    picks.push_back(showing[i]);
  }
  // Tiles are drawn at their own size without the header (its text would be a few px tall
  // there); their captions say the time, the referee's command and the score instead.
  const int tile_w = std::min(320, o.frame.width);
  render::FrameOptions tile = o.frame;
  tile.width = tile_w;
  tile.height = std::max(1, static_cast<int>(std::lround(static_cast<double>(tile_w) *
                                                         o.frame.height / o.frame.width)));
  tile.header = false;
  tile.legend = false;
  tile.overlays.active_path = false;  // its footer text would be unreadable at that size
  render::ContactSheet sheet({0, tile_w, 8});
  const std::vector<std::int64_t> referee_ticks = render::refereeTicks(rec);
  FrameWindow result;
  std::optional<VideoOut> video;
  if (!o.video.empty()) {
    checkVideoPath(o.video);
    if (ffmpegInstalled()) {
      video.emplace(o.video, o.frame.width, o.frame.height, 1.0 / (rec.info.dt * o.every));
    } else {
      result.video_skipped = true;
    }
  }
  std::size_t next_pick = 0;
  render::Image tile_image;
  for (std::size_t n = 0; n < count; ++n) {
    const std::size_t index = first + n * every;
    const render::FrameInput input = render::frameInput(rec, index, o.trail, &referee_ticks);
    const render::Image& image = backend->drawFrame(render::buildFrameScene(input, field, o.frame));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.png", n);
    write(image, (out / name).string());
    if (video) video->add(image);
    result.frames.push_back(name);
    result.times.push_back(input.snapshot.world.time);
    result.indices.push_back(index);
    if (next_pick < picks.size() && picks[next_pick] == n) {
      tile_backend->draw(render::buildFrameScene(input, field, tile), tile_image);
      char note[64];
      std::snprintf(note, sizeof note, "%s %.1f s, %s",
                    std::string(sim::toString(input.snapshot.command.foul)).c_str(),
                    std::max(0.0, input.command_age), scoreText(input.snapshot.world).c_str());
      const bool marked = o.mark && index == *o.mark;
      if (marked) result.marked = n;
      sheet.add(tile_image, input.snapshot.world.time, note, marked);
      result.sheet.push_back(index);
      ++next_pick;
    }
    if (o.progress) std::cerr << "\rframe " << n + 1 << "/" << count << std::flush;
  }
  if (o.progress) std::cerr << "\n";
  if (video) video->finish();
  result.contact_sheet = (out / "contact_sheet.png").string();
  write(sheet.compose(*backend), result.contact_sheet);
  result.legend = (out / "legend.png").string();
  write(backend->draw(render::buildLegendScene(std::min(800, o.frame.width))), result.legend);
  return result;
}

}  // namespace vsss::app
