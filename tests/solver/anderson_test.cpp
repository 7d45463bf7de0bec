// The Anderson-accelerated sweeps (anderson.hpp, SolverSettings::anderson_after): on a column,
// whose forces are known in closed form, and on a step captured from a quick-preset tilt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "captured_step.hpp"
#include "local_law.hpp"
#include "local_update.hpp"
#include "moreau_jean.hpp"
#include "nlgs.hpp"
#include "rng.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

// The contact problem of the first step of k disks stacked on the floor from rest, impulses 0.
ContactProblem column_problem(int k, StepSettings& s, double& gravity) {
  World w;
  w.box.length = 0.1;
  Rng rng(7);
  double y = 0.0;
  for (int i = 0; i < k; ++i) {
    const double r = 0.5 * rng.uniform(test::kDMin, test::kDMax);
    w.disks.add({0.05, y + r}, r, test::kRho);
    y += 2 * r;
  }
  s = test::paper_settings(0.5 * test::kDMin, 0.5);
  MoreauJean mj;
  mj.capture_next_problem();
  mj.step(w, s);
  gravity = w.gravity;
  return *mj.captured_problem();
}

// On a column the sweeps are Gauss–Seidel on a 1D Laplacian: a cold start needs ~k² sweeps per
// decade of the residual (30 disks at tol 1e-10: 6430 sweeps, measured). All contacts stick and
// the tangential impulses stay 0, so each sweep is one affine map of the k normal impulses, on
// which Anderson's mixing with a window m ≥ k is GMRES preconditioned by the sweep: in exact
// arithmetic it ends in at most k + 1 mixed sweeps (measured: 30). Bound 2k, for rounding. The
// forces are then the weight above each contact within k² tol of the total weight (the NLGS's
// bound at a residual tol, column_test.cpp).
TEST(Anderson, SolvesAColumnInFewSweepsToTheWeightAbove) {
  const int k = 30;  // the window of the mixing (anderson.cpp, kAndersonDepth)
  StepSettings step;
  double gravity = 0.0;  // [m/s²]
  const ContactProblem problem = column_problem(k, step, gravity);
  SolverSettings s = step.solver;
  s.method = SolverMethod::nlgs;
  s.tol = 1e-10;
  s.max_sweeps = 1000;
  ContactProblem plain = problem;
  ASSERT_FALSE(solve_contacts(plain, s).converged);
  s.anderson_after = 1;
  ContactProblem p = problem;
  const SolveStats st = solve_contacts(p, s);
  ASSERT_TRUE(st.converged);
  EXPECT_LE(st.sweeps, 2 * k);
  EXPECT_EQ(st.anderson_sweeps, st.sweeps - 1);
  std::vector<double> above(k + 1, 0.0);  // g Σ_{i≥j} m_i [N/m]
  for (int i = k - 1; i >= 0; --i) above[i] = above[i + 1] + gravity / p.bodies[i].inv_m;
  for (const Contact& c : p.contacts) {
    const double weight = c.a >= k ? above[0] : above[c.b];  // the floor carries everything
    EXPECT_NEAR(c.rn / p.h, weight, k * k * s.tol * above[0]) << c.a << "-" << c.b;
    EXPECT_EQ(c.rt, 0.0);
  }
}

// The captured step (captured_step_test.cpp): the momentum spends its 1000 sweeps without
// converging; with anderson_after = 1010 the mixing takes over instead of the fallback (measured:
// 144 mixed sweeps) and the returned impulses meet QM/16 by the reference norms.
TEST(Anderson, ConvergesOnTheCapturedStepAfterTheMomentum) {
  ContactProblem p = test::captured_step();
  SolverSettings s;
  s.anderson_after = s.accelerate_after + s.accelerate_sweeps;
  const SolveStats st = solve_contacts(p, s);
  ASSERT_TRUE(st.converged);
  EXPECT_EQ(st.accelerated_sweeps, s.accelerate_sweeps);
  EXPECT_GT(st.anderson_sweeps, 0);
  EXPECT_EQ(st.sweeps, s.anderson_after + st.anderson_sweeps);
  const ConvergenceNorms ref = convergence_norms(p, s.tol);
  EXPECT_TRUE(is_converged(ref, ConvergenceNorm::qm16))
      << "QuadDV " << ref.quad_dv << " MaxmDV " << ref.maxm_dv;
}

// A step that converges before anderson_after sweeps is the solve without the mixing, bit for
// bit; here the captured step through the momentum's fallback alone (anderson_after = 0,
// measured: 3970 sweeps), against anderson_after one sweep beyond.
TEST(Anderson, AStepConvergedBeforeItIsUnchanged) {
  ContactProblem a = test::captured_step(), b = a;
  SolverSettings s;
  s.anderson_after = 0;
  const SolveStats sa = solve_contacts(a, s);
  ASSERT_TRUE(sa.converged);
  s.anderson_after = sa.sweeps + 1;
  const SolveStats sb = solve_contacts(b, s);
  EXPECT_EQ(sb.sweeps, sa.sweeps);
  EXPECT_EQ(sb.anderson_sweeps, 0);
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    ASSERT_EQ(a.contacts[k].rn, b.contacts[k].rn) << k;
    ASSERT_EQ(a.contacts[k].rt, b.contacts[k].rt) << k;
  }
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    ASSERT_EQ(a.bodies[i].vx, b.bodies[i].vx) << i;
    ASSERT_EQ(a.bodies[i].vy, b.bodies[i].vy) << i;
    ASSERT_EQ(a.bodies[i].w, b.bodies[i].w) << i;
  }
}

