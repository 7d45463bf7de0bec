#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "local_law.hpp"
#include "moreau_jean.hpp"
#include "nlgs.hpp"
#include "rng.hpp"
#include "scenes.hpp"

namespace unjam {
namespace {

// The textbook NLGS sweep, written here from SPEC §2.2–2.4 without any of the solver's
// machinery (schedule, packing, wall shortcuts): visit the contacts one by one in the visiting
// order, compute the local velocity from the two bodies, the trial impulses
// R* = R − W⁻¹(u + gap_term), project them (local_law.hpp), relax, and add the impulse
// change to both bodies. The operations are written in the same order as contact.hpp states
// them, so that the solver, whatever order it evaluates independent contacts in, must agree
// with it bit for bit.
void reference_sweep(ContactProblem& p, const std::vector<std::uint32_t>& order, double omega) {
  const double inv_h = 1.0 / p.h;
  for (std::uint32_t k : order) {
    Contact& c = p.contacts[k];
    BodyVelocity& A = p.bodies[c.a];
    BodyVelocity& B = p.bodies[c.b];
    const double dvx = B.vx - A.vx, dvy = B.vy - A.vy;
    const double un = dvx * c.nx + dvy * c.ny;
    const double ut = dvy * c.nx - dvx * c.ny - c.ra * A.w - c.rb * B.w;
    const double rn_trial =
        c.rn - (un + gap_term(c.gap, inv_h, p.overlap_recovery, p.overlap_slop)) * c.inv_w_nn;
    const double rt_trial = c.rt - ut * c.inv_w_tt;
    const LocalSolution s = project_coulomb(rn_trial, rt_trial, c.mu);
    const double rn = omega * s.rn + (1.0 - omega) * c.rn;
    const double rt = omega * s.rt + (1.0 - omega) * c.rt;
    const double drn = rn - c.rn, drt = rt - c.rt;
    const double px = drn * c.nx - drt * c.ny, py = drn * c.ny + drt * c.nx;
    B.vx += B.inv_m * px;
    B.vy += B.inv_m * py;
    B.w -= c.cb * drt;
    A.vx -= A.inv_m * px;
    A.vy -= A.inv_m * py;
    A.w -= c.ca * drt;
    c.rn = rn;
    c.rt = rt;
    c.status = s.status;
  }
}

void reference_warm_start(ContactProblem& p) {
  for (const Contact& c : p.contacts) {
    const double px = c.rn * c.nx - c.rt * c.ny, py = c.rn * c.ny + c.rt * c.nx;
    BodyVelocity& A = p.bodies[c.a];
    BodyVelocity& B = p.bodies[c.b];
    B.vx += B.inv_m * px;
    B.vy += B.inv_m * py;
    B.w -= c.cb * c.rt;
    A.vx -= A.inv_m * px;
    A.vy -= A.inv_m * py;
    A.w -= c.ca * c.rt;
  }
}

// Fisher–Yates with the solver's generator, as SPEC §2.4's seeded shuffle.
std::vector<std::uint32_t> visiting_order(std::size_t n, bool shuffle, std::uint64_t seed) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (!shuffle) return order;
  Rng rng(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  return order;
}

// Problems captured from 100 falling disks at several stages: free fall (few contacts),
// impacts, settling; with open, stick and slide contacts and wall contacts.
std::vector<ContactProblem> captured_problems() {
  std::vector<ContactProblem> problems;
  World w = test::lattice_pile(100, 10, 3);
  StepSettings s = test::paper_settings(0.5 * test::kDMin, 0.5);
  s.solver.first_check = 0;  // the problems these tests were written on: the momentum restarts
  MoreauJean mj;
  for (int k = 0; k < 600; ++k) {
    if (k % 100 == 99) mj.capture_next_problem();
    mj.step(w, s);
    if (k % 100 == 99) problems.push_back(*mj.captured_problem());
  }
  return problems;
}

void expect_bitwise_equal(const ContactProblem& a, const ContactProblem& b) {
  for (std::size_t k = 0; k < a.bodies.size(); ++k) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.bodies[k].vx),
              std::bit_cast<std::uint64_t>(b.bodies[k].vx))
        << "body " << k;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.bodies[k].vy),
              std::bit_cast<std::uint64_t>(b.bodies[k].vy))
        << "body " << k;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.bodies[k].w),
              std::bit_cast<std::uint64_t>(b.bodies[k].w))
        << "body " << k;
  }
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.contacts[k].rn),
              std::bit_cast<std::uint64_t>(b.contacts[k].rn))
        << "contact " << k;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.contacts[k].rt),
              std::bit_cast<std::uint64_t>(b.contacts[k].rt))
        << "contact " << k;
    ASSERT_EQ(a.contacts[k].status, b.contacts[k].status) << "contact " << k;
  }
}

