#pragma once
// Tournaments: many independent games between two policies, all planned from one seed, so the
// results depend only on the settings, never on how many threads play them, in which order they
// finish or how the games are split into shards. docs/TOURNAMENT.md describes the scheme.
//
// Every result is from the point of view of the *first* named policy (`--blue`), whatever colour
// it wears in a game: the policies swap colours inside each pair of games.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vsss/app/physics.h"
#include "vsss/app/policies.h"
#include "vsss/app/stats.h"
#include "vsss/sim/match.h"

namespace vsss::app {

struct TournamentSettings {
  std::string first;            // policy named by --blue; the statistics take its side
  std::string second;           // policy named by --yellow
  int games = 250;              // > 0
  std::uint64_t seed = 1;       // the tournament seed; each game's seed is derived from it
  double duration = 600.0;      // s of play per game (two halves), > 0
  double vision_noise = 0.002;  // m, Gaussian on positions, >= 0
  double heading_noise = 0.01;  // rad, Gaussian on headings, >= 0
  // What the two specs stood for (tree files and their hashes); filled by validate().
  PolicyInfo first_info;
  PolicyInfo second_info;
  // --physics: a profile name or a YAML file.
  std::string physics = "firasim";
  // The profile as validate() read it, once, for every game; compared by its values' hash, so
  // a resume or merge of games played in another world is refused.
  LoadedPhysics loaded_physics;
  bool operator==(const TournamentSettings&) const = default;
};

// Throws UsageError naming the first bad value (unknown policy, games < 1, ...); fills
// first_info and second_info (reading each tree once) and loaded_physics (reading the profile
// once; a profile file also gets smokeRunPhysics, so a world it cannot simulate is refused
// before the first game).
void validate(TournamentSettings& s);

// A share of a tournament: the games i with i % count == index.
struct Shard {
  int index = 0;  // 0 <= index < count
  int count = 1;  // >= 1
  bool operator==(const Shard&) const = default;
};

// Parses "K/N" (0 <= K < N <= 100000, the most games a tournament has); throws UsageError
// otherwise.
Shard parseShard(const std::string& text);
// The game indices of `shard`, ascending.
std::vector<int> shardGames(int games, const Shard& shard);

// How one game is set up; a pure function of the settings and the game's index.
struct GamePlan {
  int index = 0;
  std::uint64_t seed = 0;
  sim::Team first_colour = sim::Team::Blue;   // the colour the first policy wears
  sim::Team first_left = sim::Team::Blue;     // the colour defending -x in the first half
  sim::Team first_kickoff = sim::Team::Blue;  // the colour kicking off first (drawn from seed)
  bool operator==(const GamePlan&) const = default;
};

// Game i's seed: the (i+1)-th output of SplitMix64 started at the tournament seed, i.e.
// mix(seed + (i + 1) * 0x9e3779b97f4a7c15) with SplitMix64's finaliser. Distinct for distinct i.
std::uint64_t gameSeed(std::uint64_t tournament_seed, int index);
// Colours swap inside each pair of games (2p, 2p+1); the starting sides alternate between pairs,
// so each four games cover every (colour, starting side) combination of the first policy once.
GamePlan planGame(const TournamentSettings& s, int index);
sim::MatchConfig matchConfig(const TournamentSettings& s, const GamePlan& plan);

// Restarts given for fouls, by the colour that takes them (kickoffs after goals are not fouls).
struct FoulCounts {
  std::array<int, sim::kTeams> penalty_kicks{};
  std::array<int, sim::kTeams> goal_kicks{};
  int free_balls = 0;
  bool operator==(const FoulCounts&) const = default;
};

struct GameRecord {
  GamePlan plan;
  std::string blue;  // policy specs by colour
  std::string yellow;
  std::array<std::string, sim::kTeams> tree{};       // by colour: the BT coach's tree file
  std::array<std::string, sim::kTeams> tree_hash{};  // by colour: its FNV-1a hash ("" if none)
  sim::Score score;                                  // by colour; annulled goals do not count
  std::vector<sim::GoalRecord> goals;                // including annulled ones, in order
  FoulCounts fouls;
  std::array<sim::PolicyCounters, sim::kTeams> counters{};
  std::int64_t ticks = 0;
  double time = 0.0;  // s simulated (play plus stoppages)
  bool finished = false;
  std::uint64_t final_hash = 0;
  sim::MatchStatistics stats;  // by colour
  std::string physics;         // the profile and its hash (sim::describePhysics)

