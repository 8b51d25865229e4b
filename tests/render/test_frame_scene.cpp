#include <algorithm>
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "frame_fixtures.h"
#include "vsss/render/frame.h"
#include "vsss/render/palette.h"
#include "vsss/render/tessellate.h"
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

}  // namespace

TEST_CASE("the field view shows walls and goals below the header, centred and unstretched") {
  const vsss::sim::FieldModel field;
  const FrameOptions o;  // 800 x 700
  const View v = frameView(field, o);
  CHECK(v.scale_x == v.scale_y);
  const double gx = field.halfLength() + field.goal_depth + field.wall_thickness;
  const double hy = field.halfWidth() + field.wall_thickness;
  const Vec2 top_left = v.toPixel({-gx, hy}), bottom_right = v.toPixel({gx, -hy});
  CHECK(top_left.x >= 0.0);
  CHECK(bottom_right.x <= o.width);
  CHECK(top_left.y >= 82.0);  // the header band (three text rows at 800 x 700) stays clear
  CHECK(bottom_right.y <= o.height);
  CHECK(v.toPixel({0, 0}).x == Approx(o.width / 2.0));
  // About 440 px per metre at this size: a 7.5 cm robot is some 33 px wide.
  CHECK(v.scale_x == Approx(440).margin(5));
}

TEST_CASE("a snapshot gives the field, six robots with id patch and heading, the ball, labels") {
  const Scene s = buildFrameScene(test::sampleFrame(), {}, {});
  CHECK(s.width == 800);
  CHECK(s.height == 700);
  for (const char* tag : {"margin",
                          "field",
                          "goal left",
                          "goal right",
                          "line boundary",
                          "line centre",
                          "centre circle",
                          "centre mark",
                          "goal area left",
                          "goal area right",
                          "goal line left",
                          "penalty mark left",
                          "penalty mark right",
                          "free-ball mark Q1",
                          "free-ball mark Q4",
                          "ball",
                          "header",
                          "header time",
                          "header score",
                          "header referee",
                          "header half"}) {
    INFO(tag);
    CHECK(s.find(tag) != nullptr);
  }
  CHECK(s.findAll("robot blue ").size() == 3);
  CHECK(s.findAll("robot yellow ").size() == 3);
  CHECK(s.findAll("id ").size() == 6);
  CHECK(s.findAll("heading ").size() == 6);
  CHECK(s.findAll("label ").size() == 6);
  CHECK(s.findAll("free-ball mark").size() == 8);  // a cross of two strokes at each mark
}

TEST_CASE("the ball and robots are placed where the snapshot says, in their colours") {
  const FrameInput in = test::sampleFrame();
  const Scene s = buildFrameScene(in, {}, {});
  const auto& ball = std::get<Circle>(s.find("ball")->shape);
  CHECK(ball.centre == in.snapshot.world.ball.position);
  CHECK(ball.radius == Approx(vsss::sim::BallModel{}.radius));  // the default physics
  CHECK(ball.colour == palette::kBall);
  const auto& robot = std::get<Fill>(s.find("robot yellow 1")->shape);
  REQUIRE(robot.points.size() == 4);
  Vec2 centre{};
  for (Vec2 p : robot.points) centre += p / 4.0;
  CHECK(centre.x == Approx(0.45));
  CHECK(centre.y == Approx(-0.35));
  CHECK(distance(robot.points[0], robot.points[1]) == Approx(0.075));
  CHECK(robot.colour == palette::kYellow);
  CHECK(std::get<Fill>(s.find("robot blue 2")->shape).colour == palette::kBlue);
  CHECK(std::get<Fill>(s.find("id blue 2")->shape).colour == palette::id(2));
}

TEST_CASE("the heading mark points from the robot's centre along its heading") {
  const FrameInput in = test::sampleFrame();
  const Scene s = buildFrameScene(in, {}, {});
  const auto& mark = std::get<Stroke>(s.find("heading blue 1")->shape);
  REQUIRE(mark.points.size() == 2);
  const Vec2 d = mark.points[1] - mark.points[0];
  CHECK(std::atan2(d.y, d.x) == Approx(0.5));
  CHECK(norm(d) == Approx(0.0375));
}

TEST_CASE("each robot's label shows its id and role") {
  const Scene s = buildFrameScene(test::sampleFrame(), {}, {});
  CHECK(textOf(s, "label blue 0").text == "0: goalkeeper");
  CHECK(textOf(s, "label yellow 2").text == "2: striker");
  FrameInput unlabelled = test::sampleFrame();
  unlabelled.labels = {};
  CHECK(textOf(buildFrameScene(unlabelled, {}, {}), "label blue 1").text == "1");
}

