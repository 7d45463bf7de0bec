#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "moreau_jean.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

// A pile of a few hundred disks settled once for all the tests of this file: dropped from a
// jittered lattice (scenes.hpp) with the paper's settings until E_k per grain < 1e-8 m̄ g d̄ for
// 1000 consecutive steps (SPEC §3), watching the energy and the overlaps at every step.
struct SettledPile {
  World world;
  StepSettings settings;
  int steps = 0;
  double max_overlap = 0;       // over all steps [m]
  double worst_identity = 0;    // max |ΔE − W_c| over steps [J/m]
  double worst_end_ratio = 0;   // max Σ_c R·u_{i+1} / (tol Σ_c R·WR) over converged steps
  int unconverged = 0;          // steps that reached the sweep cap
  double worst_cumulative = 0;  // max E(t) − E(0) [J/m]
  double energy_scale = 0;      // |E_p(0)| [J/m]
};

double ek_per_grain(const World& w) {
  const Disks& d = w.disks;
  return kinetic_energy(d) / d.size() / (d.mean_mass() * w.gravity * d.mean_diameter());
}

double mechanical_energy(const World& w) {
  return kinetic_energy(w.disks) + test::potential_energy(w);
}

// Local velocity of a contact (SPEC §2.2) for the body velocities (vx, vy, w) of the disks.
Vec2 local_velocity(const Contact& c, int n, const std::vector<double>& vx,
                    const std::vector<double>& vy, const std::vector<double>& w) {
  const bool disk_a = c.a < n;
  const double dvx = vx[c.b] - (disk_a ? vx[c.a] : 0.0), dvy = vy[c.b] - (disk_a ? vy[c.a] : 0.0);
  const double wa = disk_a ? w[c.a] : 0.0;
  return {dvx * c.nx + dvy * c.ny, -dvx * c.ny + dvy * c.nx - c.ra * wa - c.rb * w[c.b]};
}

// Discrete energy balance of the θ = 1/2 scheme. With v_{i+1} = v_i + h M⁻¹F + M⁻¹HR and
// q_{i+1} − q_i = h (v_i + v_{i+1})/2:
//   ΔE_k = (hF + HR)·(v_i + v_{i+1})/2,  ΔE_p = −hF·(v_i + v_{i+1})/2,
// so ΔE = ΔE_k + ΔE_p = W_c = Σ_c R·(u_i + u_{i+1})/2, u = Hᵀv in the frames of the step.
// The local law makes the end-of-step part R·u_{i+1} ≤ 0 (R_n u_n = −R_n max(0, g/h), R_t u_t ≤ 0)
// up to the solver tolerance; only the start-of-step part R·u_i can add energy (a contact that
// was separating or sliding the other way), which is the θ-scheme's own.
struct StepEnergy {
  double identity_error, end_work;
};
StepEnergy step_energy(const World& before, const World& after, double e_before) {
  const int n = static_cast<int>(before.disks.size());
  const Disks& d0 = before.disks;
  const Disks& d1 = after.disks;
  double work = 0.0, end_work = 0.0;
  for (const Contact& c : after.contacts) {
    const Vec2 u0 = local_velocity(c, n, d0.vx, d0.vy, d0.w);
    const Vec2 u1 = local_velocity(c, n, d1.vx, d1.vy, d1.w);
    work += 0.5 * (c.rn * (u0.x + u1.x) + c.rt * (u0.y + u1.y));
    end_work += c.rn * u1.x + c.rt * u1.y;
  }
  return {mechanical_energy(after) - e_before - work, end_work};
}

// Σ_c R·WR = Σ_c W_nn R_n² + W_tt R_t² [m/kg (N s/m)²], the scale of the norms' denominators.
double impulse_energy(const World& w) {
  double e = 0.0;
  for (const Contact& c : w.contacts) e += c.rn * c.rn * c.w_nn() + c.rt * c.rt * c.w_tt();
  return e;
}

const SettledPile& settled_pile() {
  static const SettledPile pile = [] {
    SettledPile p;
    p.world = test::lattice_pile(300, 20, 9);
    p.settings = test::paper_settings(0.5 * test::kDMin, 0.5);
    MoreauJean mj;
    const double e0 = mechanical_energy(p.world);
    p.energy_scale = std::abs(test::potential_energy(p.world));
    int calm = 0;
    while (p.steps < 20000 && calm < 1000) {
      const World before = p.world;
      const double e = mechanical_energy(before);
      const StepStats st = mj.step(p.world, p.settings);
      ++p.steps;
      p.max_overlap = std::max(p.max_overlap, st.max_overlap);
      const StepEnergy se = step_energy(before, p.world, e);
      p.worst_identity = std::max(p.worst_identity, std::abs(se.identity_error));
      if (st.solve.converged) {
        p.worst_end_ratio = std::max(
            p.worst_end_ratio, se.end_work / (p.settings.solver.tol * impulse_energy(p.world)));
      } else {
        ++p.unconverged;
      }
      p.worst_cumulative = std::max(p.worst_cumulative, mechanical_energy(p.world) - e0);
      calm = ek_per_grain(p.world) < 1e-8 ? calm + 1 : 0;
    }
    return p;
  }();
  return pile;
}

