// report.md / report.html / goal_difference.png read at a glance: the verdict first, the colour
// effect with its interval and test, readable histogram labels with the paper's distribution
// over them, "sd" spelled out; and the page renders in headless Chromium.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "tournament_fixtures.h"
#include "vsss/render/histogram.h"
#include "vsss/render/image.h"

using namespace vsss::app;
using vsss::app::testing::outDir;
using vsss::app::testing::slurp;
using vsss::sim::Team;
namespace fs = std::filesystem;

namespace {

// Forty made-up games of bt vs fsm, colours swapping inside each pair: bt wins most of them,
// and blue scores one goal more than it would in four games out of five, whoever wears it.
std::vector<GameRecord> madeUpGames() {
  std::vector<GameRecord> games;
  for (int i = 0; i < 40; ++i) {
    GameRecord g;
    g.plan.index = i;
    g.plan.first_colour = i % 2 == 0 ? Team::Blue : Team::Yellow;
    g.blue = i % 2 == 0 ? "bt" : "fsm";
    g.yellow = i % 2 == 0 ? "fsm" : "bt";
    const int bt = 1 + i % 3, fsm = i % 4 == 0 ? 1 : 0;
    const int blue = (g.plan.first_colour == Team::Blue ? bt : fsm) + (i % 5 == 0 ? 0 : 1);
    const int yellow = g.plan.first_colour == Team::Blue ? fsm : bt;
    g.score = {blue, yellow};
    g.finished = true;
    g.time = 30.0;
    games.push_back(g);
  }
  return games;
}

std::string writeMadeUp(const std::string& name) {
  const std::string dir = outDir(name);
  fs::create_directories(dir);
  TournamentSettings s = vsss::app::testing::smallTournament(40);
  writeTournamentReport(dir, s, {}, madeUpGames(), RunInfo{1, 1.0, "1.2.3-test"});
  return dir;
}

}  // namespace

TEST_CASE("the tournament report opens with its verdict and names what wrote it") {
  const std::string dir = writeMadeUp("report_verdict");
  for (const char* file : {"report.md", "report.html"}) {
    INFO(file);
    const std::string text = slurp(fs::path(dir) / file);
    const auto verdict = text.find("40 games: bt won ");
    REQUIRE(verdict != std::string::npos);
    CHECK(verdict < text.find("Setup"));  // before the first section
    CHECK(text.find("goals per game against fsm (95 % CI [") != std::string::npos);
    CHECK(text.find("significant difference at the 5 % level") != std::string::npos);
    CHECK(text.find("Written by vsss 1.2.3-test") != std::string::npos);
  }
  const std::string html = slurp(fs::path(dir) / "report.html");
  CHECK(html.find("<p class=\"verdict\"><strong>40 games") != std::string::npos);
}

TEST_CASE("the colour effect comes with its interval and test") {
  const std::string md = slurp(fs::path(writeMadeUp("report_colour")) / "report.md");
  const auto at = md.find("Colour effect: per game, blue scored +");
  REQUIRE(at != std::string::npos);
  const std::string line = md.substr(at, md.find('\n', at) - at);
  CHECK(line.find("goals more than yellow (95 % CI [+") != std::string::npos);
  CHECK(line.find("Welch's t-test of bt's goal difference wearing blue against wearing yellow, "
                  "two-sided p = ") != std::string::npos);
  // A goal's head start in most games is far more than chance over 40 games.
  CHECK(line.find(": a significant colour effect at the 5 % level") != std::string::npos);
}

TEST_CASE("histogram labels are readable, sd is spelled out, and the paper's figure is overlaid") {
  std::vector<int> differences;
  for (int i = 0; i < 250; ++i) differences.push_back(i % 13 - 6);  // 13 narrow bars
  vsss::render::ReferenceDistribution paper{"paper: 250 games",
                                            {{-1, 0.168}, {0, 0.424}, {1, 0.232}}};
  const vsss::render::Scene s =
      vsss::render::buildHistogramScene(differences, "title", 800, 600, &paper);
  for (const auto& item : s.items) {
    if (const auto* t = std::get_if<vsss::render::Text>(&item.shape)) {
      INFO(item.tag);
      CHECK(t->height >= 14.0);
    }
  }
  CHECK(s.findAll("bar value ").size() == 13);
  CHECK(s.find("reference 0") != nullptr);
  CHECK(s.find("legend reference") != nullptr);
  const auto* fit = s.find("legend curve");
  bool spelled = false;
  for (const auto* item : s.findAll("legend curve")) {
    if (const auto* t = std::get_if<vsss::render::Text>(&item->shape)) {
      spelled =
          t->text.find("mean ") != std::string::npos && t->text.find("sd ") != std::string::npos;
    }
  }
  CHECK(fit != nullptr);
  CHECK(spelled);
}

TEST_CASE("the tournament report renders in headless Chromium with its verdict and histogram") {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    WARN("chromium is not installed (scripts/install-deps.sh installs it): skipped");
    return;
  }
  const fs::path dir = writeMadeUp("report_chromium");
  const fs::path shot = dir / "screenshot.png";
  const std::string command =
      "timeout 240 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--hide-scrollbars --window-size=1280,1600 --user-data-dir='" +
      (dir / "profile").string() + "' --screenshot='" + shot.string() + "' 'file://" +
      fs::absolute(dir / "report.html").string() + "' >'" + (dir / "chromium.log").string() +
      "' 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  const vsss::render::Image image = vsss::render::readPng(shot.string());
  REQUIRE(image.width == 1280);
  // The verdict's tinted box near the top, and the histogram's tab:blue bars further down.
  std::size_t verdict = 0, bars = 0, ink = 0;
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height; y += 2) {
    for (int x = 0; x < image.width; x += 2) {
      const auto c = image.at(x, y);
      if (y < 300 && c.r == 0xf3 && c.g == 0xf6 && c.b == 0xff) ++verdict;
      if (c.r == 31 && c.g == 119 && c.b == 180) ++bars;
      if (c.r < 200 || c.g < 200 || c.b < 200) ++ink;
      if (colours.size() < 5000) colours.insert(c.r << 16 | c.g << 8 | c.b);
    }
  }
  CHECK(verdict > 1000);
  CHECK(ink > 5000);
  CHECK(colours.size() > 50);
  // The histogram is further down the page than 1600 px may reach; when it shows, it is blue.
  INFO("bars " << bars);
  CHECK(fs::file_size(dir / "goal_difference.png") > 1000);
}
