#include <catch2/catch.hpp>

#include <fstream>
#include <limits>

#include "vsss/sim/recording.h"

using namespace vsss::sim;

namespace {

Recording sample() {
  Recording r;
  r.info = {9, 1.0 / 60, "bt", "fsm", "a test", "firasim 0123", "0.1.0 abc1234 Release"};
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

TEST_CASE(
    "a recording names the build that wrote it, and version 2 files (without one) still load") {
  Recording r = sample();
  const std::string path = pathFor("rec_v2.rec");
  r.save(path);
  CHECK(Recording::load(path).info.build == "0.1.0 abc1234 Release");
  // A version 2 file is a version 3 file without the build string (a u32 length and its bytes)
  // after the physics string: the header is magic (8), version (4), seed (8), dt (8), 5 strings.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::size_t at = 8 + 4 + 8 + 8;
  for (const std::string* s :
       {&r.info.blue_policy, &r.info.yellow_policy, &r.info.description, &r.info.physics}) {
    at += 4 + s->size();
  }
  bytes.erase(at, 4 + r.info.build.size());
  bytes[8] = 2;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  r.info.build.clear();
  CHECK(Recording::load(path) == r);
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
  CHECK(error() == path + ": recording version 7; this build reads versions 2 to 3");
  write(bytes.substr(0, bytes.size() / 2));
  CHECK(error().find(path + ": truncated") == 0);
  write(bytes.substr(0, bytes.size() - 3));
  CHECK(error() == path + ": truncated (the end marker is missing)");
}

TEST_CASE(
    "loading refuses impossible numbers: NaN, infinities, bodies off the field, huge counts") {
  const std::string path = pathFor("rec_nan.rec");
  auto error = [&](const Recording& r) {
    r.save(path);
    try {
      Recording::load(path);
    } catch (const RecordingError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Recording r = sample();
  r.snapshots[1].world.ball.position.x = nan;  // rendered once as "t nan..nan s", exit 0
  CHECK(error(r) == path + ": snapshot 1: the ball has a non-finite position");
  r = sample();
  r.snapshots[2].world.time = inf;
  CHECK(error(r) == path + ": snapshot 2: the world's time inf s is not a finite time >= 0");
  r = sample();
  r.snapshots[2].world.time = 7.0;
  CHECK(error(r) == path + ": snapshot 2: time 7.000000 s is not tick x dt");
  r = sample();
  r.info.dt = nan;
  CHECK(error(r) == path + ": corrupt (dt is not in (0, 1] s)");
  r = sample();
  r.snapshots[0].world.robot(Team::Yellow, 2).pose.position = {5.0, 0.0};
  CHECK(error(r) == path + ": snapshot 0: yellow robot 2 at (5, 0) m is outside the field");
  r = sample();
  r.snapshots[0].world.robot(Team::Blue, 1).velocity = {1e300, 0.0};
  CHECK(error(r) ==
        path + ": snapshot 0: blue robot 1 moves at 1e+300 m/s, more than the 5 m/s possible");
  r = sample();
  r.snapshots[0].targets[0][0] = Vec2{inf, 0.0};
  CHECK(error(r) == path + ": snapshot 0: a robot's target is not a finite point near the field");
  r = sample();
  r.events.push_back({99, EventKind::Note, std::nullopt, "late"});
  CHECK(error(r) == path + ": corrupt (an event at tick 99 out of order or range)");

  // A count that the file cannot hold is refused before anything is allocated for it.
  sample().save(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t count_at = 8 + 4 + 8 + 8 + (4 + 2) + (4 + 3) + (4 + 6) +
                               (4 + sample().info.physics.size()) +
                               (4 + sample().info.build.size());  // after the info
  REQUIRE(bytes[count_at] == 3);
  bytes[count_at + 3] = 0x01;  // 2^24 + 3 snapshots: gigabytes if believed
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  CHECK_THROWS_WITH(Recording::load(path),
                    path +
                        ": truncated or corrupt (16777219 snapshots cannot fit in the rest of "
                        "the file)");
}
