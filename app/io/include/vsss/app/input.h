#pragma once
// The input contract (docs/INPUT.md), kept in one place: numbers are read strictly (the whole
// text, decimal, finite, inside a documented range with its unit), input files must be regular
// files below a size cap and are read with a bound, and YAML documents refuse duplicate keys and
// extra documents. Every failure is a std::invalid_argument (exit 2) naming the flag or the file.
#include <cstdint>
#include <string>
#include <string_view>

#include <cxxopts.hpp>

namespace YAML {
class Node;
}

namespace vsss::app {

// A closed (or, with `above`, left-open) range [lo, hi] of a number with its unit, for messages.
struct NumberRange {
  double lo;
  double hi;
  std::string_view unit;  // "s", "m", "rad", "" (a count)
  bool above = false;     // true: lo itself is excluded, (lo, hi]
};

// "in (0, 1200] s"
std::string describe(const NumberRange& r);

// Strict decimal number: optional sign, digits with an optional fraction, an optional exponent;
// nothing before or after. No hex, inf, nan, spaces or trailing characters. Throws
// std::invalid_argument "<what> '<text>' is not a decimal number" or "... is outside <range>".
double parseNumber(std::string_view text, std::string_view what, const NumberRange& range);
// Strict decimal whole number (no fraction, no exponent) inside [lo, hi].
std::int64_t parseWhole(std::string_view text, std::string_view what, std::int64_t lo,
                        std::int64_t hi, std::string_view unit = "");
// A seed: a decimal whole number in 0..2^64-1.
std::uint64_t parseSeed(std::string_view text, std::string_view what);

// The same for a cxxopts flag declared as cxxopts::value<std::string>() (with a default or
// present); `name` without dashes. Messages name "--name".
double flagNumber(const cxxopts::ParseResult& args, const std::string& name,
                  const NumberRange& range);
std::int64_t flagWhole(const cxxopts::ParseResult& args, const std::string& name, std::int64_t lo,
                       std::int64_t hi, std::string_view unit = "");
std::uint64_t flagSeed(const cxxopts::ParseResult& args, const std::string& name);

// The ranges every command and file shares (docs/INPUT.md), by what a VSSS game can mean.
namespace limits {
inline constexpr NumberRange kGameSeconds{0.0, 1200.0, "s", true};  // 10 min + overtime, x1.5
inline constexpr NumberRange kSimSeconds{0.0, 3600.0, "s", true};   // vsss sim: up to an hour
inline constexpr NumberRange kVisionNoise{0.0, 0.1, "m"};  // SD; 10 cm is already no vision
inline constexpr NumberRange kHeadingNoise{0.0, 3.14159265358979, "rad"};  // SD, up to pi
inline constexpr std::int64_t kMaxLatencyTicks = 60;                       // 1 s at 60 Hz
inline constexpr std::int64_t kMaxGames = 100000;                          // per tournament
inline constexpr std::int64_t kMaxJobs = 256;                              // threads
inline constexpr NumberRange kRecordingTime{0.0, 86400.0, "s"};  // --from/--to of a recording
}  // namespace limits

// Size caps of the input formats, bytes.
inline constexpr std::uintmax_t kMaxScenarioBytes = 1u << 20;     // 1 MiB; shipped ones < 4 KiB
inline constexpr std::uintmax_t kMaxPhysicsBytes = 64u << 10;     // 64 KiB; a full profile ~ 2 KiB
inline constexpr std::uintmax_t kMaxTreeBytes = 4u << 20;         // 4 MiB; the coach tree ~ 10 KiB
inline constexpr std::uintmax_t kMaxManifestBytes = 64u << 10;    // 64 KiB; one is < 1 KiB
inline constexpr std::uintmax_t kMaxGamesBytes = 256u << 20;      // 256 MiB; ~1.5 KiB per game
inline constexpr std::uintmax_t kMaxRecordingBytes = 2ull << 30;  // 2 GiB; 600 s is ~ 40 MiB

// Throws std::invalid_argument "<path>: ..." unless `path` names a regular file (symlinks are
// followed) of at most `max_bytes`. Returns its size.
std::uintmax_t checkInputFile(const std::string& path, std::uintmax_t max_bytes);
// Reads a whole regular file of at most `max_bytes`, never more even if it grows meanwhile.
std::string readInputFile(const std::string& path, std::uintmax_t max_bytes);

// Parses exactly one YAML document from `text`: a syntax error, a second document or a mapping
// with a duplicate key (at any depth) throws std::invalid_argument "<file>:line:col: ...".
YAML::Node loadYamlDocument(const std::string& text, const std::string& file);

}  // namespace vsss::app