// A step of the quick reproduction's tilt of pile 1 (step 24 410, tilt_mixing_stall_step.h5):
// the mixing does not converge it (an earlier build, without the cap, kept the same best point
// through 98 000 mixed sweeps), the reference's plain sweeps from the warm start do (measured:
// 3980 at ω = 1, 4880 at ω = 0.8). So the mixing stops after its 2000 sweeps, and the plain
// sweeps at ω = 0.8 start again from the warm start: the solve then ends as that plain solve
// alone, bit for bit, 4000 sweeps later. Without the finish, max_sweeps = anderson_after + 2000
// ends unconverged.
TEST(Anderson, PlainSweepsFinishWhereTheMixingStalls) {
  const ContactProblem free = test::captured_step("tilt_mixing_stall_step.h5");
  SolverSettings s;
  const int mixing = 2000;  // nlgs.cpp, kMixingSweeps
  s.max_sweeps = s.anderson_after + mixing;
  ContactProblem alone = free;
  const SolveStats sa = solve_contacts(alone, s);
  ASSERT_FALSE(sa.converged);
  EXPECT_EQ(sa.anderson_sweeps, mixing);
  s.max_sweeps = SolverSettings{}.max_sweeps;
  ContactProblem p = free;
  const SolveStats st = solve_contacts(p, s);
  ASSERT_TRUE(st.converged);
  EXPECT_EQ(st.anderson_sweeps, mixing);
  SolverSettings damped;  // the finish's sweeps alone (nlgs.cpp, kFallbackRelaxation)
  damped.method = SolverMethod::nlgs;
  damped.anderson_after = 0;
  damped.relaxation = 0.8;
  ContactProblem q = free;
  const SolveStats sq = solve_contacts(q, damped);
  ASSERT_TRUE(sq.converged);
  EXPECT_EQ(st.sweeps, s.anderson_after + mixing + sq.sweeps);
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    ASSERT_EQ(p.contacts[k].rn, q.contacts[k].rn) << k;
    ASSERT_EQ(p.contacts[k].rt, q.contacts[k].rt) << k;
  }
  const ConvergenceNorms ref = convergence_norms(p, s.tol);
  EXPECT_TRUE(is_converged(ref, ConvergenceNorm::qm16))
      << "QuadDV " << ref.quad_dv << " MaxmDV " << ref.maxm_dv;
  test::expect_admissible_and_consistent(free, p);
}

// The law on what the mixing returns: a sweep's output, so R_n ≥ 0 and |R_t| ≤ μ R_n (up to
// 1e-12 relative: the restart's under-relaxed updates are convex combinations of admissible
// impulses); the velocities are v_free + M⁻¹ H R (1e-12 of the largest: the sweep updates them
// contact by contact); and Signorini's complementarity holds at the tolerance: with ΔU the
// change a local solve would make, the local solution (R⁺, u⁺) obeys the law exactly and
// MaxmDV < 16.666 bounds |ΔU| < δ = 16.666 tol QuadWR for every contact, so
// |min(W_nn R_n, u_n)| ≤ δ (u_n with the gap term; if R⁺_n > 0 then u_n = −ΔU_n, else
// W_nn R_n = −ΔU_n and u_n ≥ −δ).
TEST(Anderson, ReturnedImpulsesObeyTheLaw) {
  const ContactProblem free = test::captured_step();
  ContactProblem p = free;
  SolverSettings s;
  s.anderson_after = s.accelerate_after + s.accelerate_sweeps;
  ASSERT_TRUE(solve_contacts(p, s).converged);
  test::expect_admissible_and_consistent(free, p);
  // QuadWR over the contacts with R̄ ≠ 0, from the returned impulses and their local solutions.
  const double inv_h = 1.0 / p.h;
  double wr2 = 0.0;
  int n = 0;
  std::vector<double> un(p.contacts.size());
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    const Contact& c = p.contacts[k];
    const LocalVelocity u = local_velocity(c, p.bodies[c.a], p.bodies[c.b]);
    const double gap = gap_term(c.gap, inv_h, p.overlap_recovery, p.overlap_slop);
    un[k] = u.un + gap;
    const LocalSolution l = local_solution(c, u, gap);
    if (c.rn + l.rn == 0.0 && c.rt + l.rt == 0.0) continue;
    ++n;
    const double a = c.w_nn() * c.rn, b = c.w_tt() * c.rt, d = c.w_nn() * l.rn, e = c.w_tt() * l.rt;
    wr2 += 0.5 * (a * a + b * b + d * d + e * e);
  }
  ASSERT_GT(n, 0);
  const double delta = 16.666 * s.tol * std::sqrt(wr2 / n) * (1.0 + 1e-9);
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    const Contact& c = p.contacts[k];
    EXPECT_LE(std::abs(std::min(c.w_nn() * c.rn, un[k])), delta) << k;
  }
}

}  // namespace
}  // namespace unjam
