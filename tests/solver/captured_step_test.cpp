// A step on which the accelerated method's fallback used to fail: captured from a quick-preset
// tilt (pile 5 of master seed 0, 1000 disks, step 21 097 at θ_g ≈ 21.1°, 2025 contacts;
// bench/hard_problems harvest --defaults --tilt). The momentum does not converge in its 1000
// sweeps there, and the former fallback (plain sweeps from the momentum's start, adaptive
// cadence) ran to the 10 000-sweep cap; plain NLGS (forward, a check every 10 sweeps) converges
// in 1000 sweeps.
#include "captured_step.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "local_law.hpp"
#include "nlgs.hpp"

namespace unjam {
namespace {

// The momentum's fallback (plain under-relaxed sweeps from the best iterate) converges on its
// own, without the Anderson mixing (anderson_after = 0): the momentum spends its whole budget,
// and the returned impulses meet QM/16 by the reference norms, recomputed from them and the
// returned velocities (convergence_norms re-solves each contact from scratch). Measured: 3970
// sweeps (1013 with the adaptive cadence it was written with).
TEST(CapturedStep, FallbackConvergesWhereTheMomentumDoesNot) {
  ContactProblem p = test::captured_step();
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
  const ContactProblem free = test::captured_step();
  ContactProblem p = free;
  ASSERT_TRUE(solve_contacts(p, SolverSettings{}).converged);
  test::expect_admissible_and_consistent(free, p);
}

}  // namespace
}  // namespace unjam
