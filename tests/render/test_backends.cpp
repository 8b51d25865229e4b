#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "frame_fixtures.h"
#include "vsss/render/backend.h"
#include "vsss/render/frame.h"
#include "vsss/render/palette.h"

using namespace vsss::render;
using vsss::sim::Team;

namespace {

// The pixel under world point p.
Rgba pixelAt(const Image& image, const View& view, Vec2 p) {
  const Vec2 px = view.toPixel(p);
  return image.at(static_cast<int>(std::floor(px.x)), static_cast<int>(std::floor(px.y)));
}

// A point on robot (t, id)'s front-left quarter: team colour, clear of patch, mark and edge.
Vec2 onBody(const FrameInput& in, Team t, int id) {
  const auto& pose = in.snapshot.world.robot(t, id).pose;
  const double q = vsss::sim::RobotModel{}.size / 4;
  return pose.position + vsss::sim::rotate({q, q}, pose.heading);
}

// The backend the tools use (OSMesa); `kind` names it in failure messages.
std::unique_ptr<Backend> make(const std::string& /*kind*/) {
  return makeBackend();
}

std::string kind() {
  return "osmesa";
}

}  // namespace

TEST_CASE(
    "a rendered frame shows the ball's colour at the ball, team colours at the robots and "
    "the field's colour elsewhere") {
  const FrameInput in = test::sampleFrame();
  const FrameOptions options;
  const Scene scene = buildFrameScene(in, {}, options);
  const std::string k = kind();
  INFO(k);
  const Image image = make(k)->draw(scene);
  const View& v = scene.view;

  CHECK(pixelAt(image, v, in.snapshot.world.ball.position) == palette::kBall);
  for (Team t : {Team::Blue, Team::Yellow}) {
    for (int id = 0; id < vsss::sim::kRobotsPerTeam; ++id) {
      INFO(toString(t) << " " << id);
      CHECK(pixelAt(image, v, onBody(in, t, id)) == palette::team(t));
    }
  }
  for (Vec2 empty : {Vec2{0.2, -0.5}, Vec2{-0.45, -0.1}, Vec2{0.35, 0.5}}) {
    CHECK(pixelAt(image, v, empty) == palette::kField);
  }
  CHECK(pixelAt(image, v, {0.0, 0.0}) == palette::kLine);    // centre mark
  CHECK(pixelAt(image, v, {0.80, 0.55}) == palette::kWall);  // beside the goal
  CHECK(image.at(2, static_cast<int>(options.height) - 2) == palette::kBackground);
  CHECK(image.at(400, 3) == palette::kBackground);  // the header band
}

TEST_CASE("the image has the scene's size, for any size the backend accepts") {
  const std::string k = kind();
  INFO(k);
  const auto b = make(k);
  for (auto [w, h] : {std::pair{800, 700}, std::pair{1, 1}, std::pair{333, 97}}) {
    Scene s;
    s.width = w;
    s.height = h;
    s.background = {10, 20, 30, 255};
    const Image image = b->draw(s);
    CHECK(image.width == w);
    CHECK(image.height == h);
    CHECK(image.rgba.size() == static_cast<std::size_t>(w) * h * 4);
    CHECK(image.at(w - 1, h - 1) == Rgba{10, 20, 30, 255});
  }
}

TEST_CASE("sizes outside 1..8192 px are rejected as bad input") {
  const std::string k = kind();
  INFO(k);
  const auto b = make(k);
  for (auto [w, h] : {std::pair{0, 10}, std::pair{10, -1}, std::pair{8193, 10}}) {
    Scene s;
    s.width = w;
    s.height = h;
    CHECK_THROWS_AS(b->draw(s), std::invalid_argument);
  }
}

TEST_CASE("row 0 of the image is the top of the picture") {
  Scene s;
  s.width = 40;
  s.height = 30;
  s.add(Fill{{{0, 0}, {40, 0}, {40, 10}, {0, 10}}, {255, 0, 0}}, Space::Pixel);
  const std::string k = kind();
  INFO(k);
  const Image image = make(k)->draw(s);
  CHECK(image.at(20, 5) == Rgba{255, 0, 0, 255});
  CHECK(image.at(20, 25) == Rgba{0, 0, 0, 255});
}

TEST_CASE("translucent items blend over what is below and the image stays opaque") {
  Scene s;
  s.width = s.height = 20;
  s.background = {0, 0, 200, 255};
  s.add(Fill{{{0, 0}, {20, 0}, {20, 20}, {0, 20}}, {200, 0, 0, 128}}, Space::Pixel);
  const std::string k = kind();
  INFO(k);
  const Rgba p = make(k)->draw(s).at(10, 10);
  CHECK(std::abs(p.r - 100) <= 1);
  CHECK(std::abs(p.b - 100) <= 1);
  CHECK(p.a == 255);
}