struct SweepCase {
  bool shuffle;
  double omega;
  int sweeps;
  SweepOrder direction = SweepOrder::forward;
};

class SweepMatchesReference : public testing::TestWithParam<SweepCase> {};
void expect_matches_reference(const SweepCase& sc, int lanes);

// A fixed number of sweeps (the convergence check only reads), from each captured problem, with
// packets of each width (and the widest available by default).
TEST_P(SweepMatchesReference, BitForBit) {
  const SweepCase sc = GetParam();
  for (int lanes : {0, 2, 4}) {
    if (lanes == 4 && !wide_packets_available()) continue;
    SCOPED_TRACE(testing::Message() << "lanes " << lanes);
    expect_matches_reference(sc, lanes);
    if (HasFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Orders, SweepMatchesReference,
                         testing::Values(SweepCase{false, 1.0, 7}, SweepCase{true, 1.0, 7},
                                         SweepCase{false, 0.7, 5}, SweepCase{true, 1.3, 3},
                                         SweepCase{false, 1.0, 4, SweepOrder::backward},
                                         SweepCase{true, 1.0, 5, SweepOrder::symmetric},
                                         SweepCase{false, 1.2, 6, SweepOrder::symmetric}));

void expect_matches_reference(const SweepCase& sc, int lanes) {
  SolverWorkspace reused;
  reused.lanes = lanes;
  for (const ContactProblem& captured : captured_problems()) {
    SolverSettings s;
    s.method = SolverMethod::nlgs;  // the reference is the plain sweep
    s.shuffle = sc.shuffle;
    s.shuffle_seed = 99;
    s.relaxation = sc.omega;
    s.max_sweeps = sc.sweeps;
    s.cadence = CheckCadence::fixed;
    s.check_every = sc.sweeps;
    s.order = sc.direction;
    s.tol = 1e-300;  // never converged before the cap
    ContactProblem solved = captured, fresh = captured, expected = captured;
    solve_contacts(solved, s, reused);
    SolverWorkspace new_workspace;
    new_workspace.lanes = lanes;
    solve_contacts(fresh, s, new_workspace);
    reference_warm_start(expected);
    const std::vector<std::uint32_t> order =
        visiting_order(expected.contacts.size(), sc.shuffle, 99);
    const std::vector<std::uint32_t> reversed(order.rbegin(), order.rend());
    // backward: every sweep in the reverse visiting order; symmetric: forward first, then in turn
    for (int k = 0; k < sc.sweeps; ++k) {
      const bool back = sc.direction == SweepOrder::backward ||
                        (sc.direction == SweepOrder::symmetric && k % 2 == 1);
      reference_sweep(expected, back ? reversed : order, sc.omega);
    }
    SCOPED_TRACE(testing::Message() << captured.contacts.size() << " contacts");
    expect_bitwise_equal(solved, expected);
    expect_bitwise_equal(fresh, expected);
  }
}

// The accelerated method (SolverMethod::accelerated) written from its definition (nlgs.cpp,
// Momentum) on the textbook sweep above, so that the sweep's fused extrapolation of the packets'
// impulses (PacketMomentum, contact_packet.hpp) is checked against the plain expressions: before
// each sweep from sweep `accelerate_after` on, θ' = (1 + √(1 + 4θ²))/2, β = (θ − 1)/θ',
// Z = R + β (R − R_prev) for every contact and the same for every disk's velocities, R_prev = R;
// the first such sweep and the one after a restart only record R_prev = R (θ = 1). A check every
// `check_every` sweeps restarts the momentum when its criterion ratio (the reference norms)
// rose above 1.2 times the last check's (kRestartRise). At the end the velocities are
// v_free + M⁻¹ H R, summed in the visiting order as the solver's packets do.
struct AcceleratedCase {
  bool shuffle;
  int accelerate_after;
  int check_every;
  int sweeps;
  SweepOrder direction;
};

struct ReferenceMomentum {
  std::vector<double> rn, rt;   // R_prev
  std::vector<BodyVelocity> v;  // v(R_prev) of the disks
  double theta = 1.0, last_ratio = std::numeric_limits<double>::infinity();
  bool has_prev = false;

  void extrapolate(ContactProblem& p, std::size_t n_disks) {
    if (!has_prev) {
      rn.clear();
      rt.clear();
      for (const Contact& c : p.contacts) {
        rn.push_back(c.rn);
        rt.push_back(c.rt);
      }
      v.assign(p.bodies.begin(), p.bodies.begin() + static_cast<std::ptrdiff_t>(n_disks));
      theta = 1.0;
      has_prev = true;
      return;
    }
    const double theta_next = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * theta * theta));
    const double beta = (theta - 1.0) / theta_next;
    theta = theta_next;
    for (std::size_t k = 0; k < p.contacts.size(); ++k) {
      Contact& c = p.contacts[k];
      const double r_n = c.rn, r_t = c.rt;
      c.rn = r_n + beta * (r_n - rn[k]);
      c.rt = r_t + beta * (r_t - rt[k]);
      rn[k] = r_n;
      rt[k] = r_t;
    }
    for (std::size_t b = 0; b < n_disks; ++b) {
      BodyVelocity& now = p.bodies[b];
      const BodyVelocity was = now;
      now.vx = was.vx + beta * (was.vx - v[b].vx);
      now.vy = was.vy + beta * (was.vy - v[b].vy);
      now.w = was.w + beta * (was.w - v[b].w);
      v[b] = was;
    }
  }

  // After a check with this ratio.
  void checked(double ratio) {
    if (ratio > 1.2 * last_ratio) has_prev = false;
    last_ratio = ratio;
  }
};

