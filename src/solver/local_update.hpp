// The pieces of one NLGS update in impulse form, for one contact: the reference that the
// convergence norms of nlgs.cpp (convergence_norms) and the tests use; the sweep runs the same
// operations on W contacts at a time (packet_kernel.hpp). C is any contact type with the fields
// of Contact: nx, ny, ra, rb, ca, cb, mu, inv_w_nn, inv_w_tt, rn, rt.
//
//   local velocity (SPEC §2.2)  u_n = (v_b − v_a)·n,  u_t = (v_b − v_a)·t − r_a ω_a − r_b ω_b
//   trial impulses              R_n* = R_n − (u_n + max(0, g_m/h)) / W_nn,
//                               R_t* = R_t − u_t / W_tt
//   local solution              project_coulomb(R_n*, R_t*, μ)   (local_law.hpp)
//   relaxation                  R ← ω R_local + (1 − ω) R
//   velocity update             v_b += (ΔR_n n + ΔR_t t)/m_b,  ω_b −= (r_b/I_b) ΔR_t,
//                               v_a −= (ΔR_n n + ΔR_t t)/m_a,  ω_a −= (r_a/I_a) ΔR_t
// The trial impulses are the impulses that zero the local velocity: with u = u⁰ + W R,
// R* = −W⁻¹(u⁰ + gap term) = R − W⁻¹(u + gap term), computed with precomputed 1/W.
#pragma once

#include "contact_problem.hpp"
#include "local_law.hpp"

namespace unjam {

struct LocalVelocity {
  double un, ut;
};

template <class C>
inline LocalVelocity local_velocity(const C& c, const BodyVelocity& A, const BodyVelocity& B) {
  const double dvx = B.vx - A.vx, dvy = B.vy - A.vy;
  return {dvx * c.nx + dvy * c.ny, dvy * c.nx - dvx * c.ny - c.ra * A.w - c.rb * B.w};
}

// gap_term = max(0, g_m/h) [m/s].
template <class C>
inline LocalSolution local_solution(const C& c, LocalVelocity u, double gap_term) {
  const double rn_trial = c.rn - (u.un + gap_term) * c.inv_w_nn;
  const double rt_trial = c.rt - u.ut * c.inv_w_tt;
  return project_coulomb(rn_trial, rt_trial, c.mu);
}

// Adds the impulse change (ΔR_n, ΔR_t) to the velocities of both bodies of c: the impulse acts on
// b as ΔR_n n + ΔR_t t = (px, py) and on a as its opposite, both with torque −r ΔR_t.
template <class C>
inline void apply_impulse(const C& c, double drn, double drt, BodyVelocity& A, BodyVelocity& B) {
  const double px = drn * c.nx - drt * c.ny, py = drn * c.ny + drt * c.nx;
  B.vx += B.inv_m * px;
  B.vy += B.inv_m * py;
  B.w -= c.cb * drt;
  A.vx -= A.inv_m * px;
  A.vy -= A.inv_m * py;
  A.w -= c.ca * drt;
}

}  // namespace unjam
