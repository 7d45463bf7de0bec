// The box's walls: distances, inward normals and projections for a box of length 2 m.
#include "box.hpp"

#include <gtest/gtest.h>

namespace unjam {
namespace {

// The point (0.5, 0.25) is 0.25 above the floor, 0.5 right of x = 0 and 1.5 left of x = L.
TEST(Box, DistancesToTheThreeWalls) {
  const Box box{2.0};
  const Vec2 p{0.5, 0.25};
  EXPECT_EQ(box.distance(Wall::bottom, p), 0.25);
  EXPECT_EQ(box.distance(Wall::left, p), 0.5);
  EXPECT_EQ(box.distance(Wall::right, p), 1.5);
}

// Normals point into the box, so p + distance × (−normal) lands on the wall.
TEST(Box, NormalsPointInwardAndProjectionsLieOnTheWalls) {
  const Box box{2.0};
  const Vec2 p{0.5, 0.25};
  for (Wall wall : kWalls) {
    const Vec2 n = box.inward_normal(wall), foot = box.project(wall, p);
    EXPECT_EQ(box.distance(wall, foot), 0.0);
    EXPECT_DOUBLE_EQ(foot.x + box.distance(wall, p) * n.x, p.x);
    EXPECT_DOUBLE_EQ(foot.y + box.distance(wall, p) * n.y, p.y);
  }
  EXPECT_EQ(box.inward_normal(Wall::right).x, -1.0);
}

}  // namespace
}  // namespace unjam
