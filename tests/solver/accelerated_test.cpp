// SolverMethod::accelerated (Nesterov momentum on the NLGS sweeps, nlgs.cpp): the same law and
// criterion as the plain sweeps, in fewer sweeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "local_update.hpp"
#include "moreau_jean.hpp"
#include "nlgs.hpp"
#include "rng.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

using test::paper_settings;

SolverSettings accelerated(int after) {
  SolverSettings s;
  s.method = SolverMethod::accelerated;
  s.accelerate_after = after;
  return s;
}

// The plain sweeps, the reference the momentum is compared with.
SolverSettings plain_sweeps() {
  SolverSettings s;
  s.method = SolverMethod::nlgs;
  return s;
}

// k disks of random radii stacked on one vertical line from the floor, each touching the next.
World column(int k) {
  World w;
  w.box.length = 0.1;
  Rng rng(static_cast<std::uint64_t>(k));
  double y = 0.0;
  for (int i = 0; i < k; ++i) {
    const double r = 0.5 * rng.uniform(test::kDMin, test::kDMax);
    y += r;
    w.disks.add({0.05, y}, r, test::kRho);
    y += r;
  }
  return w;
}

// The first step of a column from rest and zero impulses: the contact below disk j carries the
// weight of the disks above, N_j = g Σ_{i≥j} m_i, and T = 0. The problem is determinate, so the
// solution is unique; a residual at the criterion's level tol leaves force errors up to about
// k² tol of the total weight (the chain's condition number; column_test.cpp measures 0.5 k² tol
// for the plain sweeps), whichever method reached it. Bound: k² tol. From zero impulses the
// plain sweeps need many sweeps (the error decays like a 1D Laplacian's: ~k²), the momentum
// ~k: measured 50 vs 570 sweeps (k = 20) and 90 vs 1280 (k = 40) at tol 1.666e-4, 740 vs 10300
// at 1e-10 (k = 40). Bound: half as many.
TEST(Accelerated, ColumnCarriesTheWeightAboveInFewerSweeps) {
  for (int k : {20, 40}) {
    for (double tol : {1.666e-4, 1e-10}) {
      SCOPED_TRACE(testing::Message() << k << " disks, tol " << tol);
      StepSettings s = paper_settings(0.5 * test::kDMin, 0.5);
      s.solver = accelerated(0);
      s.solver.tol = tol;
      s.solver.max_sweeps = 100000;
      World w = column(k);
      MoreauJean mj;
      const SolveStats st = mj.step(w, s).solve;
      ASSERT_TRUE(st.converged);
      EXPECT_GT(st.accelerated_sweeps, 0);
      std::vector<double> above(k + 1, 0.0);
      for (int i = k - 1; i >= 0; --i) above[i] = above[i + 1] + w.disks.m[i] * w.gravity;
      for (const Contact& c : w.contacts) {
        if (c.a == wall_body(k, Wall::bottom)) {
          EXPECT_NEAR(c.rn / s.h, above[0], k * k * tol * above[0]);
        } else if (c.a < k) {
          EXPECT_NEAR(c.rn / s.h, above[c.b], k * k * tol * above[0]) << c.a << "-" << c.b;
        }
        EXPECT_EQ(c.rt, 0.0);
      }
      StepSettings plain = s;
      plain.solver.method = SolverMethod::nlgs;
      World again = column(k);
      MoreauJean mj2;
      const SolveStats nlgs = mj2.step(again, plain).solve;
      ASSERT_TRUE(nlgs.converged);
      EXPECT_LT(2 * st.sweeps, nlgs.sweeps);
    }
  }
}

// The contact problem of a tilted pile: 150 disks deposited on a lattice, settled, then gravity
// turned to 20° (μ = 0.5): the next step redistributes the forces through the whole pile.
struct Tilted {
  ContactProblem problem;
  StepSettings settings;
};

const Tilted& tilted() {
  static const Tilted t = [] {
    Tilted tp;
    World w = test::lattice_pile(150, 10, 7);
    tp.settings = paper_settings(0.5 * test::kDMin, 0.5);
    MoreauJean mj;
    for (int k = 0; k < 400; ++k) mj.step(w, tp.settings);
    w.tilt_deg = 20.0;
    mj.capture_next_problem();
    mj.step(w, tp.settings);
    tp.problem = *mj.captured_problem();
    return tp;
  }();
  return t;
}

// Measured: 580 plain sweeps, 140 with the momentum (279 contacts).
TEST(Accelerated, TiltedPileIsAHardProblemForThePlainSweeps) {
  ContactProblem p = tilted().problem;
  const SolveStats st = solve_contacts(p, plain_sweeps());
  EXPECT_TRUE(st.converged);
  EXPECT_GT(st.sweeps, 100);
  EXPECT_GT(p.contacts.size(), 200u);
}

