// The input contract's shared helpers (docs/INPUT.md).
#include "vsss/app/input.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace vsss::app {
namespace {

// The shape of a decimal number: [+-]digits[.digits][(e|E)[+-]digits], or [+-].digits...
bool isDecimal(std::string_view s, bool whole) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (!whole && i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (!whole && i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

std::string shown(std::string_view text) {
  constexpr std::size_t kMax = 40;  // a hostile value may be long
  std::string out(text.substr(0, kMax));
  if (text.size() > kMax) out += "...";
  return "'" + out + "'";
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string flagValue(const cxxopts::ParseResult& args, const std::string& name) {
  return args[name].as<std::string>();
}

}  // namespace

std::string describe(const NumberRange& r) {
  std::string out =
      "in " + std::string(r.above ? "(" : "[") + number(r.lo) + ", " + number(r.hi) + "]";
  if (!r.unit.empty()) out += " " + std::string(r.unit);
  return out;
}

double parseNumber(std::string_view text, std::string_view what, const NumberRange& range) {
  const std::string w(what);
  if (!isDecimal(text, false)) {
    throw std::invalid_argument(w + " " + shown(text) + " is not a decimal number (" +
                                describe(range) + ")");
  }
  // The shape is checked above, so strtod (C locale: the CLI never calls setlocale) reads it all;
  // it gives +-HUGE_VAL past the double range and 0 or a denormal below it.
  const std::string copy(text);
  const double v = std::strtod(copy.c_str(), nullptr);
  const bool inside =
      std::isfinite(v) && (range.above ? v > range.lo : v >= range.lo) && v <= range.hi;
  if (!inside) {
    throw std::invalid_argument(w + " " + shown(text) + " is outside the allowed range: must be " +
                                describe(range));
  }
  return v;
}

std::int64_t parseWhole(std::string_view text, std::string_view what, std::int64_t lo,
                        std::int64_t hi, std::string_view unit) {
  const std::string w(what);
  const std::string range = "in " + std::to_string(lo) + ".." + std::to_string(hi) +
                            (unit.empty() ? "" : " " + std::string(unit));
  if (!isDecimal(text, true)) {
    throw std::invalid_argument(w + " " + shown(text) + " is not a decimal whole number (" + range +
                                ")");
  }
  const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc() || end != digits.data() + digits.size() || v < lo || v > hi) {
    throw std::invalid_argument(w + " " + shown(text) + " is outside the allowed range: must be " +
                                range);
  }
  return v;
}

std::uint64_t parseSeed(std::string_view text, std::string_view what) {
  const std::string w(what);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || text.front() < '0' || text.front() > '9' || ec != std::errc() ||
      end != text.data() + text.size()) {
    throw std::invalid_argument(
        w + " " + shown(text) +
        " is not a seed (a decimal whole number in 0..18446744073709551615)");
  }
  return v;
}

double flagNumber(const cxxopts::ParseResult& args, const std::string& name,
                  const NumberRange& range) {
  return parseNumber(flagValue(args, name), "--" + name, range);
}

std::int64_t flagWhole(const cxxopts::ParseResult& args, const std::string& name, std::int64_t lo,
                       std::int64_t hi, std::string_view unit) {
  return parseWhole(flagValue(args, name), "--" + name, lo, hi, unit);
}

std::uint64_t flagSeed(const cxxopts::ParseResult& args, const std::string& name) {
  return parseSeed(flagValue(args, name), "--" + name);
}

std::uintmax_t checkInputFile(const std::string& path, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw std::invalid_argument(path + ": no such file");
  if (!fs::is_regular_file(st)) {
    const char* kind = fs::is_directory(st)                                 ? "a directory"
                       : fs::is_fifo(st)                                    ? "a FIFO"
                       : fs::is_character_file(st) || fs::is_block_file(st) ? "a device"
                       : fs::is_socket(st)                                  ? "a socket"
                                                                            : "not a regular file";
    throw std::invalid_argument(path + ": not a regular file (" + kind + ")");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw std::invalid_argument(path + ": cannot read its size (" + ec.message() + ")");
  if (size > max_bytes) {
    throw std::invalid_argument(path + ": " + std::to_string(size) + " bytes, more than the " +
                                std::to_string(max_bytes) + " this format allows");
  }
  return size;
}

std::string readInputFile(const std::string& path, std::uintmax_t max_bytes) {
  checkInputFile(path, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot read");
  std::string text;
  std::vector<char> chunk(1 << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw std::invalid_argument(path + ": more than the " + std::to_string(max_bytes) +
                                  " bytes this format allows");
    }
  }
  if (in.bad()) throw std::invalid_argument(path + ": read error");
  return text;
}

namespace {

[[noreturn]] void yamlFail(const std::string& file, const YAML::Mark& m, const std::string& what) {
  throw std::invalid_argument(file + ":" + std::to_string(m.line + 1) + ":" +
                              std::to_string(m.column + 1) + ": " + what);
}

// Aliases share nodes, so a walk could visit a node many times (a "billion laughs" file): the
// walk stops past this many visits.
constexpr std::size_t kMaxYamlVisits = 1u << 20;

void refuseDuplicates(const YAML::Node& n, const std::string& file, std::size_t& visits) {
  if (++visits > kMaxYamlVisits) {
    yamlFail(file, n.Mark(),
             "too many nodes (aliases expanding?); at most " + std::to_string(kMaxYamlVisits));
  }
  if (n.IsSequence()) {
    for (const auto& item : n) refuseDuplicates(item, file, visits);
  } else if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first);
      if (!seen.insert(key).second) yamlFail(file, kv.first.Mark(), "duplicate key '" + key + "'");
      refuseDuplicates(kv.first, file, visits);
      refuseDuplicates(kv.second, file, visits);
    }
  }
}

}  // namespace

namespace {

// Counts documents and notes where the second starts; builds nothing.
struct DocumentCounter : YAML::EventHandler {
  int documents = 0;
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents == 2) second = m;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node loadYamlDocument(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // A second document? At most two parser steps: yaml-cpp's LoadAll loops for ever on some
    // malformed input (the fuzzer's ",\t"), adding empty documents.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    parser.HandleNextDocument(counter);
    if (parser.HandleNextDocument(counter) && counter.documents >= 2) {
      yamlFail(file, counter.second,
               "a second YAML document ('---'): a file holds exactly one document");
    }
  } catch (const YAML::Exception& e) {
    yamlFail(file, e.mark, e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw std::invalid_argument(file + ":1:1: empty (no YAML document)");
  }
  std::size_t visits = 0;
  refuseDuplicates(root, file, visits);
  return root;
}

}  // namespace vsss::app