class AcceleratedSweepMatchesReference : public testing::TestWithParam<AcceleratedCase> {};

TEST_P(AcceleratedSweepMatchesReference, BitForBit) {
  const AcceleratedCase ac = GetParam();
  int restarts = 0, accelerated = 0;
  for (int lanes : {0, 2, 4}) {
    if (lanes == 4 && !wide_packets_available()) continue;
    SCOPED_TRACE(testing::Message() << "lanes " << lanes);
    SolverWorkspace reused;
    reused.lanes = lanes;
    for (const ContactProblem& captured : captured_problems()) {
      SolverSettings s;
      s.method = SolverMethod::accelerated;
      s.shuffle = ac.shuffle;
      s.shuffle_seed = 99;
      s.max_sweeps = ac.sweeps;
      s.cadence = CheckCadence::fixed;
      s.check_every = ac.check_every;
      s.order = ac.direction;
      s.accelerate_after = ac.accelerate_after;
      s.accelerate_sweeps = ac.sweeps;  // no fallback: the momentum to the last sweep
      s.tol = 1e-300;                   // never converged before the cap
      ContactProblem solved = captured, expected = captured;
      const SolveStats stats = solve_contacts(solved, s, reused);
      restarts += stats.restarts;
      accelerated += stats.accelerated_sweeps;
      reference_warm_start(expected);
      std::vector<std::uint32_t> order = visiting_order(expected.contacts.size(), ac.shuffle, 99);
      if (ac.direction == SweepOrder::backward) std::reverse(order.begin(), order.end());
      const std::size_t n_disks = expected.bodies.size() - kWallCount;
      ReferenceMomentum momentum;
      for (int k = 0; k < ac.sweeps; ++k) {
        if (k >= ac.accelerate_after) momentum.extrapolate(expected, n_disks);
        reference_sweep(expected, order, 1.0);
        if ((k + 1) % ac.check_every == 0 && k + 1 >= ac.accelerate_after)
          momentum.checked(criterion_ratio(convergence_norms(expected, s.tol), s.norm));
      }
      // v = v_free + M⁻¹ H R: the warm start of the contacts in the forward visiting order.
      if (ac.direction == SweepOrder::backward) std::reverse(order.begin(), order.end());
      ContactProblem ordered = captured;
      for (std::size_t k = 0; k < order.size(); ++k)
        ordered.contacts[k] = expected.contacts[order[k]];
      reference_warm_start(ordered);
      expected.bodies = ordered.bodies;
      SCOPED_TRACE(testing::Message() << captured.contacts.size() << " contacts");
      expect_bitwise_equal(solved, expected);
      if (HasFailure()) return;
    }
  }
  // The comparison covers the extrapolating sweeps and the restarts (record sweeps after the
  // first).
  EXPECT_GT(accelerated, 0);
  EXPECT_GT(restarts, 0);
}

INSTANTIATE_TEST_SUITE_P(Momentum, AcceleratedSweepMatchesReference,
                         testing::Values(AcceleratedCase{false, 0, 2, 40, SweepOrder::forward},
                                         AcceleratedCase{false, 3, 5, 40, SweepOrder::backward},
                                         AcceleratedCase{true, 10, 10, 60, SweepOrder::backward},
                                         AcceleratedCase{true, 2, 3, 30, SweepOrder::forward}));

// The solver relies on wall bodies being immovable; a problem that breaks this is refused
// rather than solved wrongly.
TEST(Sweep, RefusesMovingWalls) {
  ContactProblem p = captured_problems().back();
  p.bodies.back().vx = 1e-3;
  EXPECT_THROW(solve_contacts(p, SolverSettings{}), std::invalid_argument);
}

}  // namespace
}  // namespace unjam
