#pragma once
// vsss serve's network side: the simulator and its referee behind the league's protocols
// (FIRASim vision and commands, VSSReferee commands and placements; docs/NETWORK.md). A remote
// team is one more sim::TeamPolicy (RemoteTeam), so the match loop does not know it is remote.
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "vsss/net/address.h"
#include "vsss/net/udp.h"
#include "vsss/net/wire.h"
#include "vsss/sim/match.h"

namespace vsss::net {

struct ServeOptions {
  // The league's default ports, on 127.0.0.1.
  Endpoint commands{0x7f000001, 20011};    // Packet from teams
  Endpoint placements{0x7f000001, 10004};  // VSSRef_Placement from teams
  std::array<Endpoint, sim::kTeams> vision{{{0x7f000001, 10002}, {0x7f000001, 10002}}};
  std::array<Endpoint, sim::kTeams> referee{{{0x7f000001, 10003}, {0x7f000001, 10003}}};
  std::vector<Endpoint> spectators;  // more vision destinations: the true state, untagged
  Reach reach;
  bool realtime = false;           // else lockstep
  double frame_timeout = 1.0;      // s of wall time a lockstep frame waits for a team
  double placement_timeout = 1.0;  // s of wall time to wait for a team's placement
  double resend_interval = 0.05;   // s: while waiting, frames and referee datagrams are resent
  // s of silence (simulated time, or wall time spent waiting for the team, whichever is longer)
  // after which a team's robots stop and the game stops waiting for it; nullopt: never.
  std::optional<double> command_timeout = 2.0;
  // s of silence (as above) after which the game is abandoned; nullopt: never.
  std::optional<double> give_up = 30.0;
  double connect_timeout = 10.0;           // s to wait for each remote team before the game
  sim::Team first_left = sim::Team::Blue;  // as MatchConfig::first_left
  bool replacement_free = false;           // --referee none: replacements are taken at any time
  int log_limit = 50;                      // drop lines printed; later drops are only counted
};

struct TeamLinkCounters {
  std::int64_t frames_sent = 0;
  std::int64_t command_packets = 0;  // packets that commanded this team's robots
  std::int64_t frame_timeouts = 0;   // lockstep waits that ran out
  std::int64_t placement_timeouts = 0;
  std::int64_t placements_received = 0;
  std::int64_t stale_packets = 0;    // answers to an older frame than one already applied
  std::int64_t late_placements = 0;  // placements when none was asked for (or too late)
  std::int64_t stopped_ticks = 0;    // ticks the command timeout held the robots still
  std::int64_t stops = 0;            // times the command timeout stopped the robots
  std::int64_t resends = 0;
  std::optional<Endpoint> peer;            // the address the team's first packet came from
  std::optional<Endpoint> placement_peer;  // placements from another address than peer
  std::int64_t strangers = 0;              // packets for this team from other addresses (dropped)
  std::optional<Endpoint> first_stranger;
};

struct NetCounters {
  std::int64_t datagrams = 0;        // received on the command and placement ports
  std::int64_t malformed = 0;        // not the message the port takes (truncated, garbage)
  std::int64_t wrong_team = 0;       // commands or placements for a team that is not remote
  std::int64_t unknown_robot = 0;    // robot ids outside 0-2
  std::int64_t bad_wheel_speed = 0;  // NaN, infinite or beyond kMaxWheelCommand
  std::int64_t bad_placement = 0;    // placements with bad values (kept: the referee's default)
  std::int64_t replacements_applied = 0;
  std::int64_t replacements_refused = 0;  // the referee does not allow them now
  std::int64_t replacements_invalid = 0;  // overlapping bodies, outside the field, bad values
  int inexact_headings = 0;  // observation headings the world frame could not carry exactly
  std::array<TeamLinkCounters, sim::kTeams> team{};
  std::optional<sim::Team> gave_up;  // the team whose silence ended the game (--give-up)
  double gave_up_after = 0.0;        // s of silence then
};

// rad/s. Wheel commands beyond this are taken as garbage and dropped; within it the world clamps
// them to the motor's top speed (sim_config.h). 1000 rad/s is about 9,500 RPM, far above any VSSS
// motor (TraveSim's 650 RPM = 68 rad/s).
inline constexpr double kMaxWheelCommand = 1000.0;

class Hub {
 public:
  Hub(const ServeOptions& options, std::array<bool, sim::kTeams> remote,
      const sim::FieldModel& field, std::ostream& log);

  bool remote(sim::Team t) const { return links_[index(t)].remote; }
  // Both teams remote with the same vision destination: one client drives both teams over one
  // stream of untagged frames (the true state) and one of untagged referee commands.
  static bool oneClient(const ServeOptions& options, std::array<bool, sim::kTeams> remote);
  bool oneClient() const { return one_client_; }
  const ServeOptions& options() const { return options_; }
  // Waits until every remote team has sent something, up to connect_timeout, sending each of
  // them (and the spectators) a frame of `before` every 1/60 s meanwhile, as FIRASim streams
  // from the start: clients that wait for vision before they speak find the server. False if
  // one is still silent (the game starts anyway; its silence counts from the kickoff).
  bool waitForTeams(const sim::WorldState& before);
  // Once the match exists (before that, first_left tells the sides). Silence counts from here.
  void attach(const sim::Match* match);
  // True once a team has been silent for give_up: the game should end (counters().gave_up).
  bool gaveUp() const { return counters_.gave_up.has_value(); }

