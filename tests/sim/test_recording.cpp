#include <catch2/catch.hpp>

#include <fstream>

#include "vsss/sim/recording.h"

using namespace vsss::sim;

namespace {

Recording sample() {
  Recording r;
  r.info = {9, 1.0 / 60, "bt", "fsm", "a test"};
  for (int k = 0; k < 3; ++k) {
    Snapshot s;
    s.world.tick = k;
    s.world.time = k / 60.0;
    s.world.ball.position = {0.1 * k, -0.2};
    s.command = {Foul::GameOn, std::nullopt, Quadrant::None, Half::First, k / 60.0};
    s.targets[1][2] = Vec2{0.5, 0.5};
    r.snapshots.push_back(s);
  }
  r.events.push_back({1, EventKind::Referee, Team::Yellow, "KICKOFF yellow"});
  r.label_changes.push_back(
      {1, Team::Blue, {{"Goalkeeper", "Striker", "Assistant"}, "attacking", "Root/A"}});
  return r;
}

std::string pathFor(const char* name) {
  return std::string(VSSS_BINARY_DIR "/") + name;
}

}  // namespace

TEST_CASE("a recording saves and loads back equal") {
  const Recording r = sample();
  r.save(pathFor("rec_roundtrip.rec"));
  CHECK(Recording::load(pathFor("rec_roundtrip.rec")) == r);
  CHECK(r.labels(Team::Blue, 0).robots[0].empty());
  CHECK(r.labels(Team::Blue, 2).robots[0] == "Goalkeeper");
  CHECK(r.indexAt(1.5 / 60) == 1);
}

TEST_CASE("loading refuses a missing file, another format, another version and truncation") {
  const std::string path = pathFor("rec_bad.rec");
  sample().save(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& b) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << b;
  };
  auto error = [&] {
    try {
      Recording::load(path);
    } catch (const RecordingError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };

  CHECK_THROWS_WITH(Recording::load(pathFor("does_not_exist.rec")),
                    pathFor("does_not_exist.rec") + ": cannot open the recording");
  write("hello, world, this is not a recording");
  CHECK(error() == path + ": not a vsss recording");
  std::string other_version = bytes;
  other_version[8] = 7;
  write(other_version);
  CHECK(error() == path + ": recording version 7; this build reads version 2");
  write(bytes.substr(0, bytes.size() / 2));
  CHECK(error().find(path + ": truncated") == 0);
  write(bytes.substr(0, bytes.size() - 3));
  CHECK(error() == path + ": truncated (the end marker is missing)");
}