TEST_CASE("the header shows the half's clock, score, the referee's command, ends and states") {
  FrameInput in = test::sampleFrame();
  in.snapshot.command = {vsss::sim::Foul::FreeBall, Team::Yellow, vsss::sim::Quadrant::Q2,
                         vsss::sim::Half::First, 12.5};
  Scene s = buildFrameScene(in, {}, {});
  CHECK(textOf(s, "header time").text == "t 12.57 s");
  // Without the recording's timing the command's own half time stands in for the clock.
  CHECK(textOf(s, "header half").text == "1st half 12.5 s");
  CHECK(textOf(s, "header score").text == "blue 2 - 1 yellow");
  CHECK(textOf(s, "header referee").text == "referee: FREE_BALL yellow Q2");
  CHECK(textOf(s, "header state blue").text == "< blue defends left: attacking");
  CHECK(textOf(s, "header state yellow").text == "yellow defends right: defending >");
  in.half_clock = 47.25;
  in.command_age = 3.0;
  in.snapshot.command.half = vsss::sim::Half::Second;
  s = buildFrameScene(in, {}, {});
  CHECK(textOf(s, "header half").text == "2nd half 47.2 s");
  CHECK(textOf(s, "header referee").text == "referee: FREE_BALL yellow Q2 for 3.0 s");
}

TEST_CASE("a legend names every mark and overlay, in a band or on its own") {
  const Scene legend = buildLegendScene(800);
  for (const char* tag :
       {"legend ball", "legend free-ball mark", "legend penalty / centre mark",
        "legend robot's target (dashed from the robot)", "legend trail: last seconds, fading",
        "legend switched off", "legend goal, tinted by its defender"}) {
    INFO(tag);
    CHECK(legend.find(tag) != nullptr);
  }
  CHECK(legend.height > 20);
  CHECK(legend.height < 200);
  for (const Item* item : legend.findAll("legend ")) {
    if (const auto* t = std::get_if<Text>(&item->shape)) {
      CHECK(t->anchor.x + textWidth(t->text, t->height) <= legend.width);
      CHECK(t->anchor.y + t->height <= legend.height);
    }
  }
  FrameOptions o;
  const View plain = frameView({}, o);
  o.legend = true;
  const Scene framed = buildFrameScene(test::sampleFrame(), {}, o);
  CHECK(framed.find("legend ball") != nullptr);
  // The field shrinks to make room at the bottom.
  CHECK(framed.view.scale_x < plain.scale_x);
  // Tiles leave the header out and use the whole height.
  o.legend = false;
  o.header = false;
  const Scene tile = buildFrameScene(test::sampleFrame(), {}, o);
  CHECK(tile.find("header score") == nullptr);
  CHECK(tile.view.scale_x > plain.scale_x);
}

TEST_CASE("the team defending the left goal comes first in the score and the header") {
  FrameInput in = test::sampleFrame();
  in.snapshot.world.left_team = Team::Yellow;
  const Scene s = buildFrameScene(in, {}, {});
  CHECK(textOf(s, "header score").text == "yellow 1 - 2 blue");
  CHECK(textOf(s, "header state yellow").horizontal == Align::Start);
  CHECK(textOf(s, "header state blue").horizontal == Align::End);
  CHECK(std::get<Fill>(s.find("goal left")->shape).colour.b == palette::kYellow.b);
}

TEST_CASE("overlays are off by default and drawn when asked") {
  FrameInput in = test::sampleFrame();
  in.trails.ball = {{0.0, 0.0}, {0.1, 0.1}, {0.2, 0.15}, {0.3, 0.2}};
  in.trails.robots[0][1] = {{-0.4, 0.3}, {-0.35, 0.33}, {-0.3, 0.35}};
  in.snapshot.targets[1][2] = Vec2{0.2, 0.4};
  const Scene plain = buildFrameScene(in, {}, {});
  CHECK(plain.findAll("trail").empty());
  CHECK(plain.findAll("target").empty());
  CHECK(plain.findAll("path").empty());
  CHECK(plain.find("footer") == nullptr);

  FrameOptions o;
  o.overlays = Overlays::all();
  const Scene s = buildFrameScene(in, {}, o);
  CHECK(!s.findAll("trail ball").empty());
  CHECK(!s.findAll("trail blue 1").empty());
  CHECK(s.findAll("trail yellow 0").empty());       // no history, no trail
  CHECK(s.findAll("target yellow 2").size() == 3);  // a dashed line and a cross
  CHECK(s.findAll("target blue").empty());
  CHECK(textOf(s, "path blue").text == "blue path: Root > Attack > Shoot");
  CHECK(textOf(s, "path yellow").text == "yellow path: Root > Defend");
  CHECK(s.find("footer") != nullptr);
}

