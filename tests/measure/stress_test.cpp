#include "stress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "contact_geometry.hpp"
#include "measure_scenes.hpp"
#include "static_scenes.hpp"
#include "surface.hpp"

namespace unjam {
namespace {

using test::kH;

void expect_tensor_near(const Tensor2& a, const Tensor2& b, double tol) {
  EXPECT_NEAR(a.xx, b.xx, tol);
  EXPECT_NEAR(a.xy, b.xy, tol);
  EXPECT_NEAR(a.yx, b.yx, tol);
  EXPECT_NEAR(a.yy, b.yy, tol);
}

// In force balance (Σ_c f_c + m_p g = 0 for every grain) the Love–Weber sum reduces to the
// moments of the external forces: Σ_p Σ_c f_c ⊗ (x_c − x_p) = Σ_wall f_c ⊗ x_c + Σ_p m_p g ⊗ x_p,
// grain–grain forces cancelling pairwise at their common point. The right side is computed
// from the wall contact points of the construction; the tolerance is rounding relative to the
// size of one term, m g r ≈ 1e-4 N (1e-12 of it).
TEST(Stress, LoveWeberSumEqualsMomentsOfWallsAndGravity) {
  const World w = test::two_layer_pile(12.0, kH);
  for (int p = 0; p < static_cast<int>(w.disks.size()); ++p) {
    const Vec2 residual = test::force_on(w, p, kH) + w.disks.m[p] * w.gravity_vector();
    ASSERT_NEAR(norm(residual), 0.0, 1e-12) << "disk " << p << " is not in balance";
  }
  Tensor2 expected;
  const Vec2 g = w.gravity_vector();
  for (std::size_t p = 0; p < w.disks.size(); ++p)
    expected += outer(w.disks.m[p] * g, w.disks.centre(p));
  const int n = static_cast<int>(w.disks.size());
  for (const Contact& c : w.contacts) {
    if (c.a < n) continue;
    const Vec2 xb = w.disks.centre(c.b);
    const Vec2 on_wall = c.a == wall_body(n, Wall::bottom) ? Vec2{xb.x, 0.0}
                         : c.a == wall_body(n, Wall::left) ? Vec2{0.0, xb.y}
                                                           : Vec2{w.box.length, xb.y};
    expected += outer((1.0 / kH) * test::frame_force(c, c.rn, c.rt), on_wall);
  }
  const double scale = w.disks.m[0] * w.gravity * w.disks.r[0];
  expect_tensor_near(contact_moment(w, kH), expected, 1e-12 * scale);
  // Compression positive: the weight makes σ_yy > 0.
  EXPECT_GT(love_weber_stress(w, kH, 1.0).yy, 0.0);
}

// A column of n equal disks (radius r, mass m) on the floor in a box of width 2r under vertical
// gravity: contact k from the bottom carries (n − k) m g over a branch of 2r, the floor n m g
// over r, so Σ f l = m g r n² and σ_yy = m g r n² / V with V = 2r × 2rn, i.e. σ_yy = n m g/(4r),
// the mean hydrostatic pressure ρ_eff g H/2 of the column. σ_xx = σ_xy = 0. Tolerance: rounding
// (1e-12 relative).
TEST(Stress, ColumnOfDisksGivesTheHydrostaticMean) {
  const int n = 7;
  const double r = 1.2e-3;
  World w;
  w.box.length = 2 * r;
  for (int i = 0; i < n; ++i) w.disks.add({r, r + 2 * r * i}, r, test::kRho);
  const double mg = w.disks.m[0] * w.gravity;
  w.contacts.push_back(test::wall_contact(w, Wall::bottom, 0, kH * n * mg));
  for (int k = 1; k < n; ++k)
    w.contacts.push_back(test::pair_contact(w, k - 1, k, kH * (n - k) * mg));
  const FreeSurface surface = free_surface(w.disks, w.box, MeasureSettings{});
  const double volume = pile_volume(surface, w.box);
  ASSERT_NEAR(volume, 2 * r * 2 * r * n, 1e-15);
  const Tensor2 s = love_weber_stress(w, kH, volume);
  const double expected = n * mg / (4 * r);
  EXPECT_NEAR(s.yy, expected, 1e-12 * expected);
  EXPECT_NEAR(s.xx, 0.0, 1e-12 * expected);
  EXPECT_NEAR(s.xy, 0.0, 1e-12 * expected);
}

// A free cluster of disks with arbitrary contact forces (no walls), rotated by α about the
// origin with its contact frames: σ' = R σ Rᵀ, and seen from the rotated normal R n_S the
// stress ratio and Ψ are unchanged. Tolerance: rounding relative to |σ| (1e-12).
TEST(Stress, RotatesWithTheConfiguration) {
  auto cluster = [](double deg) {
    World w;
    w.box.length = 1.0;
    const Vec2 centres[] = {{0, 0}, {2.1e-3, 0.3e-3}, {1.0e-3, 1.9e-3}, {-1.1e-3, 1.8e-3}};
    const double radii[] = {1.0e-3, 1.1e-3, 1.05e-3, 1.0e-3};
    for (int i = 0; i < 4; ++i) w.disks.add(test::rotate(centres[i], deg), radii[i], test::kRho);
    w.contacts.push_back(test::pair_contact(w, 0, 1, 3e-6, 1e-6));
    w.contacts.push_back(test::pair_contact(w, 0, 2, 5e-6, -2e-6));
    w.contacts.push_back(test::pair_contact(w, 1, 2, 2e-6, 0.5e-6));
    w.contacts.push_back(test::pair_contact(w, 0, 3, 4e-6, 1.5e-6));
    return w;
  };
  const double alpha = 33.0;
  const Tensor2 s = love_weber_stress(cluster(0), kH, 1.0);
  const Tensor2 s_rot = love_weber_stress(cluster(alpha), kH, 1.0);
  const double a = deg_to_rad(alpha), c = std::cos(a), sn = std::sin(a);
  // R σ Rᵀ with R = [c −s; s c].
  const Tensor2 expected{c * c * s.xx - 2 * c * sn * s.xy + sn * sn * s.yy,
                         c * sn * (s.xx - s.yy) + (c * c - sn * sn) * s.xy,
                         c * sn * (s.xx - s.yy) + (c * c - sn * sn) * s.xy,
                         sn * sn * s.xx + 2 * c * sn * s.xy + c * c * s.yy};
  const double scale = std::abs(s.xx) + std::abs(s.yy) + std::abs(s.xy);
  expect_tensor_near(s_rot, expected, 1e-12 * scale);
  const Vec2 n_s{0, 1};
  const SurfaceStress before = surface_stress(s, n_s);
  const SurfaceStress after = surface_stress(s_rot, test::rotate(n_s, alpha));
  EXPECT_NEAR(after.ratio, before.ratio, 1e-12);
  EXPECT_NEAR(after.psi_deg, before.psi_deg, 1e-9);
  EXPECT_NEAR(after.normal, before.normal, 1e-12 * scale);
}

// A straight line of disks along u, α clockwise from the vertical, loaded by compressive normal
// forces only: σ ∝ u ⊗ u, so Ψ = α, σ_N ∝ cos²α and σ_T = −t_S·σ n_S ∝ −sin α cos α, i.e.
// σ_T/σ_N = −tan α: compression leaning downhill (α > 0) is the opposite of a tilted pile.
TEST(Stress, TiltedCompressionAxisGivesPsiAndRatioSigns) {
  for (double alpha : {25.0, -25.0, 60.0}) {
    const Vec2 u{std::sin(deg_to_rad(alpha)), std::cos(deg_to_rad(alpha))};
    World w;
    w.box.length = 1.0;
    for (int i = 0; i < 4; ++i) w.disks.add(Vec2{0.5, 0.5} + (2.4e-3 * i) * u, 1.2e-3, test::kRho);
    for (int i = 0; i < 3; ++i)
      w.contacts.push_back(test::pair_contact(w, i, i + 1, 1e-6 * (i + 1)));
    const SurfaceStress s = surface_stress(love_weber_stress(w, kH, 1.0), {0, 1});
    EXPECT_NEAR(s.psi_deg, alpha, 1e-9);
    EXPECT_NEAR(s.ratio, -std::tan(deg_to_rad(alpha)), 1e-12);
  }
}

// One disk on the floor under gravity tilted by θ, held by the floor force f = −m g: the only
// arm is x_c − x_p = (0, −r), so σ_yy = m g r cos θ / V and σ_xy = −m g r sin θ / (2V) after
// symmetrisation. Hence σ_T/σ_N = tan θ / 2 > 0 for θ > 0 and the major axis is at
// ½ atan2(2σ_xy, σ_xx − σ_yy) = −90° + θ/2 from x, i.e. Ψ = −θ/2: the signs of the paper
// (σ_T/σ_N > 0, Ψ < 0 for θ > 0). Tolerance: rounding.
TEST(Stress, SingleGrainOnTheFloorUnderTiltedGravity) {
  for (double theta : {10.0, -10.0, 30.0}) {
    World w;
    w.box.length = 1.0;
    w.tilt_deg = theta;
    const double r = 1.25e-3;
    w.disks.add({0.5, r}, r, test::kRho);
    Contact floor = test::wall_contact(w, Wall::bottom, 0, 0);
    test::set_force(floor, (-w.disks.m[0]) * w.gravity_vector(), kH);
    w.contacts.push_back(floor);
    const SurfaceStress s = surface_stress(love_weber_stress(w, kH, 1.0), {0, 1});
    EXPECT_NEAR(s.ratio, 0.5 * std::tan(deg_to_rad(theta)), 1e-12);
    EXPECT_NEAR(s.psi_deg, -0.5 * theta, 1e-9);
    EXPECT_NEAR(s.normal, w.disks.m[0] * w.gravity * r * std::cos(deg_to_rad(theta)), 1e-15);
  }
}

// The Love–Weber sum of any set S of grains in balance reduces, as the whole pile's does, to the
// forces on S from outside it and its weight: Σ_{p∈S} Σ_{c∈p} f_c ⊗ (x_c − x_p) =
// Σ_{c: one grain p in S} f_p ⊗ x_c + Σ_{p∈S} m_p g ⊗ x_p (a contact inside S cancels at its x_c;
// f_p is the force on p, wall contacts included). Checked on all 2⁷ subsets of the balanced
// two-layer pile, the right side from the contact points of the construction; tolerance:
// rounding relative to one term m g r (1e-12), as above.
TEST(Stress, GrainMomentOfAnySubsetEqualsItsBoundaryForcesAndWeight) {
  const World w = test::two_layer_pile(12.0, kH);
  const int n = static_cast<int>(w.disks.size());
  const double scale = w.disks.m[0] * w.gravity * w.disks.r[0];
  for (int subset = 0; subset < (1 << n); ++subset) {
    std::vector<std::uint8_t> inside(n);
    for (int p = 0; p < n; ++p) inside[p] = (subset >> p) & 1;
    Tensor2 expected;
    for (int p = 0; p < n; ++p)
      if (inside[p]) expected += outer(w.disks.m[p] * w.gravity_vector(), w.disks.centre(p));
    for (const Contact& c : w.contacts) {
      const Vec2 f = (1.0 / kH) * test::frame_force(c, c.rn, c.rt);  // on b
      const bool a_in = c.a < n && inside[c.a], b_in = inside[c.b];
      if (a_in == b_in) continue;  // inside S (cancels) or outside it
      expected += outer(b_in ? f : (-1.0) * f, contact_point(w, c));
    }
    SCOPED_TRACE("subset " + std::to_string(subset));
    expect_tensor_near(grain_moment(w, kH, inside), expected, 1e-12 * scale);
  }
}

// Columns of equal disks (radius r, mass m) stacked on the floor in K = 6 bins of width d̄ = 2r,
// of n_i = 6, 8, 10, 10, 8, 6 disks. Contact j of a column (below its disk j, the floor for
// j = 0) carries on the disk above it N_j = (n − j) m g up and T_j = (n − j) τ along x. Disk j
// then has Σ_c f ⊗ (x_c − x_p) with xy = −r (T_j + T_{j+1}), yy = −r (N_j + N_{j+1}) (arms
// (0, ∓r)), and over the rows j = k … n − k − 1 of a window of margin k d̄ these add up to
// Σ_{u=k+1}^{n−k} (2u − 1) = n (n − 2k) times −r m g (yy) and −r τ (xy). With
// S = Σ_columns n_i (n_i − 2k) and V_Ω = Σ_columns 2r (2r n_i − 4r k) over the columns inside:
//   σ_yy = r m g S / V_Ω,  σ_xy = r τ S / (2 V_Ω),  σ_xx = 0.
// k = 1: the columns 1–4, S = 48 + 80 + 80 + 48 = 256, V_Ω = 4r² (6 + 8 + 8 + 6) = 112 r², 28
// disks; k = 0: every disk, S = Σ n_i² = 400, V_Ω = 4r² Σ n_i = 192 r² = V, the whole pile's σ.
// Tolerance: rounding (1e-12 relative).
TEST(Stress, WindowOfStackedColumnsInClosedForm) {
  const double r = 1.25e-3, tau_per_mg = 0.3;
  const int heights[] = {6, 8, 10, 10, 8, 6};
  World w;
  w.box.length = 12 * r;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < heights[i]; ++j)
      w.disks.add({(2 * i + 1) * r, r + 2 * r * j}, r, test::kRho);
  // Contacts once every disk is there: a wall's body number is N + wall.
  for (int i = 0, first = 0; i < 6; first += heights[i++]) {
    const double mg = w.disks.m[first] * w.gravity, tau = tau_per_mg * mg;
    for (int j = 0; j < heights[i]; ++j) {
      const double load = heights[i] - j;
      Contact c = j == 0 ? test::wall_contact(w, Wall::bottom, first, 0)
                         : test::pair_contact(w, first + j - 1, first + j, 0);
      test::set_force(c, {load * tau, load * mg}, kH);
      w.contacts.push_back(c);
    }
  }
  const double mg = w.disks.m[0] * w.gravity, tau = tau_per_mg * mg;
  const MeasureSettings settings;
  const FreeSurface surface = free_surface(w.disks, w.box, settings);
  const double dbar = w.disks.mean_diameter();
  struct Case {
    double margin, sum, area;
    std::size_t grains;
  };
  for (const Case k : {Case{1, 256, 112 * r * r, 28}, Case{0, 400, 192 * r * r, 48}}) {
    SCOPED_TRACE("margin " + std::to_string(k.margin));
    const StressWindow window = stress_window(w.disks, w.box, surface, k.margin * dbar);
    EXPECT_EQ(window.grains, k.grains);
    EXPECT_NEAR(window.area, k.area, 1e-12 * k.area);
    const Tensor2 s = grain_stress(w, kH, window.area, window.inside);
    const double yy = r * mg * k.sum / k.area;
    EXPECT_NEAR(s.yy, yy, 1e-12 * yy);
    EXPECT_NEAR(s.xy, r * tau * k.sum / (2 * k.area), 1e-12 * yy);
    EXPECT_NEAR(s.xx, 0.0, 1e-12 * yy);
  }
  const StressWindow all = stress_window(w.disks, w.box, surface, 0.0);
  const double volume = pile_volume(surface, w.box);
  expect_tensor_near(grain_stress(w, kH, all.area, all.inside), love_weber_stress(w, kH, volume),
                     1e-12 * r * mg * 400 / volume);
  // A margin of 3 d̄ leaves no room between the side margins (L = 6 d̄): no grain, no area.
  const StressWindow none = stress_window(w.disks, w.box, surface, 3 * dbar);
  EXPECT_EQ(none.grains, 0u);
  EXPECT_EQ(none.area, 0.0);
}

}  // namespace
}  // namespace unjam
