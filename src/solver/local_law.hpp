// The exact local contact law: velocity-level Signorini + Coulomb with gap, "IQS" form (SPEC §2.3).
//
// Glossary: (u_n⁰, u_t⁰) local velocity of the contact with its own impulse removed (all other
// impulses in place); b_n = u_n⁰ + max(0, g_m/h); W_nn, W_tt the diagonal Delassus block
// (W_nt = 0 for disks). After the solve the local velocity is u_n = b_n + W_nn R_n (the gap
// term included), u_t = u_t⁰ + W_tt R_t.
//
// Derivation. With W_nt = 0 the normal velocity does not depend on R_t, so Signorini
// (R_n ≥ 0, u_n ≥ 0, R_n u_n = 0) alone fixes R_n: R_n = 0 if b_n ≥ 0, else u_n = 0, i.e.
// R_n = −b_n/W_nn. Coulomb then has three branches: open (R = 0); stick (u_t = 0, i.e.
// R_t = R_t* = −u_t⁰/W_tt, admissible if |R_t*| ≤ μR_n); slide (|R_t| = μR_n with u_t opposite
// to R_t: R_t = μR_n sign(R_t*), for then u_t = W_tt(R_t − R_t*) has the sign of −R_t*).
// Exactly one branch holds, so the enumeration is the exact solution: no regularisation.
//
// The sweep works in impulse form: the trial impulses R_n* = −b_n/W_nn and R_t* = −u_t⁰/W_tt are
// computed from the current impulse and velocity with precomputed 1/W, avoiding divisions.
#pragma once

#include <cmath>

#include "contact.hpp"

namespace unjam {

// The law on trial impulses (R_n*, R_t*), friction coefficient μ ≥ 0, written once for one
// contact (T = double) and for W contacts in the lanes of a vector (T a vector of doubles,
// packet_kernel.hpp): the same operations in the same order in every lane, so the sweep, the
// check pass and the tests run this one definition.
//   open  if R_n* ≤ 0:        R = 0;
//   stick if |R_t*| ≤ μR_n*:  R = R*;
//   slide otherwise:          R = (R_n*, μR_n* sign R_t*).
// Written with selects rather than early returns: in a moving pile the branch of neighbouring
// contacts is unpredictable, and a mispredicted branch in the sweep costs more than evaluating
// both sides. The values are the same as the enumeration's for every input (NaN included).
// Ops supplies select(mask, a, b), abs(x) and copysign(magnitude, sign) for T.
template <class T, class Mask>
struct Projection {
  T rn, rt;
  Mask open, stick;  // the branch: open, else stick or slide
};

template <class Ops, class T>
[[gnu::always_inline]] inline auto coulomb_projection(T rn_trial, T rt_trial, T mu) {
  const auto open = rn_trial <= T{};
  const T limit = mu * rn_trial;
  const auto stick = Ops::abs(rt_trial) <= limit;
  const T rt = Ops::select(open, T{}, Ops::select(stick, rt_trial, Ops::copysign(limit, rt_trial)));
  return Projection<T, decltype(open)>{Ops::select(open, T{}, rn_trial), rt, open, stick};
}

// The lane operations of one contact.
struct ScalarOps {
  static double select(bool m, double a, double b) { return m ? a : b; }
  static double abs(double x) { return std::abs(x); }
  static double copysign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
};

struct LocalSolution {
  double rn, rt;
  ContactStatus status;
};

// coulomb_projection for one contact, with its status.
inline LocalSolution project_coulomb(double rn_trial, double rt_trial, double mu) {
  const auto p = coulomb_projection<ScalarOps>(rn_trial, rt_trial, mu);
  const ContactStatus status = p.open    ? ContactStatus::open
                               : p.stick ? ContactStatus::stick
                                         : ContactStatus::slide;
  return {p.rn, p.rt, status};
}

// The gap term of the Signorini condition u_n + gap_term ≥ 0 ⊥ R_n ≥ 0 (the law stays exact: no
// penalty, no regularisation). An open pair may close its gap g_m > 0 within the step:
// max(0, g_m/h). An overlapping pair (g_m < 0) must not approach (SPEC §2.3: β = 0, +0 exactly,
// the former max(0, g_m/h)), or with overlap recovery β > 0 must separate at β|g_m|/h: an
// overlap decays by the factor (1 − θβ) a step instead of drifting. The velocity-level law lets
// the solver's residual (below tol) close overlapped pairs a little every step; over 10⁵
// quasi-static steps that reaches 5e-3 d̄ when each step stops at the first check that passes.
// The separation velocity is bounded by β × overlap / h (1e-2 × 1e-4 d̄ / h ≈ 1e-5 m/s on the
// paper's pile): a kinetic energy per grain below 1e-8 m̄ g d̄, the settling threshold.
// Measured on a 1000-disk pile cycled 0 → 10° → −10° → 10° at 0.001°/step (50 000 steps), largest
// overlap / solid fraction C / Z at the end: β = 0 with the adaptive check 3.5e-3 d̄ / 0.8024 /
// 3.313 (the drift compacts the pile); β = 0 with a check every 10 sweeps 6.3e-4 / 0.7992 /
// 3.252; β = 0.01 adaptive 1.5e-4 / 0.7990 / 3.236 (median sweeps per step 3 instead of 1).
// Overlaps up to the slop s ≥ 0 [m] are left alone (as with β = 0) and only the excess is
// recovered: an overlapping pair separates at β(|g_m| − s)/h once |g_m| > s. Without the slop,
// the adaptive cadence (one sweep a quiet step) and β = 0.01 keep a resting pile jittering at
// E_k ≈ 6e-8 m g d̄ per grain (a 300-disk pile never settled below 1e-8 in 20 000 steps, nor did
// the 1000-disk depositions, all stopped at the 400 000-step cap): recovered pairs pass from
// overlap to gap and back within the solver's residual. With s = 1e-4 d̄ a settled pile has no
// pair to recover and settles as with β = 0, while a drift beyond s is pulled back.
inline double gap_term(double gap, double inv_h, double recovery, double slop) {
  if (gap > 0.0) return gap * inv_h;
  return recovery > 0.0 && gap < -slop ? recovery * (gap + slop) * inv_h : 0.0;
}

struct LocalProblem {
  double bn;    // u_n⁰ + max(0, g_m/h) [m/s]
  double ut0;   // u_t⁰ [m/s]
  double w_nn;  // W_nn [m/(kg)] per unit thickness
  double w_tt;  // W_tt
  double mu;
};

// The law as SPEC §2.3 writes it, for a local problem given by its velocities.
inline LocalSolution solve_local(const LocalProblem& p) {
  return project_coulomb(-p.bn / p.w_nn, -p.ut0 / p.w_tt, p.mu);
}

}  // namespace unjam