TEST(Pile, SettlesWithoutOverlap) {
  const SettledPile& p = settled_pile();
  EXPECT_LT(p.steps, 20000) << "did not come to rest";
  const double d = p.world.disks.mean_diameter();
  EXPECT_LT(p.max_overlap, 1e-3 * d);  // SPEC §2.3
  EXPECT_LT(max_overlap(p.world), 1e-3 * d);
}

// The energy: (1) the discrete balance ΔE = W_c holds each step to rounding of the energies
// themselves (1e-12 |E_p|: sums of a few hundred terms of size |E_p|/N); (2) at the end of each
// converged step the contacts do no positive work beyond the solver's residual: u_{i+1} is off
// the law by at most the check's ΔU, and by Cauchy–Schwarz Σ|R||ΔU| ≤ √(n Σ|R|²|ΔU|²), which the
// Quad criterion (QuadDVR < 1) keeps below tol n MeanWRR ≈ tol Σ R·WR (measured ratio ≤ 0.22);
// (3) the energy never rises above its initial value: the kinetic energy gained never exceeds
// the work of gravity (to rounding, 1e-12 |E_p|).
TEST(Pile, EnergyNeverRisesAboveTheWorkOfGravity) {
  const SettledPile& p = settled_pile();
  EXPECT_LT(p.worst_identity, 1e-12 * p.energy_scale);
  EXPECT_LT(p.worst_end_ratio, 1.0);
  EXPECT_LT(p.worst_cumulative, 1e-12 * p.energy_scale);
  EXPECT_LE(p.unconverged, 5) << "non-convergence is counted, and must stay rare";
}

// Net force and torque on each grain from its contacts and gravity, and the sum of the wall
// reactions, from the impulses and frames of the last step (forces = impulses / h).
struct Balance {
  double worst_force = 0;   // max_i |Σ F + m g| / (m g)
  double worst_torque = 0;  // max_i |Σ τ| / (m g r)
  Vec2 walls;               // Σ of the forces the walls exert on the disks [N/m]
};
Balance balance(const World& w, double h) {
  const int n = static_cast<int>(w.disks.size());
  const Vec2 g = w.gravity_vector();
  std::vector<Vec2> f(n);
  std::vector<double> torque(n, 0.0);
  for (int i = 0; i < n; ++i) f[i] = w.disks.m[i] * g;
  Balance b;
  for (const Contact& c : w.contacts) {
    const Vec2 normal{c.nx, c.ny};
    const Vec2 force = (1.0 / h) * (c.rn * normal + c.rt * perp(normal));  // on b
    f[c.b] = f[c.b] + force;
    torque[c.b] -= c.rb * c.rt / h;
    if (c.a < n) {
      f[c.a] = f[c.a] - force;
      torque[c.a] -= c.ra * c.rt / h;
    } else {
      b.walls = b.walls + force;
    }
  }
  for (int i = 0; i < n; ++i) {
    const double mg = w.disks.m[i] * w.gravity;
    b.worst_force = std::max(b.worst_force, norm(f[i]) / mg);
    b.worst_torque = std::max(b.worst_torque, std::abs(torque[i]) / (mg * w.disks.r[i]));
  }
  return b;
}

// At rest, each grain's net force is m Δv / h, and the solver accepts local velocity errors up to
// 16.666 tol (QM/16 max norm) of the typical |W R| ≈ g h: the imbalance stays below 16.666 tol
// of m g (resp. m g r for the torque). The wall reactions balance the total weight M g: their
// sum differs from −M g by Σ_i m_i Δv_i / h (disk–disk forces cancel in pairs), bounded by the
// same fraction of M g.
TEST(Pile, EveryGrainInForceAndTorqueBalance) {
  const SettledPile& p = settled_pile();
  const Balance b = balance(p.world, p.settings.h);
  const double bound = 16.666 * p.settings.solver.tol;
  EXPECT_LT(b.worst_force, bound);
  EXPECT_LT(b.worst_torque, bound);
  double mass = 0;
  for (double m : p.world.disks.m) mass += m;
  const double weight = mass * p.world.gravity;
  EXPECT_NEAR(b.walls.x, 0.0, bound * weight);
  EXPECT_NEAR(b.walls.y, weight, bound * weight);
}

}  // namespace
}  // namespace unjam