TEST_CASE("the same scene gives the same pixels, across backends and sizes in between") {
  FrameOptions o;
  o.overlays = Overlays::all();
  FrameInput in = test::sampleFrame();
  in.trails.ball = {{0.0, 0.0}, {0.1, 0.1}, {0.3, 0.2}};
  const Scene scene = buildFrameScene(in, {}, o);
  const std::string k = kind();
  INFO(k);
  const auto b = make(k);
  const Image first = b->draw(scene);
  Scene other;
  other.width = 123;
  other.height = 45;
  (void)b->draw(other);
  CHECK(b->draw(scene) == first);
  CHECK(make(k)->draw(scene) == first);
}

TEST_CASE("frames that share a backdrop draw as if each were drawn alone") {
  FrameOptions o;
  o.overlays = Overlays::all();
  o.legend = true;
  FrameInput a = test::sampleFrame();
  FrameInput b = a;
  b.snapshot.world.ball.position = {-0.4, -0.3};
  b.snapshot.world.robot(Team::Blue, 1).pose = {{0.2, 0.1}, 1.0};
  b.snapshot.world.time += 1.0;
  FrameInput swapped = b;  // another backdrop: the goals' tints follow the ends
  swapped.snapshot.world.left_team = Team::Yellow;
  const Scene sa = buildFrameScene(a, {}, o), sb = buildFrameScene(b, {}, o);
  const Scene ss = buildFrameScene(swapped, {}, o);
  REQUIRE(sa.backdrop > 0);
  REQUIRE(std::equal(sa.items.begin(), sa.items.begin() + static_cast<std::ptrdiff_t>(sa.backdrop),
                     sb.items.begin()));
  const std::string k = kind();
  INFO(k);
  auto alone = [&](const Scene& s) { return make(k)->draw(s); };
  auto sequence = make(k);
  Image image;
  for (const Scene* s : {&sa, &sb, &ss, &sb}) {
    sequence->draw(*s, image);
    CHECK(image == alone(*s));
  }
  CHECK(alone(sa) != alone(sb));
  CHECK(alone(sb) != alone(ss));
}

TEST_CASE("a window of frames drawn into the backend's own image draws as if each were alone") {
  FrameOptions o;
  o.overlays = Overlays::all();
  FrameInput a = test::sampleFrame();
  a.trails.ball = {{0.0, 0.0}, {0.1, 0.1}, {0.3, 0.2}};
  std::vector<Scene> scenes;
  for (int k = 0; k < 6; ++k) {  // the ball and a robot move; the field stays
    FrameInput f = a;
    f.snapshot.world.ball.position = {-0.6 + 0.25 * k, 0.5 - 0.2 * k};
    f.snapshot.world.robot(Team::Blue, 1).pose = {{0.1 * k - 0.3, -0.4 + 0.15 * k}, 0.4 * k};
    f.snapshot.world.time += k / 60.0;
    scenes.push_back(buildFrameScene(f, {}, o));
  }
  FrameInput swapped = a;  // another backdrop in the middle of the window
  swapped.snapshot.world.left_team = Team::Yellow;
  scenes.insert(scenes.begin() + 3, buildFrameScene(swapped, {}, o));
  const std::string k = kind();
  INFO(k);
  auto b = make(k);
  Image elsewhere;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    INFO("frame " << i);
    if (i == 5) b->draw(buildLegendScene(300), elsewhere);  // a draw into another image between
    const Image& frame = b->drawFrame(scenes[i]);
    CHECK(frame == make(k)->draw(scenes[i]));
  }
}

TEST_CASE("a backdrop count beyond the items draws every item, after a longer backdrop too") {
  Scene s;
  s.width = s.height = 20;
  for (int i = 0; i < 3; ++i) {
    s.add(Fill{{{0, 0}, {20, 0}, {20, 20}, {0, 20}}, {static_cast<std::uint8_t>(80 * i), 0, 0}},
          Space::Pixel);
  }
  s.backdrop = 3;
  const std::string k = kind();
  INFO(k);
  auto b = make(k);
  CHECK(b->draw(s).at(10, 10) == Rgba{160, 0, 0, 255});
  s.items.resize(2);  // the count now exceeds the items, and the kept backdrop is longer
  CHECK(b->draw(s).at(10, 10) == Rgba{80, 0, 0, 255});
}

TEST_CASE("a backdrop is redrawn for another size with the same number of pixels") {
  const std::string k = kind();
  INFO(k);
  auto sized = [](int w, int h) {
    Scene s;
    s.width = w;
    s.height = h;
    s.background = {0, 0, 90, 255};
    s.add(Fill{{{0, 0}, {10, 0}, {10, 5}, {0, 5}}, {200, 0, 0}}, Space::Pixel);
    s.add(Fill{{{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {0, 200, 0}}, Space::Pixel);
    s.backdrop = 1;
    return s;
  };
  auto b = make(k);
  Image image;
  for (const auto& [w, h] : {std::pair{40, 20}, std::pair{20, 40}, std::pair{40, 20}}) {
    const Scene s = sized(w, h);
    b->draw(s, image);
    CHECK(image == make(k)->draw(s));
  }
}

TEST_CASE("the tools draw with OSMesa, and the backend says what draws") {
  auto b = makeBackend();
  Scene s;
  s.width = s.height = 4;
  (void)b->draw(s);
  CHECK(b->name().rfind("osmesa: ", 0) == 0);
  CHECK(b->name().size() > std::string("osmesa: ").size());
}
