#pragma once
// vsss referee's network side: the simulator's automatic referee (sim::Referee, the code `vsss
// match` runs in process) as a VSSReferee stand-in for a FIRASim game. It mirrors each vision
// frame into a world of its own, keeps time by the frames' `step` (never the wall clock), sends
// VSSRef_Command, takes the teams' VSSRef_Placement and places the bodies with FIRASim's
// replacement packet. docs/NETWORK.md.
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "vsss/net/address.h"
#include "vsss/net/udp.h"
#include "vsss/net/wire.h"
#include "vsss/sim/referee.h"
#include "vsss/sim/world.h"

namespace vsss::net {

struct LeagueRefereeOptions {
  Endpoint vision{0x7f000001, 10002};                  // listen: FIRASim's Environment
  Endpoint placements{0x7f000001, 10004};              // listen: the teams' VSSRef_Placement
  std::vector<Endpoint> referee{{0x7f000001, 10003}};  // send VSSRef_Command to each
  Endpoint commands{0x7f000001, 20011};                // send FIRASim's Packet (replacements)
  Reach reach;
  sim::SimConfig sim;  // the mirror world's physics (dt: s per frame step), ball radius
  sim::FieldModel field;
  sim::RefereeConfig rules;
  sim::Team first_kickoff = sim::Team::Blue;
  sim::Team first_left = sim::Team::Blue;  // the team defending -x at kickoff
  bool swap_at_half = false;    // change ends at half time (VSSReferee and FIRASim do not)
  double placement_wait = 1.0;  // s of frame time to wait for the teams' placements
  double resend_every = 1.0;    // s of frame time between repeats of the last command
  double idle_exit = 10.0;      // s of wall time without a frame before giving up
};

struct LeagueRefereeCounters {
  std::int64_t frames = 0;           // frames refereed
  std::int64_t old_frames = 0;       // a step not after the last one's (duplicate, reordered)
  std::int64_t unmirrored = 0;       // frames placed in the mirror body by body (contacts)
  std::int64_t malformed = 0;        // datagrams that are not the message their port takes
  std::int64_t placements = 0;       // team placements taken
  std::int64_t late_placements = 0;  // placements when none was asked for
  std::int64_t bad_placements = 0;   // placements with unknown or non-finite robots
  std::int64_t replacements = 0;     // replacement packets sent
  std::int64_t commands_sent = 0;    // VSSRef_Command datagrams (repeats included)
};

// One decision of the referee, as `vsss match` records them (CommandRecord).
struct Decision {
  std::int64_t tick = 0;  // control ticks since the first frame
  sim::RefereeCommand command;
};

class LeagueReferee {
 public:
  LeagueReferee(const LeagueRefereeOptions& options, std::ostream& log);
  // Referees until the game ends (true) or no frame came for idle_exit s (false).
  bool run();

  const sim::Referee& referee() const { return referee_; }
  const std::vector<Decision>& decisions() const { return decisions_; }
  const LeagueRefereeCounters& counters() const { return counters_; }

 private:
  void takeFrame(const WireFrame& f);
  void takePlacement(const std::string& bytes);
  void mirror(const WireFrame& f);
  std::optional<sim::Side> goalOf(const WireFrame& f);
  void apply(const sim::RefereeStep& step);
  void submitIfReady(bool deadline_passed);
  void sendCommand(const sim::RefereeCommand& c);
  void note(const std::string& text);

  LeagueRefereeOptions options_;
  std::ostream& log_;
  UdpSocket vision_;
  UdpSocket placements_;
  UdpSocket out_;
  sim::World world_;  // the mirror: the last frame's bodies at the frames' time
  sim::Referee referee_;
  bool started_ = false;
  std::int64_t first_tick_ = 0;  // the first frame's tick: the mirror counts from it
  std::int64_t last_tick_ = -1;  // of the mirror
  bool goal_latched_ = false;    // the ball is in a goal already reported
  // A restart asked for placements: the teams' answers until submitted.
  bool awaiting_ = false;
  double awaiting_until_ = 0.0;  // mirror time, s
  std::array<std::optional<sim::TeamPlacement>, sim::kTeams> proposals_;
  std::array<bool, sim::kTeams> answered_{};
  double last_sent_at_ = 0.0;  // mirror time of the last command sent
  std::vector<Decision> decisions_;
  LeagueRefereeCounters counters_;
  int logged_ = 0;
};

}  // namespace vsss::net