  // What RemoteTeam forwards.
  void onReferee(sim::Team t, const sim::RefereeView& view, const sim::Observation& obs);
  std::optional<sim::TeamPlacement> placement(sim::Team t, const sim::RestartView& restart,
                                              const sim::Observation& obs);
  sim::TeamCommands frame(sim::Team t, const sim::Observation& obs);

  // Between ticks: replacements that arrived are applied (only with replacement_free: the
  // automatic referee places the bodies itself); spectators get the true state.
  void beforeStep(sim::Match& match);
  // After the game: the last referee datagrams, marked game over.
  void finish();

  const NetCounters& counters() const { return counters_; }
  // Where the hub listens (with port 0 in the options: the ports the kernel chose).
  Endpoint commandsEndpoint() const { return commands_.local(); }
  Endpoint placementsEndpoint() const { return placements_.local(); }

 private:
  struct Queued {
    sim::RefereeCommand command;
    Seen seen;
  };
  struct Link {
    bool remote = false;
    sim::TeamCommands in_force{};  // a robot's last command stays in force
    bool heard = false;            // anything received from this team yet
    double last_heard = 0.0;       // s simulated, when commands last arrived
    double waited = 0.0;   // s of wall time spent waiting for it in vain since it was last heard
    bool stopped = false;  // the command timeout holds the robots still
    std::int64_t last_answer_tick = -1;
    std::int64_t waiting_tick = -1;  // the lockstep frame waited for
    bool answered = false;
    std::uint32_t referee_sent = 0;    // RefereeTag.index of the next datagram
    std::vector<Queued> queue;         // commands seen this tick, sent with the next datagram
    std::vector<std::string> unacked;  // referee datagrams since the last answered frame
    std::string last_vision;
    bool awaiting_placement = false;
    std::uint32_t placement_index = 0;
    std::optional<WirePlacement> placement_reply;
    std::optional<Queued> last_sent;  // the last command sent, for datagrams without a new one
  };

  sim::Team leftTeam() const;
  void pump(double timeout_s);
  // s: the longer of simulated time since the team was last heard and wall time spent waiting
  // for it in vain since then (a team is not silent while the server makes it wait for another).
  double silence(const Link& l) const;
  bool fromPeer(sim::Team t, const Endpoint& from, const char* what);
  void takePacket(const std::string& bytes, const Endpoint& from);
  void takePlacement(const std::string& bytes, const Endpoint& from);
  void takeOneClientPacket(const WirePacket& packet,
                           const std::array<std::vector<WireCommand>, sim::kTeams>& valid,
                           const Endpoint& from);
  void flushReferee(sim::Team t, const std::optional<PlacementRequest>& request, bool game_over);
  void resend(sim::Team t, bool with_vision);
  void note(const std::string& text);
  void drop(const std::string& what, std::int64_t& counter);
  void send(const Endpoint& to, const std::string& bytes);
  std::optional<sim::TeamPlacement> ownPlacement(sim::Team t, const WirePlacement& p,
                                                 const sim::RestartView& restart);
  void applyReplacement(sim::Match& match, const WireReplacement& r);

  ServeOptions options_;
  sim::FieldModel field_;
  std::ostream& log_;
  UdpSocket commands_;
  UdpSocket placements_;
  UdpSocket out_;
  std::array<Link, sim::kTeams> links_{};
  const sim::Match* match_ = nullptr;
  double now_ = 0.0;  // s, simulated time of the last observation handled
  std::vector<WireReplacement> replacements_;
  bool one_client_ = false;
  std::int64_t shared_request_tick_ = -1;  // one client: the tick of the last placement request
  NetCounters counters_;
  int logged_ = 0;
};

// The TeamPolicy of a team whose software is on the other end of the hub.
class RemoteTeam : public sim::TeamPolicy {
 public:
  RemoteTeam(Hub& hub, sim::Team team) : hub_(hub), team_(team) {}
  std::string name() const override { return "remote"; }
  void onReferee(const sim::RefereeView& command, const sim::Observation& obs) override {
    hub_.onReferee(team_, command, obs);
  }
  std::optional<sim::TeamPlacement> proposePlacement(const sim::RestartView& restart,
                                                     const sim::Observation& obs) override {
    return hub_.placement(team_, restart, obs);
  }
  sim::TeamCommands tick(const sim::Observation& obs) override { return hub_.frame(team_, obs); }

 private:
  Hub& hub_;
  sim::Team team_;
};

struct ServeRun {
  sim::MatchResult result;
  std::int64_t frames = 0;
  double wall_s = 0.0;
  std::int64_t late_frames = 0;  // --realtime: frames that could not keep their wall time
};

// Plays `match` to its end through `hub`: lockstep, or 60 frames per wall second (1/dt).
ServeRun serveMatch(sim::Match& match, Hub& hub);

}  // namespace vsss::net