TEST_CASE("a trail splits where a body was teleported and fades towards the past") {
  FrameInput in = test::sampleFrame();
  for (int i = 0; i < 20; ++i) in.trails.ball.push_back({-0.5 + 0.01 * i, 0.0});
  for (int i = 0; i < 20; ++i) in.trails.ball.push_back({0.01 * i, 0.3});  // after a placement
  FrameOptions o;
  o.overlays.ball_trail = true;
  const Scene s = buildFrameScene(in, {}, o);
  const auto pieces = s.findAll("trail ball");
  REQUIRE(pieces.size() >= 2);
  for (const Item* p : pieces) {
    const auto& pts = std::get<Stroke>(p->shape).points;
    for (std::size_t i = 1; i < pts.size(); ++i) CHECK(distance(pts[i - 1], pts[i]) < 0.3);
  }
  const auto alpha = [](const Item* i) { return std::get<Stroke>(i->shape).colour.a; };
  CHECK(alpha(pieces.front()) < alpha(pieces.back()));
}

TEST_CASE("a switched-off robot is greyed out") {
  FrameInput in = test::sampleFrame();
  in.snapshot.world.robot(Team::Blue, 1).enabled = false;
  const Scene s = buildFrameScene(in, {}, {});
  CHECK(std::get<Fill>(s.find("robot blue 1")->shape).colour == palette::disabled(palette::kBlue));
  CHECK(std::get<Fill>(s.find("robot blue 0")->shape).colour == palette::kBlue);
}

TEST_CASE("long texts are cut to the frame, odd sizes and values never throw") {
  FrameInput in = test::sampleFrame();
  in.labels[0].active_path = std::string(500, 'x');
  in.labels[1].team_state = "\xff\xfe weird \x01";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  in.snapshot.world.ball.position = {nan, 0.0};
  in.snapshot.world.robot(Team::Yellow, 0).pose.heading = nan;
  in.snapshot.world.time = std::numeric_limits<double>::infinity();
  FrameOptions o;
  o.overlays = Overlays::all();
  const Scene s = buildFrameScene(in, {}, o);
  CHECK(textOf(s, "path blue").text.size() < 200);
  in.labels[1].team_state = std::string(1 << 20, 'i');  // as long as a recording allows
  const std::string state = textOf(buildFrameScene(in, {}, o), "header state yellow").text;
  CHECK(state.size() < 400);
  CHECK(state.ends_with("..."));
  for (auto [w, h] : {std::pair{64, 64}, std::pair{3000, 200}, std::pair{0, 0}}) {
    o.width = w;
    o.height = h;
    CHECK_NOTHROW(buildFrameScene(in, {}, o));
  }
}

TEST_CASE("the backdrop is what every frame shares and world items stay out of the bands") {
  FrameOptions o;
  o.overlays = Overlays::all();
  o.legend = true;
  const Scene s = buildFrameScene(test::sampleFrame(), {}, o);
  REQUIRE(s.backdrop > 0);
  REQUIRE(s.backdrop < s.items.size());
  auto inBackdrop = [&](std::string_view tag) {
    for (std::size_t i = 0; i < s.items.size(); ++i) {
      if (s.items[i].tag == tag) return i < s.backdrop;
    }
    FAIL("no item " << tag);
    return false;
  };
  for (const char* tag : {"field", "line boundary", "header", "footer", "legend"}) {
    INFO(tag);
    CHECK(inBackdrop(tag));
  }
  for (const char* tag : {"ball", "robot blue 0", "label yellow 2", "header time", "path blue"}) {
    INFO(tag);
    CHECK_FALSE(inBackdrop(tag));
  }
  // The clip runs from the header band's bottom to the footer band's top, the width of the frame.
  REQUIRE(s.world_clip.has_value());
  const auto& header = std::get<Fill>(s.find("header")->shape).points;
  const auto& footer = std::get<Fill>(s.find("footer")->shape).points;
  CHECK(s.world_clip->y0 == Approx(header[2].y));
  CHECK(s.world_clip->y1 == Approx(footer[0].y));
  CHECK(s.world_clip->width() == Approx(800.0));
  // A robot on the bottom wall: below it the label would reach the footer band, so it is placed
  // inside the field view instead, and drawn whole.
  FrameInput low = test::sampleFrame();
  low.snapshot.world.robot(vsss::sim::Team::Blue, 2).pose = {{0.1, -0.61}, 0.0};
  const Scene moved = buildFrameScene(low, {}, o);
  const Text& t = textOf(moved, "label blue 2");
  const Rect box = placeText(t, moved.view.toPixel(t.anchor)).box;
  CHECK(box.y1 <= moved.world_clip->y1);
  CHECK(box.y0 >= moved.world_clip->y0);
  CHECK(moved.find("leader blue 2") != nullptr);
}
