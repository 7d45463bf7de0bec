#include "box.hpp"

namespace unjam {

Vec2 Box::inward_normal(Wall wall) const {
  switch (wall) {
    case Wall::bottom:
      return {0.0, 1.0};
    case Wall::left:
      return {1.0, 0.0};
    case Wall::right:
      return {-1.0, 0.0};
  }
  return {};
}

Vec2 Box::project(Wall wall, Vec2 p) const {
  switch (wall) {
    case Wall::bottom:
      return {p.x, 0.0};
    case Wall::left:
      return {0.0, p.y};
    case Wall::right:
      return {length, p.y};
  }
  return {};
}

}  // namespace unjam
