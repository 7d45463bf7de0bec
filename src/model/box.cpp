#include "box.hpp"

namespace unjam {

Vec2 Box::inward_normal(Wall wall) const {
  switch (wall) {
    case Wall::bottom: return {0.0, 1.0};
    case Wall::left: return {1.0, 0.0};
    case Wall::right: return {-1.0, 0.0};
  }
  return {};
}

double Box::distance(Wall wall, Vec2 p) const {
  switch (wall) {
    case Wall::bottom: return p.y;
    case Wall::left: return p.x;
    case Wall::right: return length - p.x;
  }
  return 0.0;
}

Vec2 Box::project(Wall wall, Vec2 p) const {
  switch (wall) {
    case Wall::bottom: return {p.x, 0.0};
    case Wall::left: return {0.0, p.y};
    case Wall::right: return {length, p.y};
  }
  return {};
}

}  // namespace unjam
