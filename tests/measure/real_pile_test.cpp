// Observables of a pile settled by the real engine (place_disks, then Moreau–Jean steps), then
// tilted: the checks of the paper that need a disordered packing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "contact_geometry.hpp"
#include "coordination.hpp"
#include "deposition.hpp"
#include "energy.hpp"
#include "moreau_jean.hpp"
#include "stress.hpp"
#include "surface.hpp"

namespace unjam {
namespace {

// The step settings a run derives from the default configuration for this pile.
StepSettings paper_step(const World& w) {
  StepSettings s;  // h = 2e-4 s, θ = 1/2
  s.detection.alert = 0.1 * w.disks.min_radius();
  s.law.overlap_slop = 1e-4 * w.disks.mean_diameter();
  s.law.mu_grain = 0.5;
  s.law.mu_wall = 0.5;
  return s;
}

// Steps until E_k per grain < 1e-8 for 200 consecutive steps; false if `cap` steps pass first.
bool settle(World& w, MoreauJean& engine, const StepSettings& s, int cap) {
  int calm = 0;
  for (int i = 0; i < cap; ++i) {
    engine.step(w, s);
    calm = kinetic_energy_per_grain(w.disks, w.gravity) < 1e-8 ? calm + 1 : 0;
    if (calm >= 200) return true;
  }
  return false;
}

// 300 disks (d ∈ [2, 3] mm) in a box of 32 d̄: a pile about 9.4 d̄ thick, with the aspect ratio
// L/H ≈ 3.4 of the paper's pile (120 d̄ × 35 d̄), so that the side walls carry a comparable share.
// Settling takes about 1300 steps (a few seconds), so one test makes all the checks on one pile
// (gtest_discover_tests runs every test in its own process).
World settled_pile() {
  DepositionSettings d;
  d.disks = 300;
  d.box_length = 32;
  d.seed = 1;
  World w = place_disks(d);
  MoreauJean engine;
  EXPECT_TRUE(settle(w, engine, paper_step(w), 8000)) << "pile did not come to rest";
  return w;
}

SurfaceStress pile_stress(const World& w, double h) {
  const FreeSurface surface = free_surface(w.disks, w.box, MeasureSettings{});
  return surface_stress(love_weber_stress(w, h, pile_volume(surface, w.box)),
                        surface_normal(surface));
}

// At rest the walls carry the weight, Σ_walls F = Σ m g, and the Love–Weber sum equals the
// moments of the external forces (stress_test derives both): with the solver's own sign
// conventions for n, t and the impulses, these fail if contact_force has the wrong sign or
// frame. The residual is the momentum change m Δv / h of a step at rest, below 1e-3 of the
// weight here (E_k < 1e-8 m̄ g d̄ means velocities ~1e-4 √(g d̄) ~ 2e-5 m/s).
void expect_walls_carry_weight_and_stress_balances_gravity(const World& w) {
  const double h = paper_step(w).h;
  const auto f = wall_forces(w, h);
  double weight = 0;
  Tensor2 external;
  for (std::size_t p = 0; p < w.disks.size(); ++p) {
    weight += w.disks.m[p] * w.gravity;
    external += outer(w.disks.m[p] * w.gravity_vector(), w.disks.centre(p));
  }
  for (const Contact& c : w.contacts)
    if (is_wall_contact(w, c)) external += outer(contact_force(c, h), contact_point(w, c));
  EXPECT_NEAR(f[0].y + f[1].y + f[2].y, -weight, 1e-3 * weight);
  EXPECT_NEAR(f[0].x + f[1].x + f[2].x, 0.0, 1e-3 * weight);
  const Tensor2 m = contact_moment(w, h);
  const double scale = std::abs(external.yy);
  EXPECT_NEAR(m.yy, external.yy, 2e-3 * scale);
  EXPECT_NEAR(m.xx, external.xx, 2e-3 * scale);
  EXPECT_NEAR(0.5 * (m.xy + m.yx), 0.5 * (external.xy + external.yx), 2e-3 * scale);
}

// θ_g = 0: box and gravity are symmetric under x → L − x, so σ_T averages to 0 over deposits and
// one deposit keeps the shear of its disorder and of its surface slope (±1–3° for so small a
// pile). With ~600 active contacts each adding a shear f_x l_y of either sign of order 0.3 of its
// f_y l_y, σ_T/σ_N ~ 0.3/√600 ≈ 0.012; seeds 1–10 of this set-up gave |σ_T/σ_N| ≤ 0.045:
// tolerance 0.08.
// Ψ ≈ 0 is only as sharp as the pile is anisotropic: in the frame (t_S, n_S),
// tan 2Ψ = −2σ_T / (σ_N − σ_tt), and these piles are nearly isotropic (K = σ_tt/σ_N ≈ 0.75–1.05
// over seeds 1–10), so a shear ratio within the 0.08 above allows |Ψ| up to
// ½ atan2(0.16, 1 − K): 14° at K = 0.85, 38° at K = 0.96. That is the tolerance, from the
// measured K; if σ_tt ≥ σ_N the major axis lies along the surface and Ψ tells nothing.
// Then gravity turns to 10° at 0.01°/step: the pile shears downhill, σ_T/σ_N > 0 and Ψ < 0, of
// the order of the paper's 0.8 tan 10° = 0.14: within a factor 4 below (the side walls of this
// thin pile carry more of the downhill load than the paper's; seeds 1–10 gave 0.012–0.113, mean
// 0.078) and 2 above, [0.035, 0.28].
void expect_stress_ratio_and_psi_on_first_loading(World w) {
  const StepSettings s = paper_step(w);
  const SurfaceStress flat = pile_stress(w, s.h);
  std::printf("theta_g 0: stress_ratio %.4f psi %.2f deg\n", flat.ratio, flat.psi_deg);
  EXPECT_NEAR(flat.ratio, 0.0, 0.08);
  const Vec2 n_s = surface_normal(free_surface(w.disks, w.box, MeasureSettings{}));
  const Tensor2 sigma = love_weber_stress(w, s.h, 1.0);  // V cancels in K
  const double k =
      dot(surface_tangent(n_s), apply(sigma, surface_tangent(n_s))) / dot(n_s, apply(sigma, n_s));
  const double psi_tolerance = 0.5 * rad_to_deg(std::atan2(2 * 0.08, 1 - k));
  std::printf("theta_g 0: K %.3f, Psi tolerance %.1f deg\n", k, psi_tolerance);
  EXPECT_NEAR(flat.psi_deg, 0.0, psi_tolerance);
  MoreauJean engine;
  for (int i = 0; i < 1000; ++i) {
    w.tilt_deg = 0.01 * (i + 1);
    engine.step(w, s);
  }
  const SurfaceStress tilted = pile_stress(w, s.h);
  const FreeSurface surface = free_surface(w.disks, w.box, MeasureSettings{});
  const double theta = w.tilt_deg - surface.slope_deg;
  std::printf("theta_g 10, theta %.3f: stress_ratio %.4f (0.8 tan theta %.4f) psi %.2f deg\n",
              theta, tilted.ratio, 0.8 * std::tan(deg_to_rad(theta)), tilted.psi_deg);
  EXPECT_GT(tilted.ratio, 0.035);
  EXPECT_LT(tilted.ratio, 0.28);
  EXPECT_LT(tilted.psi_deg, 0.0);
}

// The window stress (docs/observables.md): at margin 0 the window holds every grain and its area
// is the pile area, so it is the whole pile's σ (to rounding, 1e-12 of |σ|: the area is summed
// bin by bin rather than as L × mean h). At margin 2 d̄ (a window 28 d̄ × ≈ 5.4 d̄ of this
// 9.4 d̄ pile) the grains inside are in balance, so their Love–Weber sum is fixed by the forces
// on them from the grains across the window's edge and by their weight, as the whole pile's is
// by the walls and the weight (stress_test derives it); same residual and tolerance as above.
void expect_window_stress_is_the_piles_at_margin_zero_and_balances_its_edge(const World& w) {
  const double h = paper_step(w).h;
  const FreeSurface surface = free_surface(w.disks, w.box, MeasureSettings{});
  const StressWindow all = stress_window(w.disks, w.box, surface, 0.0);
  EXPECT_EQ(all.grains, w.disks.size());
  const Tensor2 pile = love_weber_stress(w, h, pile_volume(surface, w.box));
  const Tensor2 window = grain_stress(w, h, all.area, all.inside);
  const double size = std::abs(pile.xx) + std::abs(pile.yy) + std::abs(pile.xy);
  EXPECT_NEAR(window.xx, pile.xx, 1e-12 * size);
  EXPECT_NEAR(window.yy, pile.yy, 1e-12 * size);
  EXPECT_NEAR(window.xy, pile.xy, 1e-12 * size);
  const StressWindow inner = stress_window(w.disks, w.box, surface, 2 * w.disks.mean_diameter());
  const int n = static_cast<int>(w.disks.size());
  Tensor2 external;
  for (int p = 0; p < n; ++p)
    if (inner.inside[p]) external += outer(w.disks.m[p] * w.gravity_vector(), w.disks.centre(p));
  for (const Contact& c : w.contacts) {
    const bool a_in = c.a < n && inner.inside[c.a], b_in = inner.inside[c.b];
    if (a_in != b_in)
      external +=
          outer(b_in ? contact_force(c, h) : (-1.0) * contact_force(c, h), contact_point(w, c));
  }
  const Tensor2 m = grain_moment(w, h, inner.inside);
  std::printf("window at 2 d: %zu grains, moment yy %.6g vs edge and weight %.6g\n", inner.grains,
              m.yy, external.yy);
  ASSERT_GT(inner.grains, 100u);
  const double scale = std::abs(external.yy);
  EXPECT_NEAR(m.yy, external.yy, 2e-3 * scale);
  EXPECT_NEAR(m.xx, external.xx, 2e-3 * scale);
  EXPECT_NEAR(0.5 * (m.xy + m.yx), 0.5 * (external.xy + external.yx), 2e-3 * scale);
}

TEST(RealPile, SettledThenTiltedToTenDegrees) {
  const World w = settled_pile();
  expect_walls_carry_weight_and_stress_balances_gravity(w);
  expect_window_stress_is_the_piles_at_margin_zero_and_balances_its_edge(w);
  expect_stress_ratio_and_psi_on_first_loading(w);
}

}  // namespace
}  // namespace unjam
