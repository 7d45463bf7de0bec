#include "surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "measure_scenes.hpp"

namespace unjam {
namespace {

constexpr double kD = 2.5e-3;  // [m]

// Moving every disk up by δ raises every bin's height by δ: V = L × mean h grows by L δ.
// Tolerance: rounding of a sum of ~50 heights of 0.1 m (1e-15 m², far below L δ = 7.5e-6 m²).
TEST(Surface, TranslatingThePileUpChangesTheVolumeByLTimesDelta) {
  World w = test::square_lattice(40, 12, kD, 0.05);
  const MeasureSettings s;
  const double v0 = pile_volume(free_surface(w.disks, w.box, s), w.box);
  const double delta = 0.075e-3;
  for (double& y : w.disks.y) y += delta;
  const double v1 = pile_volume(free_surface(w.disks, w.box, s), w.box);
  EXPECT_NEAR(v1 - v0, w.box.length * delta, 1e-14);
  EXPECT_NEAR(volumetric_strain(v1, v0), w.box.length * delta / v0, 1e-12);
  EXPECT_EQ(volumetric_strain(v1, 0.0), 0.0);
}

// A surface built with a known slope: in every bin the highest disk tops at h = a + s x_k (x_k
// the bin centre); the least-squares line through exact points is exact, so slope and
// intercept come back to rounding. The bins near the walls carry a tall disk that the
// surface_wall_margin must keep out of the fit.
TEST(Surface, FitsAKnownSlopeAwayFromTheWalls) {
  const MeasureSettings s;
  World w;
  w.box.length = 60 * kD;
  const double a = 30 * kD, slope = std::tan(deg_to_rad(-7.0));
  for (int k = 0; k < 60; ++k) {
    const double x = (k + 0.5) * kD;
    const bool near_wall = k < 3 || k >= 57;
    const double top = a + slope * x + (near_wall ? 10 * kD : 0.0);
    w.disks.add({x, top - 0.5 * kD}, 0.5 * kD, test::kRho);
    w.disks.add({x, top - 2.5 * kD}, 0.5 * kD, test::kRho);  // a lower disk of the same bin
  }
  const FreeSurface f = free_surface(w.disks, w.box, s);
  EXPECT_NEAR(f.slope, slope, 1e-12);
  EXPECT_NEAR(f.slope_deg, -7.0, 1e-9);
  EXPECT_NEAR(f.intercept, a, 1e-12);
  // n_S is the unit normal of the line: along (−s, 1).
  const Vec2 n = surface_normal(f);
  EXPECT_NEAR(dot(n, Vec2{1, slope}), 0.0, 1e-15);
  EXPECT_NEAR(norm(n), 1.0, 1e-15);
  // Depth below the line along n_S: a point a distance δ straight below the line on its normal.
  const Vec2 on_line{0.3 * w.box.length, a + slope * 0.3 * w.box.length};
  EXPECT_NEAR(surface_depth(f, on_line - (4 * kD) * n), 4 * kD, 1e-15);
}

// Circular segment beyond a chord at distance d from the centre: r² acos(d/r) − d √(r² − d²).
double segment_area(double r, double d) {
  return r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
}

// A disk cut by the left edge of the window: inside is πr² minus the segment beyond the edge
// when the centre is inside, the segment itself when it is outside. Tolerance: rounding of the
// asin/sqrt closed forms (1e-14 relative).
TEST(SolidFraction, DiskCutByAWindowEdgeGivesTheCircularSegment) {
  const Rect window{1.0, 0.0, 3.0, 2.0};
  const double r = 0.3;
  for (double e : {0.2, 0.05, -0.1, -0.25}) {
    const double area = disk_rectangle_area({1.0 + e, 1.0}, r, window);
    const double expected = e > 0 ? kPi * r * r - segment_area(r, e) : segment_area(r, -e);
    EXPECT_NEAR(area, expected, 1e-14 * kPi * r * r) << "offset " << e;
  }
  EXPECT_NEAR(disk_rectangle_area({2.0, 1.0}, r, window), kPi * r * r, 1e-15);
  EXPECT_EQ(disk_rectangle_area({0.5, 1.0}, r, window), 0.0);
  // Centred on a corner: a quarter disk.
  EXPECT_NEAR(disk_rectangle_area({3.0, 2.0}, r, window), 0.25 * kPi * r * r, 1e-15);
}

// A disk over a corner and a disk wider than a thin window, against an independent quadrature
// of the chord lengths: ∫ max(0, min(y1, c_y + s(x)) − max(y0, c_y − s(x))) dx over the window,
// s(x) = √(r² − (x − c_x)²), by the midpoint rule on 2·10⁵ intervals (error ~1e-8 relative,
// from the √ behaviour at the disk's ends; tolerance 1e-7).
TEST(SolidFraction, MatchesQuadratureAtCornersAndThinWindows) {
  auto quadrature = [](Vec2 c, double r, const Rect& q) {
    const int n = 200000;
    const double lo = std::max(q.x0, c.x - r), hi = std::min(q.x1, c.x + r);
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double x = lo + (i + 0.5) * (hi - lo) / n;
      const double s = std::sqrt(std::max(0.0, r * r - (x - c.x) * (x - c.x)));
      sum += std::max(0.0, std::min(q.y1, c.y + s) - std::max(q.y0, c.y - s));
    }
    return sum * (hi - lo) / n;
  };
  const Rect window{1.0, 0.0, 3.0, 2.0};
  const Rect thin{0.0, 0.9, 4.0, 1.05};
  const double r = 0.3;
  for (Vec2 c : {Vec2{1.1, 0.15}, Vec2{0.85, 1.9}, Vec2{3.2, 2.1}, Vec2{2.9, -0.2}}) {
    EXPECT_NEAR(disk_rectangle_area(c, r, window), quadrature(c, r, window), 1e-7 * r * r);
  }
  EXPECT_NEAR(disk_rectangle_area({2.0, 1.0}, r, thin), quadrature({2.0, 1.0}, r, thin),
              1e-7 * r * r);
}

// Touching disks on a square lattice fill π/4 of every cell. A window whose edges are cell
// boundaries, or run through disk centres, cuts disks symmetrically, so C = π/4 exactly.
TEST(SolidFraction, SquareLatticeGivesPiOverFour) {
  const World w = test::square_lattice(12, 10, kD, 0.0);
  EXPECT_NEAR(solid_fraction(w.disks, {kD, kD, 5 * kD, 4 * kD}), kPi / 4, 1e-13);
  EXPECT_NEAR(solid_fraction(w.disks, {1.5 * kD, 2.5 * kD, 9.5 * kD, 7.5 * kD}), kPi / 4, 1e-13);
  EXPECT_EQ(solid_fraction(w.disks, Rect{}), 0.0);
}

// The C window keeps window_margin·d̄ from both walls, the floor, and the lowest point of the
// fitted surface between the side margins.
TEST(SolidFraction, InteriorWindowKeepsItsMargins) {
  FreeSurface f;
  f.slope = 0.01;
  f.intercept = 0.08;
  Box box;
  box.length = 0.3;
  MeasureSettings s;
  s.window_margin = 4.0;
  const Rect q = interior_window(f, box, kD, s);
  EXPECT_DOUBLE_EQ(q.x0, 4 * kD);
  EXPECT_DOUBLE_EQ(q.y0, 4 * kD);
  EXPECT_DOUBLE_EQ(q.x1, 0.3 - 4 * kD);
  EXPECT_DOUBLE_EQ(q.y1, 0.08 + 0.01 * 4 * kD - 4 * kD);
}

}  // namespace
}  // namespace unjam
