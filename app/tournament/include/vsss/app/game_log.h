#pragma once
// A played game as a sequence of world states with the referee's command in force, read from
// either world: a FIRASim frames log (the league harness's frames.csv, or .csv.xz, with the
// referee.txt beside it) or one of our recordings (.rec). `vsss stats` describes both with one
// set of definitions (game_stats.h). docs/SIM.md#game-statistics has the formats.
#include <optional>
#include <string>
#include <vector>

#include "vsss/sim/referee_command.h"
#include "vsss/sim/world_state.h"

namespace vsss::app {

struct GameLog {
  std::string source;  // the file it was read from
  double dt = 0.0;     // s between states
  std::vector<sim::WorldState> states;
  // playing[i]: state i was reached in play (GAME_ON in force since the state before it).
  std::vector<bool> playing;
  // restarts[i]: the command the referee gave between state i - 1 and state i, if it gave one.
  std::vector<std::optional<sim::RefereeCommand>> restarts;
};

// A recording (sim::Recording): state i's play is the command recorded with state i - 1, as in
// the match loop. Throws sim::RecordingError (std::invalid_argument) for a bad file.
GameLog readRecordingLog(const std::string& path);

// A frames log: the CSV header `wall,step,bx,by,bvx,bvy,b0x,b0y,b0th,b0vx,b0vy,...,y2vy` (ball,
// then blue 0-2 and yellow 0-2: position m, heading rad, velocity m/s; `step` FIRASim's clock in
// ms), xz-compressed when the name ends in .xz (read with liblzma), and `referee.txt` in the same
// folder (VSSReferee's commands, one a line: `WALL step=MS foul=NAME team=... half=...`). Blue
// defends -x. Commands outside a half (half=NO_HALF, the harness's pre-game test) do not count as
// restarts. Throws std::invalid_argument naming file:line for anything malformed.
GameLog readFramesLog(const std::string& path);

// By the name: .rec -> recording, .csv / .csv.xz -> frames log; anything else is refused.
GameLog readGameLog(const std::string& path);

}  // namespace vsss::app