  int firstGoals() const { return score.of(plan.first_colour); }
  int secondGoals() const { return score.of(sim::other(plan.first_colour)); }
  int difference() const { return firstGoals() - secondGoals(); }  // first minus second
  bool operator==(const GameRecord&) const = default;
};

// Plays one game on the calling thread.
GameRecord playGame(const TournamentSettings& s, const GamePlan& plan);

// Called once per finished game, never concurrently, in the order games finish.
using GameDone = std::function<void(const GameRecord&)>;

// Plays the games `indices` on `jobs` threads (>= 1) and returns their records in the order of
// `indices`, whatever order they finish in. The first exception from a game stops the others
// and is rethrown. Once `*stop` is true no game starts; the games in hand finish and the result
// is the finished prefix of `indices` (an interrupted run that a rerun resumes).
std::vector<GameRecord> playGames(const TournamentSettings& s, const std::vector<int>& indices,
                                  int jobs, const GameDone& done = {},
                                  const std::atomic<bool>* stop = nullptr);

// One line of games.jsonl (no newline) and back. gameFromJson throws std::invalid_argument for
// a line this version did not write.
std::string gameToJson(const GameRecord& g);
GameRecord gameFromJson(const std::string& line);

// The report's numbers, from the first policy's point of view.
struct TeamGoals {
  int total = 0;
  int max_in_game = 0;
  double mean = 0.0;    // goals per game
  double sd = 0.0;      // sample (n - 1)
  double sd_pop = 0.0;  // population (n), as the paper's figure uses
};

// A per-game quantity over the games: mean and sample sd (n - 1).
struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

// Game statistics per game (docs/TOURNAMENT.md#game-statistics); by_team [0] is the first
// policy, [1] the second; thirds are the first policy's defensive, middle and attacking thirds.
struct GameStatistics {
  Moments goals;  // both teams
  std::array<Moments, 2> team_goals, shots_on_target, saves, possession, robot_speed;
  Moments free_balls, penalty_kicks, goal_kicks;  // both teams
  Moments ball_in_play;                           // fraction of the game's ticks
  Moments play_time;                              // s of GAME_ON
  Moments ball_speed;                             // m/s, mean over play
  std::array<Moments, 3> ball_in_third;           // s of play per game
};

// Games needed to detect a mean goal difference of `effect` (two-sided, 5 %, 80 % power) with
// the observed sd, next to the games this tournament has. Empty without two games.
struct PowerRow {
  double effect = 0.0;        // goals per game
  bool observed = false;      // the row of the observed mean difference
  std::optional<long> games;  // nullopt: not detectable (zero effect) or beyond 10^8
};
struct PowerAnalysis {
  double sd = 0.0;             // of the goal difference, sample
  double detectable = 0.0;     // goals: the effect these games detect with 80 % power
  std::vector<PowerRow> rows;  // the observed difference, then 0.1, 0.2, 0.5
};

struct TournamentSummary {
  int games = 0;
  int wins = 0;  // the first policy won
  int ties = 0;
  int losses = 0;
  Interval wins_ci;  // Wilson, 95 %, as ratios
  Interval ties_ci;
  Interval losses_ci;
  TeamGoals first;
  TeamGoals second;
  double difference_mean = 0.0;
  double difference_sd = 0.0;      // sample
  double difference_sd_pop = 0.0;  // population
  std::optional<TTest> ttest;      // of the difference against 0; needs two games
  std::map<int, int> histogram;    // goal difference -> games
  // Fairness checks: the mean difference and the games by the first policy's colour (indexed by
  // sim::index) and by its starting side (0: it defended -x first, 1: +x).
  std::array<double, sim::kTeams> difference_by_colour{};
  std::array<int, sim::kTeams> games_by_colour{};
  std::array<double, 2> difference_by_side{};
  std::array<int, 2> games_by_side{};
  int annulled_goals = 0;
  int unfinished = 0;
  FoulCounts fouls;  // summed, with [0] the restarts the first policy took and [1] the second's
  GameStatistics stats;
  PowerAnalysis power;
};

TournamentSummary summarize(const std::vector<GameRecord>& games);
// One line for the console: win/tie/loss ratios, goals, mean difference and its p-value.
std::string summaryLine(const TournamentSettings& s, const TournamentSummary& r);

// Wall-clock facts of a run; console and summary.json's "run" section only, never games.jsonl.
struct RunInfo {
  int jobs = 1;
  double wall_seconds = 0.0;
  // What wrote the reports (`vsss --version`'s text); report.md/.html say "Written by vsss
  // VERSION" when it is set. Left empty until the version string exists.
  std::string tool_version;
};

// The output directory of a tournament (or shard, or merge):
//   tournament.json      the manifest: settings, seed, shard, which games are here
//   games.jsonl          one line per game, ascending index
//   summary.json         statistics (plus a "run" section when `run` is given)
//   report.md / .html    the paper's tables beside this run's
//   goal_difference.png  the histogram with its normal fit (when built with vsss_render)
// Creates `dir`; throws std::runtime_error when a file cannot be written.
void writeTournament(const std::string& dir, const TournamentSettings& s, const Shard& shard,
                     const std::vector<GameRecord>& games, const std::optional<RunInfo>& run);
// The part of writeTournament after the manifest and the games: summary.json, the reports and the
// PNG.
void writeTournamentReport(const std::string& dir, const TournamentSettings& s, const Shard& shard,
                           const std::vector<GameRecord>& games, const std::optional<RunInfo>& run);

// Several pairings in one command (`--blue bt,bt:a.xml --yellow fsm`): each pairing is a
// complete tournament directory under the output directory; this writes the one table beside
// them: pairings.json, report.md and report.html.
struct PairingResult {
  std::string dir;  // the pairing's directory, relative to the output directory
  TournamentSettings settings;
  TournamentSummary summary;
  std::vector<std::uint64_t> final_hashes;  // by game: the table notes pairings that played alike
};
void writePairingsReport(const std::string& dir, const std::vector<PairingResult>& pairings,
                         const std::string& command);
// The table's sentence on one pairing: what its numbers show.
std::string pairingVerdict(const TournamentSettings& s, const TournamentSummary& r);
// A directory name for a pairing: "03-bt-no_reactive-vs-fsm".
std::string pairingDirName(int index, const std::string& first, const std::string& second);

// Reads a directory written by writeTournament. Throws std::invalid_argument naming the file
// (and line) on a missing or malformed file, or games that do not match the manifest's shard;
// also on an interrupted run (fewer games than the shard has) unless `allow_partial`, when the
// games are the first ones of the shard.
//
// With `allow_partial` (resuming), games.jsonl may also hold games appended after the manifest
// (a run killed before it saved), a last line cut short by the kill is not a game, and a damaged
// line does not throw: `damage` names it (file:line: why) and `games` is the valid prefix.
struct TournamentDir {
  std::string path;  // as given to readTournament
  TournamentSettings settings;
  Shard shard;
  std::vector<GameRecord> games;
  std::string damage;  // allow_partial only: the first unreadable game, "" if none
};
TournamentDir readTournament(const std::string& dir, bool allow_partial = false);

// tournament.json and games.jsonl alone (writeTournament's first part): a running tournament
// writes them before its games and then appends each finished game to games.jsonl.
void writeTournamentGames(const std::string& dir, const TournamentSettings& s, const Shard& shard,
                          const std::vector<GameRecord>& games);

// games.jsonl while games play: add() each finished game (in any order); the games are appended
// in the order of `indices` as soon as all before them are in, each line by one write (a kill -9
// loses only the games in hand), with an fsync at most every kSyncSeconds (a power cut loses at
// most those). The file must exist (writeTournamentGames). Throws EnvironmentError (disk full,
// read-only) naming the file and the OS's reason.
class GameLog {
 public:
  static constexpr double kSyncSeconds = 2.0;
  GameLog(const std::string& dir, std::vector<int> indices);
  ~GameLog();
  GameLog(const GameLog&) = delete;
  GameLog& operator=(const GameLog&) = delete;
  void add(const GameRecord& g);

 private:
  using Clock = std::chrono::steady_clock;  // when to fsync, never results
  [[noreturn]] void fail(const char* what) const;
  std::string path_;
  std::vector<int> indices_;
  std::size_t next_ = 0;                // position in indices_ of the next game to append
  std::map<int, std::string> pending_;  // finished games waiting for an earlier one
  int fd_ = -1;
  Clock::time_point last_sync_;
};

// How two tournaments' settings differ, for a refusal: both physics ids, both tree hashes, ...
std::string settingsDifference(const TournamentSettings& a, const TournamentSettings& b);

// Combines shard directories into what a single run would hold. Throws std::invalid_argument
// for shards of different tournaments, overlapping or missing shards.
TournamentDir mergeShards(const std::vector<TournamentDir>& shards);

}  // namespace vsss::app
