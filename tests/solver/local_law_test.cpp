#include "local_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "contact_detection.hpp"
#include "nlgs.hpp"
#include "rng.hpp"

namespace unjam {
namespace {

constexpr double kEps = 2.220446049250313e-16;

// A random local problem; each of b_n, u_t⁰, μ is exactly 0 one time in 20 to hit the borders
// of the branches.
LocalProblem random_problem(Rng& rng) {
  auto maybe_zero = [&](double v) { return rng.below(20) == 0 ? 0.0 : v; };
  LocalProblem p;
  p.w_nn = std::exp(rng.uniform(std::log(1e-2), std::log(1e2)));
  p.w_tt = p.w_nn * rng.uniform(0.5, 4.0);
  p.bn = maybe_zero(rng.uniform(-1.0, 1.0));
  p.ut0 = maybe_zero(rng.uniform(-1.0, 1.0));
  p.mu = maybe_zero(rng.uniform(0.0, 1.0));
  return p;
}

// The solution checked against the law itself: Signorini (R_n ≥ 0, u_n ≥ 0, R_n u_n = 0) and
// Coulomb (|R_t| ≤ μR_n; slide: |R_t| = μR_n exactly, u_t opposite to R_t; stick: u_t = 0), with
// u = b + W R. u_n and u_t are differences of nearly equal numbers when they should vanish: they
// are 0 up to a few roundings of |b_n| resp. |u_t⁰|, hence the bounds 4 eps |b|.
void expect_satisfies_law(const LocalProblem& p, const LocalSolution& s) {
  const double un = p.bn + p.w_nn * s.rn, ut = p.ut0 + p.w_tt * s.rt;
  const double un_tol = 4 * kEps * std::abs(p.bn), ut_tol = 4 * kEps * std::abs(p.ut0);
  EXPECT_GE(s.rn, 0.0);
  EXPECT_GE(un, -un_tol);
  EXPECT_LE(std::abs(s.rn * un), s.rn * un_tol);
  EXPECT_LE(std::abs(s.rt), p.mu * s.rn);
  switch (s.status) {
    case ContactStatus::open:
      EXPECT_EQ(s.rn, 0.0);
      EXPECT_EQ(s.rt, 0.0);
      EXPECT_GE(p.bn, 0.0);
      break;
    case ContactStatus::stick:
      EXPECT_GT(s.rn, 0.0);
      EXPECT_LE(std::abs(ut), ut_tol);
      break;
    case ContactStatus::slide:
      EXPECT_GT(s.rn, 0.0);
      EXPECT_EQ(std::abs(s.rt), p.mu * s.rn);  // exactly critical
      EXPECT_GT(std::abs(ut), ut_tol);         // really sliding
      EXPECT_LE(ut * s.rt, 0.0);               // dissipative: u_t opposite to R_t
      if (s.rt != 0.0) {
        EXPECT_LT(ut * s.rt, 0.0);  // strictly, unless μ = 0
      }
      break;
  }
}

// Independent closed form of the same solution (W_nt = 0): the normal impulse is the
// projection of −b_n/W_nn on R_n ≥ 0, the tangential one the projection of −u_t⁰/W_tt on the
// friction interval [−μR_n, μR_n]. Statuses: open iff R_n = 0, slide iff the clamp was active.
void expect_matches_projection(const LocalProblem& p, const LocalSolution& s) {
  const double rn = std::max(0.0, -p.bn / p.w_nn);
  const double rt_free = -p.ut0 / p.w_tt;
  const double rt = std::clamp(rt_free, -p.mu * rn, p.mu * rn);
  EXPECT_DOUBLE_EQ(s.rn, rn);
  EXPECT_DOUBLE_EQ(s.rt, rt);
  const ContactStatus status = rn == 0.0       ? ContactStatus::open
                               : rt == rt_free ? ContactStatus::stick
                                               : ContactStatus::slide;
  EXPECT_EQ(s.status, status);
}

TEST(LocalLaw, RandomProblemsSatisfySignoriniAndCoulomb) {
  Rng rng(2024);
  int counts[3] = {0, 0, 0};
  for (int k = 0; k < 20000; ++k) {
    const LocalProblem p = random_problem(rng);
    const LocalSolution s = solve_local(p);
    SCOPED_TRACE(testing::Message() << "bn " << p.bn << " ut0 " << p.ut0 << " mu " << p.mu);
    expect_satisfies_law(p, s);
    expect_matches_projection(p, s);
    ++counts[static_cast<int>(s.status)];
    if (HasFailure()) return;
  }
  // Every branch was exercised many times.
  for (int c : counts) EXPECT_GT(c, 2000);
}

// project_coulomb on trial impulses directly, including the exact borders |R_t*| = μR_n*
// (stick, by the ≤ of the law) and R_n* = 0 (open).
TEST(LocalLaw, ProjectCoulombBorders) {
  EXPECT_EQ(project_coulomb(0.0, 1.0, 0.5).status, ContactStatus::open);
  EXPECT_EQ(project_coulomb(-1.0, 0.0, 0.5).rn, 0.0);
  const LocalSolution border = project_coulomb(2.0, -1.0, 0.5);
  EXPECT_EQ(border.status, ContactStatus::stick);
  EXPECT_EQ(border.rt, -1.0);
  const LocalSolution slide = project_coulomb(2.0, -1.5, 0.5);
  EXPECT_EQ(slide.status, ContactStatus::slide);
  EXPECT_EQ(slide.rt, -1.0);
  const LocalSolution frictionless = project_coulomb(2.0, 1e-300, 0.0);
  EXPECT_EQ(frictionless.status, ContactStatus::slide);
  EXPECT_EQ(frictionless.rt, 0.0);
}

// Velocity of the material point p of a rigid disk with centre c: v + ω ẑ × (p − c).
Vec2 point_velocity(const BodyVelocity& v, Vec2 c, Vec2 p) {
  return {v.vx - v.w * (p.y - c.y), v.vy + v.w * (p.x - c.x)};
}

// One contact solved by the NLGS in impulse form, against solve_local on the local problem
// built here by rigid-body kinematics (velocity of each disk's own contact point, not the
// formula of contact.hpp), and with the body velocity change checked against Newton–Euler:
// Δv_b = F/m_b, Δω_b = (p_b − x_b) × F / I_b and the opposite on a, F = R_n n + R_t t. This
// fixes the sign conventions of SPEC §2.2 end to end.
TEST(LocalLaw, SingleContactSolveMatchesKinematicsAndNewtonEuler) {
  Rng rng(77);
  for (int k = 0; k < 2000; ++k) {
    Disks d;
    const double ra = rng.uniform(1e-3, 1.5e-3), rb = rng.uniform(1e-3, 1.5e-3);
    const double angle = rng.uniform(0.0, 2 * kPi), dist = ra + rb + rng.uniform(-1e-5, 1e-4);
    d.add({0.05, 0.05}, ra, 2600);
    d.add({0.05 + dist * std::cos(angle), 0.05 + dist * std::sin(angle)}, rb, 2600);
    std::vector<Contact> contacts;
    BroadPhase bp;
    detect_contacts(d, d.x, d.y, Box{0.1}, {1.5e-4}, {rng.uniform(0.0, 1.0), 0.5}, bp, contacts);
    ASSERT_EQ(contacts.size(), 1u);
    ContactProblem problem;
    problem.h = 2e-4;
    for (int i = 0; i < 2; ++i)
      problem.bodies.push_back(
          {rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-50.0, 50.0), d.inv_m[i]});
    problem.bodies.resize(2 + kWallCount);  // the wall bodies, immovable
    problem.contacts = contacts;
    const Contact& c = contacts[0];
    const Vec2 n{c.nx, c.ny}, t = perp(n), xa = d.centre(0), xb = d.centre(1);
    const Vec2 pa = xa + ra * n, pb = xb - rb * n;
    const std::vector<BodyVelocity> v0 = problem.bodies;
    const Vec2 du = point_velocity(v0[1], xb, pb) - point_velocity(v0[0], xa, pa);
    const LocalProblem local{
        dot(du, n) + std::max(0.0, c.gap / problem.h), dot(du, t), d.inv_m[0] + d.inv_m[1],
        d.inv_m[0] + d.inv_m[1] + ra * ra * d.inv_i[0] + rb * rb * d.inv_i[1], c.mu};
    const LocalSolution expected = solve_local(local);
    solve_contacts(problem, SolverSettings{});
    const Contact& s = problem.contacts[0];
    // Impulse form R − W⁻¹u versus −b/W: a few roundings on quantities of size |R|.
    const double scale = std::abs(expected.rn) + 1e-20;
    EXPECT_NEAR(s.rn, expected.rn, 1e-12 * scale);
    EXPECT_NEAR(s.rt, expected.rt, 1e-12 * scale);
    EXPECT_EQ(s.status, expected.status);
    const Vec2 f = s.rn * n + s.rt * t;
    const BodyVelocity& a1 = problem.bodies[0];
    const BodyVelocity& b1 = problem.bodies[1];
    const double dv_tol = 1e-12 * (0.1 + scale * d.inv_m[1]);  // relative to |v| + |Δv|
    EXPECT_NEAR(b1.vx - v0[1].vx, f.x * d.inv_m[1], dv_tol);
    EXPECT_NEAR(b1.vy - v0[1].vy, f.y * d.inv_m[1], dv_tol);
    EXPECT_NEAR(a1.vx - v0[0].vx, -f.x * d.inv_m[0], dv_tol);
    EXPECT_NEAR(a1.vy - v0[0].vy, -f.y * d.inv_m[0], dv_tol);
    const double w_tol = 1e-12 * (50.0 + scale * d.inv_i[1] * rb);
    EXPECT_NEAR(b1.w - v0[1].w, cross(pb - xb, f) * d.inv_i[1], w_tol);
    EXPECT_NEAR(a1.w - v0[0].w, cross(pa - xa, -1.0 * f) * d.inv_i[0], w_tol);
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace unjam
