#include "vsss/app/game_log.h"

#include <lzma.h>

#include <array>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "vsss/app/input.h"
#include "vsss/sim/recording.h"

namespace vsss::app {

namespace {

bool endsWith(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// A game log through the bounded reader (docs/INPUT.md): a recording or frames file, at most
// kMaxRecordingBytes.
std::string readBytes(const std::string& path) {
  return readInputFile(path, kMaxRecordingBytes);
}

// The whole of an .xz file, decompressed by liblzma.
std::string unxz(const std::string& path, const std::string& packed) {
  lzma_stream z = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&z, UINT64_MAX, 0) != LZMA_OK) {
    throw std::runtime_error(path + ": cannot start the xz decoder");
  }
  std::string out;
  std::array<char, 1 << 16> buffer{};
  z.next_in = reinterpret_cast<const std::uint8_t*>(packed.data());
  z.avail_in = packed.size();
  lzma_ret r = LZMA_OK;
  while (r == LZMA_OK) {
    z.next_out = reinterpret_cast<std::uint8_t*>(buffer.data());
    z.avail_out = buffer.size();
    r = lzma_code(&z, LZMA_FINISH);
    out.append(buffer.data(), buffer.size() - z.avail_out);
  }
  lzma_end(&z);
  if (r != LZMA_STREAM_END) {
    throw std::invalid_argument(path + ": not a complete xz file (liblzma error " +
                                std::to_string(static_cast<int>(r)) + ")");
  }
  return out;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(sep, start);
    parts.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

double number(std::string_view s, const std::string& where) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    throw std::invalid_argument(where + ": '" + std::string(s) + "' is not a number");
  }
  return v;
}

std::string frameColumns() {
  std::string h = "wall,step,bx,by,bvx,bvy";
  for (char team : {'b', 'y'}) {
    for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
      for (const char* f : {"x", "y", "th", "vx", "vy"}) {
        h += std::string(",") + team + std::to_string(i) + f;
      }
    }
  }
  return h;
}

struct TimedCommand {
  double step_ms = 0.0;
  sim::RefereeCommand command;
  bool counts = false;  // given in a half (not the harness's pre-game test)
};

std::optional<sim::Team> teamFrom(std::string_view s, const std::string& where) {
  if (s == "BLUE") return sim::Team::Blue;
  if (s == "YELLOW") return sim::Team::Yellow;
  if (s == "NONE") return std::nullopt;
  throw std::invalid_argument(where + ": team '" + std::string(s) +
                              "' is not BLUE, YELLOW or NONE");
}

