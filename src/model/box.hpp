// The box: a bottom wall y = 0 and side walls x = 0 and x = L, rigid, fixed, straight lines
// without end (SPEC §2).
#pragma once

#include <array>

#include "vec2.hpp"

namespace unjam {

enum class Wall : int { bottom = 0, left = 1, right = 2 };
constexpr int kWallCount = 3;
constexpr std::array<Wall, kWallCount> kWalls = {Wall::bottom, Wall::left, Wall::right};

struct Box {
  double length = 0.0;  // L [m]

  // Unit normal of the wall pointing into the box.
  Vec2 inward_normal(Wall wall) const;
  // Signed distance of point p from the wall, positive inside the box [m]. Inline: contact
  // detection calls it for every disk and wall at every step.
  double distance(Wall wall, Vec2 p) const {
    switch (wall) {
      case Wall::bottom:
        return p.y;
      case Wall::left:
        return p.x;
      case Wall::right:
        return length - p.x;
    }
    return 0.0;
  }
  // Foot of the perpendicular from p on the wall line [m].
  Vec2 project(Wall wall, Vec2 p) const;
};

}  // namespace unjam
