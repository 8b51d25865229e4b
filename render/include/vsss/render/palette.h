#pragma once
// The colours of a frame, named so tests and docs refer to the same values.
#include "vsss/render/scene.h"
#include "vsss/sim/world_state.h"

namespace vsss::render::palette {

inline constexpr Rgba kBackground{24, 24, 28};  // outside the walls, header and footer bands
inline constexpr Rgba kWall{70, 70, 78};
inline constexpr Rgba kField{22, 92, 48};  // the playing surface
inline constexpr Rgba kLine{235, 235, 235};
inline constexpr Rgba kBall{255, 128, 0};  // an orange golf ball
inline constexpr Rgba kBallEdge{90, 40, 0};
inline constexpr Rgba kRobotEdge{10, 10, 10};
inline constexpr Rgba kHeading{10, 10, 10};
inline constexpr Rgba kText{235, 235, 235};
inline constexpr Rgba kLabelBox{0, 0, 0, 170};
inline constexpr Rgba kSubject{0, 235, 255};      // the ring around a failed expectation's robot
inline constexpr Rgba kBackwards{255, 255, 255};  // the velocity arrow of a robot reversing

inline constexpr Rgba kBlue{30, 90, 255};
inline constexpr Rgba kYellow{255, 215, 0};
// Lighter variants that read well as text on the dark bands.
inline constexpr Rgba kBlueText{110, 160, 255};
inline constexpr Rgba kYellowText{255, 225, 80};

constexpr Rgba team(sim::Team t) {
  return t == sim::Team::Blue ? kBlue : kYellow;
}
constexpr Rgba teamText(sim::Team t) {
  return t == sim::Team::Blue ? kBlueText : kYellowText;
}

// The id patch on a robot's back: red, green, magenta for ids 0, 1, 2 (grey otherwise).
constexpr Rgba id(int robot_id) {
  switch (robot_id) {
    case 0:
      return {230, 40, 40};
    case 1:
      return {40, 200, 70};
    case 2:
      return {210, 60, 220};
    default:
      return {128, 128, 128};
  }
}

// A switched-off robot keeps its shape but is greyed out.
constexpr Rgba disabled(Rgba c) {
  return {static_cast<std::uint8_t>((c.r + 2 * 110) / 3),
          static_cast<std::uint8_t>((c.g + 2 * 110) / 3),
          static_cast<std::uint8_t>((c.b + 2 * 110) / 3), c.a};
}

}  // namespace vsss::render::palette
