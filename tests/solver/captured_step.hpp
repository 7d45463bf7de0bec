// Contact problems captured from 1000-disk tilts (tests/solver/data): tilt_fallback_step.h5, a
// step the momentum alone does not converge; tilt_mixing_stall_step.h5, one the Anderson mixing
// does not converge either. And the check that a solve's returned impulses are admissible and its
// velocities consistent with them: the solver tests of the fallback and of the Anderson mixing
// share both.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "contact_problem.hpp"
#include "local_update.hpp"
#include "problem_dump.hpp"

namespace unjam::test {

inline ContactProblem captured_step(const char* file = "tilt_fallback_step.h5") {
  return read_contact_problem(std::filesystem::path(UNJAM_SOLVER_TEST_DATA) / file);
}

// R_n ≥ 0 and |R_t| ≤ μ R_n up to 1e-12 relative (an under-relaxed update ω R_local + (1 − ω) R
// is a convex combination of two admissible impulses: in the cone but for the last bits), and
// the velocities of `solved` are those of `free` plus M⁻¹ H R to 1e-12 of the largest velocity
// (the sweeps update them contact by contact).
inline void expect_admissible_and_consistent(const ContactProblem& free,
                                             const ContactProblem& solved) {
  for (const Contact& c : solved.contacts) {
    ASSERT_GE(c.rn, 0.0);
    ASSERT_LE(std::abs(c.rt), c.mu * c.rn * (1.0 + 1e-12) + 1e-300);
  }
  std::vector<BodyVelocity> v = free.bodies;
  for (const Contact& c : solved.contacts) apply_impulse(c, c.rn, c.rt, v[c.a], v[c.b]);
  double scale = 0.0;
  for (const BodyVelocity& b : v) scale = std::max({scale, std::abs(b.vx), std::abs(b.vy)});
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_NEAR(v[i].vx, solved.bodies[i].vx, 1e-12 * scale) << i;
    ASSERT_NEAR(v[i].vy, solved.bodies[i].vy, 1e-12 * scale) << i;
  }
}

}  // namespace unjam::test
