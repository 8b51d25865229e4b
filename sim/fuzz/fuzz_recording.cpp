// libFuzzer target for the recording reader: any file must load or throw RecordingError naming
// the file (exit 2). Anything else is a bug, and so is any sanitizer report, a hang or a
// recording that loads with an impossible state. docs/INPUT.md, "Fuzzing".
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "vsss/sim/recording.h"
#include "vsss/sim/state_limits.h"

namespace {

const std::string& scratch() {
  static const std::string file = [] {
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
    return (base / ("vsss-fuzz-recording-" + std::to_string(getpid()) + ".rec")).string();
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const vsss::sim::Recording rec = vsss::sim::Recording::load(scratch());
    for (const auto& s : rec.snapshots) {
      vsss::sim::SimConfig any_motor;
      any_motor.robot.max_wheel_speed = 1000.0;
      if (vsss::sim::checkWorldState(s.world, vsss::sim::FieldModel{}, any_motor)) {
        __builtin_trap();  // loaded an impossible state
      }
    }
  } catch (const vsss::sim::RecordingError&) {
  }
  return 0;
}