// referee.txt: `   2.38 step=6976 foul=PENALTY_KICK team=BLUE quadrant=... ts=0.00 half=NO_HALF`.
std::vector<TimedCommand> readRefereeLog(const std::string& path) {
  std::istringstream in(readBytes(path));
  std::vector<TimedCommand> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n);
    std::istringstream words(line);
    std::map<std::string, std::string, std::less<>> fields;
    std::string word;
    while (words >> word) {
      const auto eq = word.find('=');
      if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
    }
    if (fields.empty()) continue;  // a blank line
    for (const char* key : {"step", "foul", "team", "half"}) {
      if (!fields.count(key)) throw std::invalid_argument(where + ": no " + key + "=");
    }
    TimedCommand c;
    c.step_ms = number(fields["step"], where);
    const auto foul = sim::foulFromString(fields["foul"]);
    if (!foul) throw std::invalid_argument(where + ": unknown foul '" + fields["foul"] + "'");
    c.command.foul = *foul;
    c.command.team = teamFrom(fields["team"], where);
    c.counts = fields["half"] != "NO_HALF";
    for (sim::Half h :
         {sim::Half::None, sim::Half::First, sim::Half::Second, sim::Half::OvertimeFirst,
          sim::Half::OvertimeSecond, sim::Half::PenaltyShootouts}) {
      if (sim::toString(h) == fields["half"]) c.command.half = h;
    }
    if (!out.empty() && c.step_ms < out.back().step_ms) {
      throw std::invalid_argument(where + ": step goes back in time");
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

GameLog readRecordingLog(const std::string& path) {
  const sim::Recording rec = sim::Recording::load(path);
  GameLog log;
  log.source = path;
  log.dt = rec.info.dt;
  for (std::size_t i = 0; i < rec.snapshots.size(); ++i) {
    const sim::Snapshot& s = rec.snapshots[i];
    log.states.push_back(s.world);
    log.playing.push_back(i > 0 && rec.snapshots[i - 1].command.foul == sim::Foul::GameOn);
    const bool changed = i > 0 && !(s.command == rec.snapshots[i - 1].command);
    log.restarts.push_back(changed ? std::optional(s.command) : std::nullopt);
  }
  return log;
}

GameLog readFramesLog(const std::string& path) {
  const std::string bytes = readBytes(path);
  const std::string text = endsWith(path, ".xz") ? unxz(path, bytes) : bytes;
  const std::filesystem::path referee_path =
      std::filesystem::path(path).parent_path() / "referee.txt";
  const std::vector<TimedCommand> commands = readRefereeLog(referee_path.string());

  GameLog log;
  log.source = path;
  std::size_t next = 0;  // the first command not yet in force
  sim::Foul in_force = sim::Foul::Halt;
  std::vector<double> steps;
  const std::string header = frameColumns();
  std::size_t start = 0;
  for (int n = 1; start < text.size(); ++n) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string where = path + ":" + std::to_string(n);
    if (n == 1) {
      if (line != header) throw std::invalid_argument(where + ": expected the header " + header);
      continue;
    }
    if (line.empty()) continue;
    const auto cells = split(line, ',');
    if (cells.size() != 36) {
      throw std::invalid_argument(where + ": " + std::to_string(cells.size()) +
                                  " columns, expected 36");
    }
    std::array<double, 36> v{};
    for (std::size_t i = 0; i < cells.size(); ++i) v[i] = number(cells[i], where);
    const double step = v[1];
    if (!steps.empty() && step <= steps.back()) {
      throw std::invalid_argument(where + ": step does not advance");
    }
    // The commands the referee gave after the previous frame and up to this one were given
    // after it was seen: this frame was played under the one in force before.
    const bool playing = in_force == sim::Foul::GameOn;
    std::optional<sim::RefereeCommand> restart;
    while (next < commands.size() && commands[next].step_ms <= step) {
      in_force = commands[next].command.foul;
      // Before the first frame only the command in force is known, not when it was given.
      if (commands[next].counts && !log.states.empty()) restart = commands[next].command;
      ++next;
    }
    sim::WorldState s;
    s.time = step / 1000.0;
    s.tick = static_cast<std::int64_t>(log.states.size());
    s.left_team = sim::Team::Blue;
    s.ball.position = {v[2], v[3]};
    s.ball.velocity = {v[4], v[5]};
    for (int t = 0; t < sim::kTeams; ++t) {
      for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
        const std::size_t c = 6 + static_cast<std::size_t>(5 * (t * sim::kRobotsPerTeam + i));
        sim::RobotState& r = s.robots[t][i];
        r.pose.position = {v[c], v[c + 1]};
        r.pose.heading = v[c + 2];
        r.velocity = {v[c + 3], v[c + 4]};
      }
    }
    steps.push_back(step);
    log.states.push_back(s);
    log.playing.push_back(playing);
    log.restarts.push_back(restart);
  }
  if (log.states.size() < 2) throw std::invalid_argument(path + ": fewer than two frames");
  // The frame interval: the most common step between frames (FIRASim: 16 ms).
  std::map<double, int> gaps;
  for (std::size_t i = 1; i < steps.size(); ++i) ++gaps[steps[i] - steps[i - 1]];
  double best = 0.0;
  int count = 0;
  for (const auto& [gap, k] : gaps) {
    if (k > count) best = gap, count = k;
  }
  log.dt = best / 1000.0;
  return log;
}

GameLog readGameLog(const std::string& path) {
  if (endsWith(path, ".rec")) return readRecordingLog(path);
  if (endsWith(path, ".csv") || endsWith(path, ".csv.xz")) return readFramesLog(path);
  throw std::invalid_argument(path +
                              ": not a game log (a .rec recording or a frames .csv/.csv.xz)");
}

}  // namespace vsss::app
