// Gathers what one frame needs from a recording: the snapshot, the labels in force, the trails.
#include <algorithm>
#include <cmath>
#include <iterator>

#include "vsss/render/frame.h"

namespace vsss::render {

namespace {
constexpr std::size_t kMaxTrailPoints = 240;  // per body; longer windows are subsampled
}  // namespace

std::vector<std::int64_t> refereeTicks(const sim::Recording& recording) {
  std::vector<std::int64_t> ticks;
  for (const sim::Event& e : recording.events) {
    if (e.kind == sim::EventKind::Referee) ticks.push_back(e.tick);
  }
  return ticks;
}

FrameInput frameInput(const sim::Recording& recording, std::size_t index, double trail_seconds,
                      const std::vector<std::int64_t>* referee_ticks) {
  const auto& snaps = recording.snapshots;
  if (snaps.empty()) throw std::invalid_argument("the recording has no snapshots");
  index = std::min(index, snaps.size() - 1);
  FrameInput in;
  in.snapshot = snaps[index];
  const std::int64_t tick = in.snapshot.world.tick;
  for (sim::Team t : {sim::Team::Blue, sim::Team::Yellow}) {
    in.labels[sim::index(t)] = recording.labels(t, tick);
  }
  // The command in force was given at the last referee event up to this tick, or was there
  // from the recording's start. The half's clock runs only in GAME_ON (sim/referee.cpp counts
  // ticks of play), so it is the command's half time plus the ticks of play since.
  std::vector<std::int64_t> own;
  if (referee_ticks == nullptr) {
    own = refereeTicks(recording);
    referee_ticks = &own;
  }
  const auto after = std::upper_bound(referee_ticks->begin(), referee_ticks->end(), tick);
  const std::int64_t given =
      after == referee_ticks->begin() ? snaps.front().world.tick : *std::prev(after);
  const double dt = std::isfinite(recording.info.dt) && recording.info.dt > 0.0
                        ? recording.info.dt
                        : 1.0 / 60.0;  // s, the simulator's control period
  in.command_age = static_cast<double>(tick - given) * dt;
  in.half_clock = in.snapshot.command.half_time +
                  (in.snapshot.command.foul == sim::Foul::GameOn ? in.command_age : 0.0);
  if (!(trail_seconds > 0.0) || !std::isfinite(trail_seconds)) return in;

  const double since = in.snapshot.world.time - trail_seconds;
  std::size_t first = index;
  while (first > 0 && snaps[first - 1].world.time >= since) --first;
  const std::size_t count = index - first + 1;
  const std::size_t stride = (count + kMaxTrailPoints - 1) / kMaxTrailPoints;
  // Walk back from the present so the newest point is always included.
  std::vector<std::size_t> picks;
  for (std::size_t k = index;; k -= stride) {
    picks.push_back(k);
    if (k < first + stride) break;
  }
  std::reverse(picks.begin(), picks.end());
  for (std::size_t k : picks) {
    const auto& w = snaps[k].world;
    in.trails.ball.push_back(w.ball.position);
    for (int team = 0; team < sim::kTeams; ++team) {
      for (int id = 0; id < sim::kRobotsPerTeam; ++id) {
        in.trails.robots[team][id].push_back(w.robots[team][id].pose.position);
      }
    }
  }
  return in;
}

}  // namespace vsss::render