// v = v_free + M⁻¹ H R in problem order, the NLGS's own warm-start arithmetic.
std::vector<BodyVelocity> velocities_of(const ContactProblem& free, const ContactProblem& solved) {
  std::vector<BodyVelocity> v = free.bodies;
  for (const Contact& c : solved.contacts) apply_impulse(c, c.rn, c.rt, v[c.a], v[c.b]);
  return v;
}

// The returned impulses meet the criterion by the reference norms, in fewer sweeps, and the
// velocities are exactly those of the impulses (the extrapolated velocities are recomputed).
TEST(Accelerated, TiltedPileMeetsTheCriterionWithConsistentVelocities) {
  const Tilted& t = tilted();
  ContactProblem plain = t.problem;
  const SolveStats nlgs = solve_contacts(plain, plain_sweeps());
  for (int after : {0, 10}) {
    ContactProblem p = t.problem;
    const SolveStats st = solve_contacts(p, accelerated(after));
    SCOPED_TRACE(testing::Message() << "accelerate_after " << after);
    ASSERT_TRUE(st.converged);
    EXPECT_GT(st.accelerated_sweeps, 0);
    EXPECT_LT(2 * st.sweeps, nlgs.sweeps);
    EXPECT_TRUE(is_converged(convergence_norms(p, 1.666e-4), ConvergenceNorm::qm16));
    const std::vector<BodyVelocity> v = velocities_of(t.problem, p);
    for (std::size_t i = 0; i < v.size(); ++i) {
      ASSERT_EQ(v[i].vx, p.bodies[i].vx) << i;
      ASSERT_EQ(v[i].vy, p.bodies[i].vy) << i;
      ASSERT_EQ(v[i].w, p.bodies[i].w) << i;
    }
  }
}

// Signorini–Coulomb at the returned impulses, within the criterion: the impulses are admissible
// exactly (each is a local solution of its last sweep), and the local velocities complementary
// up to the criterion's largest local residual, 16.666 tol QuadWR (QuadWR the rms of |W_kk R_k|,
// the velocity scale of the norms).
TEST(Accelerated, SignoriniCoulombHoldsWithinTheCriterion) {
  const Tilted& t = tilted();
  ContactProblem p = t.problem;
  const double tol = 1.666e-4;
  ASSERT_TRUE(solve_contacts(p, accelerated(10)).converged);
  double wr2 = 0.0;
  int active = 0;
  for (const Contact& c : p.contacts) {
    if (c.rn == 0.0 && c.rt == 0.0) continue;
    wr2 += std::pow(c.w_nn() * c.rn, 2) + std::pow(c.w_tt() * c.rt, 2);
    ++active;
  }
  ASSERT_GT(active, 0);
  const double eps = 16.666 * tol * std::sqrt(wr2 / active);
  int sliding = 0;
  for (const Contact& c : p.contacts) {
    const LocalVelocity u = local_velocity(c, p.bodies[c.a], p.bodies[c.b]);
    const double un = u.un + gap_term(c.gap, 1.0 / p.h, p.overlap_recovery, p.overlap_slop);
    EXPECT_GE(c.rn, 0.0);
    EXPECT_LE(std::abs(c.rt), c.mu * c.rn);
    EXPECT_GE(un, -eps);
    if (c.rn > 0.0) {
      EXPECT_LE(std::abs(un), eps);
    }
    if (std::abs(c.rt) < c.mu * c.rn) {
      EXPECT_LE(std::abs(u.ut), eps);
    } else if (c.rn > 0.0) {
      EXPECT_LE(u.ut * c.rt, eps * std::abs(c.rt));  // sliding against the friction
      ++sliding;
    }
  }
  EXPECT_GT(sliding, 0);
}

