// A step on which the accelerated method's fallback used to fail: captured from a quick-preset
// tilt (pile 5 of master seed 0, 1000 disks, step 21 097 at θ_g ≈ 21.1°, 2025 contacts;
// bench/hard_problems harvest --defaults --tilt). The momentum does not converge in its 1000
// sweeps there, and the former fallback (plain sweeps from the momentum's start, adaptive
// cadence) ran to the 10 000-sweep cap; plain NLGS (forward, a check every 10 sweeps) converges
// in 1000 sweeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "local_law.hpp"
#include "local_update.hpp"
#include "nlgs.hpp"
#include "problem_dump.hpp"

namespace unjam {
namespace {

ContactProblem captured() {
  return read_contact_problem(std::filesystem::path(UNJAM_SOLVER_TEST_DATA) /
                              "tilt_fallback_step.h5");
}

// The momentum's fallback (plain under-relaxed sweeps from the best iterate) converges on its
// own, without the Anderson mixing (anderson_after = 0): the momentum spends its whole budget,
// and the returned impulses meet QM/16 by the reference norms, recomputed from them and the
// returned velocities (convergence_norms re-solves each contact from scratch). Measured: 3970
// sweeps (1013 with the adaptive cadence it was written with).
TEST(CapturedStep, FallbackConvergesWhereTheMomentumDoesNot) {
  ContactProblem p = captured();
  ASSERT_GT(p.contacts.size(), 2000u);
  SolverSettings s;
  s.anderson_after = 0;
  ASSERT_EQ(s.method, SolverMethod::accelerated);
  const SolveStats st = solve_contacts(p, s);
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(st.accelerated_sweeps, s.accelerate_sweeps);
  EXPECT_LT(st.sweeps, s.max_sweeps);
  const ConvergenceNorms ref = convergence_norms(p, s.tol);
  EXPECT_TRUE(is_converged(ref, ConvergenceNorm::qm16))
      << "QuadDV " << ref.quad_dv << " MaxmDV " << ref.maxm_dv;
}

// The returned impulses obey the Signorini–Coulomb law exactly as every NLGS update leaves
// them: R_n ≥ 0 and |R_t| ≤ μ R_n up to rounding (1e-12 relative: the under-relaxed update
// ω R_local + (1 − ω) R is a convex combination of two admissible impulses, so it stays in the
// cone but for the last bits), and the velocities are v_free + M⁻¹ H R to rounding (the sweeps
// update them contact by contact: 1e-12 of the largest velocity).
TEST(CapturedStep, ReturnedImpulsesAreAdmissibleAndVelocitiesConsistent) {
  const ContactProblem free = captured();
  ContactProblem p = free;
  ASSERT_TRUE(solve_contacts(p, SolverSettings{}).converged);
  for (const Contact& c : p.contacts) {
    ASSERT_GE(c.rn, 0.0);
    ASSERT_LE(std::abs(c.rt), c.mu * c.rn * (1.0 + 1e-12) + 1e-300);
  }
  std::vector<BodyVelocity> v = free.bodies;
  for (const Contact& c : p.contacts) apply_impulse(c, c.rn, c.rt, v[c.a], v[c.b]);
  double scale = 0.0;
  for (const BodyVelocity& b : v) scale = std::max({scale, std::abs(b.vx), std::abs(b.vy)});
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_NEAR(v[i].vx, p.bodies[i].vx, 1e-12 * scale) << i;
    ASSERT_NEAR(v[i].vy, p.bodies[i].vy, 1e-12 * scale) << i;
  }
}

}  // namespace
}  // namespace unjam
