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

struct LocalSolution {
  double rn, rt;
  ContactStatus status;
};

// Exact solution from the trial impulses (R_n*, R_t*), friction coefficient μ ≥ 0:
//   open  if R_n* ≤ 0:        R = 0;
//   stick if |R_t*| ≤ μR_n*:  R = R*;
//   slide otherwise:          R = (R_n*, μR_n* sign R_t*).
// Written with selects rather than early returns: in a moving pile the branch of neighbouring
// contacts is unpredictable, and a mispredicted branch in the sweep costs more than evaluating
// both sides. The values are the same as the enumeration's for every input (NaN included).
inline LocalSolution project_coulomb(double rn_trial, double rt_trial, double mu) {
  const bool open = rn_trial <= 0.0;
  const double limit = mu * rn_trial;
  const bool stick = std::abs(rt_trial) <= limit;
  const double rt = stick ? rt_trial : std::copysign(limit, rt_trial);
  const ContactStatus status = open    ? ContactStatus::open
                               : stick ? ContactStatus::stick
                                       : ContactStatus::slide;
  return {open ? 0.0 : rn_trial, open ? 0.0 : rt, status};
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
