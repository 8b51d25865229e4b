#pragma once
// vsss play's network side: one of our team policies as a client of FIRASim and VSSReferee (or
// of vsss serve). It reads vision and referee commands, answers placement requests and sends
// wheel commands. docs/NETWORK.md.
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "vsss/net/address.h"
#include "vsss/net/udp.h"
#include "vsss/net/wire.h"
#include "vsss/sim/sim_config.h"
#include "vsss/sim/team_policy.h"

namespace vsss::net {

// Which goal the team defends at kickoff when the server does not say (FIRASim, VSSReferee:
// VSSRef_Command carries no side). vsss serve's tags say it on every datagram and always win.
enum class SideRule : std::uint8_t {
  Auto,   // blue defends -x (the league's default, VSSReferee's blueIsLeftSide)
  Left,   // this team defends -x
  Right,  // this team defends +x
};

// True for the halves played at the other ends from the kickoff's when a referee swaps sides at
// half time (--swap-at-half): the second half and the second half of overtime.
bool swappedHalf(sim::Half h);
// True when a HALT in this half ends the game (VSSReferee sends HALT when its last half ends):
// the second half, the second half of overtime and the shoot-out. A HALT in another half is a
// pause.
bool lastHalf(sim::Half h);

struct PlayOptions {
  sim::Team team = sim::Team::Blue;
  Endpoint vision{0x7f000001, 10002};      // listen: Environment
  Endpoint referee{0x7f000001, 10003};     // listen: VSSRef_Command
  Endpoint commands{0x7f000001, 20011};    // send: Packet
  Endpoint placements{0x7f000001, 10004};  // send: VSSRef_Placement
  Reach reach;
  SideRule side = SideRule::Auto;
  bool swap_at_half = false;  // the untagged referee swaps ends at half time (swappedHalf)
  double idle_exit = 0.0;     // s without any datagram before giving up; 0: never
  double referee_wait = 1.0;  // s a frame waits for referee datagrams it says came first
  double dt = 1.0 / 60.0;     // s per tick of vsss serve's frames
  sim::FieldModel field;
  sim::RobotModel robot;
  int log_limit = 50;
};

struct PlayCounters {
  std::int64_t frames = 0;             // frames the policy ticked on
  std::int64_t duplicate_frames = 0;   // the same frame again (answered again in lockstep)
  std::int64_t old_frames = 0;         // out of order: older than one already handled
  std::int64_t lost_frames = 0;        // gaps in the frame sequence
  std::int64_t referee_commands = 0;   // commands handed to the policy
  std::int64_t duplicate_referee = 0;  // repeats of a command already handled
  std::int64_t placements_sent = 0;
  std::int64_t malformed = 0;            // datagrams that are not the port's message
  std::int64_t referee_waits = 0;        // frames that gave up waiting for referee datagrams
  bool halted = false;                   // the game ended on the referee's HALT in its last half
  std::optional<Endpoint> vision_from;   // the first sender of vision (the server bound to)
  std::optional<Endpoint> referee_from;  // the first sender of referee commands
  std::int64_t strangers = 0;  // datagrams from another address than that first sender (kept)
};

class PlayClient {
 public:
  PlayClient(const PlayOptions& options, std::unique_ptr<sim::TeamPolicy> policy,
             std::ostream& log);

  // Plays until the game is over (true: vsss serve's game-over tag, or the referee's HALT in the
  // last half), idle_exit passes or `stop` is set (false).
  bool run(const std::atomic<bool>* stop = nullptr);
  const PlayCounters& counters() const { return counters_; }

 private:
  void note(const std::string& text);
  void sendCommands(const sim::TeamCommands& c, std::optional<CommandTag> tag);
  void takeReferee(const std::string& bytes);
  void drainReferee();
  void sendHello();  // before the game: the team is here (vsss serve binds its address)  // every
                     // referee datagram waiting, in order
  void processTagged(const RefereeMessage& m);
  void processLeague(const sim::RefereeCommand& c);
  void answerPlacement(const sim::RestartView& view, const sim::Observation& obs, sim::Team left,
                       std::optional<std::uint32_t> index);
  bool takeVision(const Vision& v);  // false: kept aside until referee datagrams arrive
  void tickTagged(const Vision& v);
  void tickLeague(const WireFrame& f);
  sim::Team leagueLeftTeam() const;
  void noteSender(const Endpoint& from, std::optional<Endpoint>& first, const char* what);

  PlayOptions options_;
  std::unique_ptr<sim::TeamPolicy> policy_;
  std::ostream& log_;
  UdpSocket vision_;
  UdpSocket referee_;
  UdpSocket out_;
  PlayCounters counters_;
  int logged_ = 0;

  // Lockstep (vsss serve's tagged datagrams).
  std::uint32_t next_referee_ = 0;
  std::map<std::uint32_t, RefereeMessage> early_referee_;  // arrived before their turn
  std::map<std::uint32_t, std::string> placement_replies_;
  std::int64_t last_tick_ = -1;
  std::string last_answer_;
  std::optional<Vision> held_frame_;  // waits for the referee datagrams it counts
  double held_since_ = 0.0;
  bool game_over_ = false;

  // Both: the referee's last command (world frame).
  sim::RefereeCommand last_command_;
  bool referee_heard_ = false;

  // League servers (FIRASim, VSSReferee): frames by `step`, side by rule.
  std::int64_t last_step_ = -1;
  std::int64_t league_ticks_ = 0;
  WireFrame last_frame_;
  std::optional<sim::Observation> last_obs_;
};

}  // namespace vsss::net
