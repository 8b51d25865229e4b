// What a reader of a failure report needs to see in a frame: labels that never cover each
// other, the robot the failed expectation is about, which way a reversing robot moves, and the
// active leaf of a decision path.
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "frame_fixtures.h"
#include "vsss/render/backend.h"
#include "vsss/render/frame.h"
#include "vsss/render/palette.h"
#include "vsss/render/text.h"

using namespace vsss::render;
using vsss::sim::Team;

namespace {

const Text& textOf(const Scene& s, const std::string& tag) {
  const Item* item = s.find(tag);
  REQUIRE(item != nullptr);
  REQUIRE(std::holds_alternative<Text>(item->shape));
  return std::get<Text>(item->shape);
}

// The pixel boxes of the six labels, as tessellation draws them.
std::vector<Rect> labelBoxes(const Scene& s) {
  std::vector<Rect> boxes;
  for (const Item* item : s.findAll("label ")) {
    const Text& t = std::get<Text>(item->shape);
    boxes.push_back(placeText(t, s.view.toPixel(t.anchor)).box);
  }
  return boxes;
}

bool overlap(const Rect& a, const Rect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// A kick-off line-up: each team's three robots a robot's width apart, with long role names.
FrameInput crowded() {
  FrameInput in = test::sampleFrame();
  auto& w = in.snapshot.world;
  for (int id = 0; id < 3; ++id) {
    w.robot(Team::Blue, id).pose = {{-0.20, 0.08 * (id - 1)}, 0.0};
    w.robot(Team::Yellow, id).pose = {{0.12, 0.08 * (id - 1) + 0.02}, 3.14};
  }
  in.labels[0].robots = {"PenaltyKicker", "PenaltyDefender", "Goalkeeper"};
  in.labels[1].robots = {"Fullback", "Wingback", "Goalkeeper"};
  return in;
}

}  // namespace

TEST_CASE("labels of robots standing close together never overlap; moved ones get leader lines") {
  const Scene s = buildFrameScene(crowded(), {}, {});
  const std::vector<Rect> boxes = labelBoxes(s);
  REQUIRE(boxes.size() == 6);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      INFO(i << " and " << j);
      CHECK_FALSE(overlap(boxes[i], boxes[j]));
    }
  }
  CHECK_FALSE(s.findAll("leader ").empty());
  // Where there is room the label stays right below its robot, without a leader line.
  const Scene apart = buildFrameScene(test::sampleFrame(), {}, {});
  CHECK(apart.findAll("leader ").empty());
  const Text& t = textOf(apart, "label blue 1");
  const Vec2 robot =
      apart.view.toPixel(test::sampleFrame().snapshot.world.robot(Team::Blue, 1).pose.position);
  const Rect box = placeText(t, apart.view.toPixel(t.anchor)).box;
  CHECK(box.y0 > robot.y);
  CHECK(box.x0 < robot.x);
  CHECK(box.x1 > robot.x);
}

TEST_CASE("the robot a failed expectation is about is ringed, in the frame and the legend") {
  FrameOptions o;
  CHECK(buildFrameScene(test::sampleFrame(), {}, o).findAll("subject").empty());
  o.subject = std::pair{Team::Yellow, 1};
  const FrameInput in = test::sampleFrame();
  const Scene s = buildFrameScene(in, {}, o);
  REQUIRE(s.find("subject yellow 1") != nullptr);
  const Image image = makeBackend()->draw(s);
  // On the ring, level with the robot's centre, just inside the ring's outer edge.
  const auto& ring = std::get<Circle>(s.find("subject yellow 1")->shape);
  const Vec2 c = s.view.toPixel(in.snapshot.world.robot(Team::Yellow, 1).pose.position);
  const double r = ring.radius * s.view.scale_x;
  CHECK(image.at(static_cast<int>(c.x + r), static_cast<int>(c.y)) == palette::kSubject);
  CHECK(buildLegendScene(800).find("legend failed expectation's robot") != nullptr);
}

TEST_CASE("a robot driving backwards shows an arrow along its velocity; one driving forwards not") {
  FrameInput in = test::sampleFrame();
  auto& blue0 = in.snapshot.world.robot(Team::Blue, 0);  // at (-0.62, 0), heading +x
  blue0.pose = {{-0.40, 0.0}, 0.0};
  blue0.velocity = {0.5, 0.0};
  CHECK(buildFrameScene(in, {}, {}).findAll("backwards").empty());
  blue0.velocity = {-0.5, 0.0};
  const Scene s = buildFrameScene(in, {}, {});
  REQUIRE(s.find("backwards blue 0") != nullptr);
  const Image image = makeBackend()->draw(s);
  // Behind the robot (the way it is moving), on the arrow's shaft.
  const Vec2 behind = s.view.toPixel({-0.40 - 0.075, 0.0});
  CHECK(image.at(static_cast<int>(behind.x), static_cast<int>(behind.y)) == palette::kBackwards);
  CHECK(buildLegendScene(800).find("legend driving backwards: velocity arrow") != nullptr);
}

TEST_CASE("the path footer keeps the active leaf and shows a SubTree's name once") {
  FrameInput in = test::sampleFrame();
  in.labels[0].active_path =
      "BehaviorTree > RolesSwapper > RolesSwapper > ReactiveSequence > Fallback > Sequence > "
      "Fallback > Sequence > IsBallInOurHalf > Fallback > ChaseBallWithAVeryLongName: RUNNING";
  FrameOptions o;
  o.overlays.active_path = true;
  const Scene s = buildFrameScene(in, {}, o);
  const Text& t = textOf(s, "path blue");
  CHECK(t.text.rfind("blue path: ...", 0) == 0);
  CHECK(t.text.size() >= std::string(" > ChaseBallWithAVeryLongName: RUNNING").size());
  CHECK(t.text.substr(t.text.size() - 38) == " > ChaseBallWithAVeryLongName: RUNNING");
  CHECK(t.anchor.x + textWidth(t.text, t.height) <= o.width);
  in.labels[0].active_path = "BehaviorTree > RolesSwapper > RolesSwapper > Attack: SUCCESS";
  CHECK(textOf(buildFrameScene(in, {}, o), "path blue").text ==
        "blue path: BehaviorTree > RolesSwapper > Attack: SUCCESS");
}
