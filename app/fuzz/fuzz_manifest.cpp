// libFuzzer target for the tournament directory reader (what `vsss merge` and a resumed run read):
// the input is tournament.json, then a blank line, then games.jsonl. It must read or throw
// std::invalid_argument naming the file (exit 2); anything else is a bug. docs/INPUT.md.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "vsss/app/tournament.h"

namespace {

// A directory of this process in memory-backed storage when there is one.
const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
    auto d = base / ("vsss-fuzz-manifest-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto split = text.find("\n\n");
  const std::string manifest = text.substr(0, split);
  const std::string games = split == std::string::npos ? "" : text.substr(split + 2);
  std::ofstream(scratch() / "tournament.json", std::ios::binary | std::ios::trunc) << manifest;
  std::ofstream(scratch() / "games.jsonl", std::ios::binary | std::ios::trunc) << games;
  try {
    const vsss::app::TournamentDir t = vsss::app::readTournament(scratch().string(), true);
    if (t.settings.games < 1 || t.games.size() > static_cast<std::size_t>(t.settings.games)) {
      __builtin_trap();  // read, but the contract does not hold
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