// Both methods solved tightly (tol 1e-9) reach the same solution: the body velocities agree to
// about κ tol of the velocity scale (the largest change from the free velocities), κ the
// condition number of the pile's scaled Delassus matrix (10²–10³ for these 15 layers; the
// velocities are compared because the impulses of hyperstatic loops need not be unique).
// Measured: 3.5e-7; bound 1e-5. Without the Anderson mixing (anderson_after = 0): the methods
// compared are the sweeps and the momentum; the mixing, tuned at the default tolerance, did not
// reach 1e-9 within 10⁶ sweeps on this pile (measured), where the plain sweeps do.
TEST(Accelerated, MatchesTheTightNlgsSolution) {
  const Tilted& t = tilted();
  SolverSettings tight;
  tight.tol = 1e-9;
  tight.max_sweeps = 1000000;
  tight.anderson_after = 0;
  ContactProblem ref = t.problem;
  ASSERT_TRUE(solve_contacts(ref, tight).converged);
  SolverSettings fast = accelerated(10);
  fast.tol = 1e-9;
  fast.max_sweeps = 1000000;
  fast.anderson_after = 0;
  ContactProblem p = t.problem;
  ASSERT_TRUE(solve_contacts(p, fast).converged);
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const BodyVelocity &a = ref.bodies[i], &b = p.bodies[i], &f = t.problem.bodies[i];
    scale = std::max({scale, std::abs(a.vx - f.vx), std::abs(a.vy - f.vy)});
    diff = std::max({diff, std::abs(a.vx - b.vx), std::abs(a.vy - b.vy)});
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(diff, 1e-5 * scale) << diff / scale;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Same input, same bits: twice with fresh scratch memory, once with a used one, and with either
// packet width.
TEST(Accelerated, SameBitsEveryTime) {
  const Tilted& t = tilted();
  ContactProblem first = t.problem;
  const SolveStats a = solve_contacts(first, accelerated(10));
  SolverWorkspace used;
  for (int lanes : {0, 2, 4}) {
    used.lanes = lanes;
    for (int k = 0; k < 2; ++k) {
      ContactProblem again = t.problem;
      const SolveStats b = solve_contacts(again, accelerated(10), used);
      EXPECT_EQ(a.sweeps, b.sweeps);
      EXPECT_EQ(a.restarts, b.restarts);
      for (std::size_t i = 0; i < first.contacts.size(); ++i) {
        ASSERT_TRUE(same_bits(first.contacts[i].rn, again.contacts[i].rn)) << i;
        ASSERT_TRUE(same_bits(first.contacts[i].rt, again.contacts[i].rt)) << i;
      }
      for (std::size_t i = 0; i < first.bodies.size(); ++i)
        ASSERT_TRUE(same_bits(first.bodies[i].vx, again.bodies[i].vx)) << i;
    }
  }
}

// The fallback: with a budget of 3 accelerated sweeps the plain sweeps take over from the
// impulses where the momentum started, on velocities recomputed from them, and still meet the
// criterion. From there the sweeps update the velocities as the plain solve does, contact by
// contact, so they match v_free + M⁻¹ H R to rounding (1e-12 of the largest velocity), not bit
// for bit.
TEST(Accelerated, PlainSweepsTakeOverAfterTheBudget) {
  const Tilted& t = tilted();
  SolverSettings s = accelerated(10);
  s.accelerate_sweeps = 3;
  ContactProblem p = t.problem;
  const SolveStats st = solve_contacts(p, s);
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(st.accelerated_sweeps, 3);
  EXPECT_GT(st.sweeps, 13);
  EXPECT_TRUE(is_converged(convergence_norms(p, s.tol), ConvergenceNorm::qm16));
  const std::vector<BodyVelocity> v = velocities_of(t.problem, p);
  double scale = 0.0;
  for (const BodyVelocity& b : v) scale = std::max({scale, std::abs(b.vx), std::abs(b.vy)});
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_NEAR(v[i].vx, p.bodies[i].vx, 1e-12 * scale) << i;
    ASSERT_NEAR(v[i].vy, p.bodies[i].vy, 1e-12 * scale) << i;
  }
}

// A step that converges within accelerate_after sweeps is the plain solve, bit for bit.
TEST(Accelerated, EasyStepIsThePlainSolve) {
  const Tilted& t = tilted();
  ContactProblem solved = t.problem;
  ASSERT_TRUE(solve_contacts(solved, plain_sweeps()).converged);
  ContactProblem warm = t.problem;
  warm.contacts = solved.contacts;  // warm start from the solution: converges in 10 sweeps
  ContactProblem a = warm, b = warm;
  const SolveStats plain = solve_contacts(a, plain_sweeps());
  const SolveStats fast = solve_contacts(b, accelerated(10));
  EXPECT_EQ(fast.accelerated_sweeps, 0);
  EXPECT_EQ(plain.sweeps, fast.sweeps);
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    ASSERT_TRUE(same_bits(a.contacts[i].rn, b.contacts[i].rn)) << i;
    ASSERT_TRUE(same_bits(a.contacts[i].rt, b.contacts[i].rt)) << i;
  }
}

TEST(Accelerated, RefusesSymmetricSweeps) {
  ContactProblem p = tilted().problem;
  SolverSettings s = accelerated(0);
  s.order = SweepOrder::symmetric;
  EXPECT_THROW(solve_contacts(p, s), std::invalid_argument);
}

}  // namespace
}  // namespace unjam
