#include "nlgs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "local_law.hpp"
#include "rng.hpp"

namespace unjam {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct LocalVelocity {
  double un, ut;
};

inline LocalVelocity local_velocity(const Contact& c, const BodyVelocity& A, const BodyVelocity& B) {
  const double dvx = B.vx - A.vx, dvy = B.vy - A.vy;
  return {dvx * c.nx + dvy * c.ny, dvy * c.nx - dvx * c.ny - c.ra * A.w - c.rb * B.w};
}

// Trial impulses R* = R − W⁻¹ (u + gap term): the impulses that zero the local velocity.
inline LocalSolution local_solution(const Contact& c, LocalVelocity u, double inv_h) {
  const double rn_trial = c.rn - (u.un + std::max(0.0, c.gap * inv_h)) * c.inv_w_nn;
  const double rt_trial = c.rt - u.ut * c.inv_w_tt;
  return project_coulomb(rn_trial, rt_trial, c.mu);
}

// Adds the impulse change (drn, drt) of contact c to the velocities of its two bodies.
inline void apply_impulse(const Contact& c, double drn, double drt, BodyVelocity& A,
                          BodyVelocity& B) {
  const double px = drn * c.nx - drt * c.ny, py = drn * c.ny + drt * c.nx;
  B.vx += B.inv_m * px;
  B.vy += B.inv_m * py;
  B.w -= c.cb * drt;
  A.vx -= A.inv_m * px;
  A.vy -= A.inv_m * py;
  A.w -= c.ca * drt;
}

inline void update_contact(Contact& c, BodyVelocity* bodies, double inv_h, double omega) {
  BodyVelocity& A = bodies[c.a];
  BodyVelocity& B = bodies[c.b];
  const LocalSolution s = local_solution(c, local_velocity(c, A, B), inv_h);
  const double rn = omega * s.rn + (1.0 - omega) * c.rn;
  const double rt = omega * s.rt + (1.0 - omega) * c.rt;
  apply_impulse(c, rn - c.rn, rt - c.rt, A, B);
  c.rn = rn;
  c.rt = rt;
  c.status = s.status;
}

void sweep(ContactProblem& p, const std::vector<std::uint32_t>& order, double omega) {
  const double inv_h = 1.0 / p.h;
  BodyVelocity* bodies = p.bodies.data();
  Contact* contacts = p.contacts.data();
  if (order.empty()) {
    for (std::size_t k = 0; k < p.contacts.size(); ++k) update_contact(contacts[k], bodies, inv_h, omega);
  } else {
    for (std::uint32_t k : order) update_contact(contacts[k], bodies, inv_h, omega);
  }
}

std::vector<std::uint32_t> sweep_order(std::size_t n, const SolverSettings& s) {
  std::vector<std::uint32_t> order;
  if (!s.shuffle) return order;
  order.resize(n);
  std::iota(order.begin(), order.end(), 0u);
  Rng rng(s.shuffle_seed);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  return order;
}

void apply_warm_start(ContactProblem& p) {
  for (const Contact& c : p.contacts) apply_impulse(c, c.rn, c.rt, p.bodies[c.a], p.bodies[c.b]);
}

void count_statuses(const ContactProblem& p, SolveStats& stats) {
  for (const Contact& c : p.contacts) {
    stats.open += c.status == ContactStatus::open;
    stats.stick += c.status == ContactStatus::stick;
    stats.slide += c.status == ContactStatus::slide;
  }
}

}  // namespace

bool is_converged(const ConvergenceNorms& n, ConvergenceNorm criterion) {
  if (n.active == 0) return true;
  const bool quad = std::abs(n.mean_dvor) < 1.0 && n.quad_dv < 1.0 && n.quad_dvr < 1.0;
  switch (criterion) {
    case ConvergenceNorm::quad: return quad;
    case ConvergenceNorm::maxm: return n.maxm_dv < 1.0 && n.maxm_dvr < 1.0;
    case ConvergenceNorm::qm16: return quad && n.maxm_dv < 16.666 && n.maxm_dvr < 16.666;
  }
  return false;
}

// With R⁻ the current impulse, R⁺ the local solution, ΔU = W(R⁺ − R⁻) the change of local
// velocity an update would make and R̄ = (R⁻ + R⁺)/2, over the n contacts with R̄ ≠ 0:
//   QuadWR = √(Σ½(|WR⁻|²+|WR⁺|²)/n),  MeanWRR = Σ½(R⁻·WR⁻ + R⁺·WR⁺)/n,
//   QuadDV = √(Σ|ΔU|²/n)/QuadWR,  QuadDVR = √(Σ|ΔU|²|R̄|²/n)/MeanWRR,
//   MeanDVoR = ΣR̄·ΔU/(n MeanWRR),  MaxmDV = max|ΔU|/QuadWR,  MaxmDVR = max|ΔU||R̄|/MeanWRR,
// each divided by tol.
ConvergenceNorms convergence_norms(const ContactProblem& p, double tol) {
  const double inv_h = 1.0 / p.h;
  double s_wr2 = 0, s_wrr = 0, s_du2 = 0, s_du2r2 = 0, s_rdu = 0, max_du = 0, max_dur = 0;
  int n = 0;
  for (const Contact& c : p.contacts) {
    const LocalSolution s =
        local_solution(c, local_velocity(c, p.bodies[c.a], p.bodies[c.b]), inv_h);
    const double mrn = 0.5 * (c.rn + s.rn), mrt = 0.5 * (c.rt + s.rt);
    if (mrn == 0.0 && mrt == 0.0) continue;
    ++n;
    const double w_nn = c.w_nn(), w_tt = c.w_tt();
    const double dun = w_nn * (s.rn - c.rn), dut = w_tt * (s.rt - c.rt);
    const double du2 = dun * dun + dut * dut, r2 = mrn * mrn + mrt * mrt;
    const double wrn0 = w_nn * c.rn, wrt0 = w_tt * c.rt, wrn1 = w_nn * s.rn, wrt1 = w_tt * s.rt;
    s_wr2 += 0.5 * (wrn0 * wrn0 + wrt0 * wrt0 + wrn1 * wrn1 + wrt1 * wrt1);
    s_wrr += 0.5 * (c.rn * wrn0 + c.rt * wrt0 + s.rn * wrn1 + s.rt * wrt1);
    s_du2 += du2;
    s_du2r2 += du2 * r2;
    s_rdu += mrn * dun + mrt * dut;
    max_du = std::max(max_du, std::sqrt(du2));
    max_dur = std::max(max_dur, std::sqrt(du2 * r2));
  }
  ConvergenceNorms norms;
  norms.active = n;
  if (n == 0) return norms;
  const double quad_wr = std::sqrt(s_wr2 / n), mean_wrr = s_wrr / n;
  norms.quad_dv = std::sqrt(s_du2 / n) / (quad_wr * tol);
  norms.quad_dvr = std::sqrt(s_du2r2 / n) / (mean_wrr * tol);
  norms.mean_dvor = s_rdu / (s_wrr * tol);
  norms.maxm_dv = max_du / (quad_wr * tol);
  norms.maxm_dvr = max_dur / (mean_wrr * tol);
  return norms;
}

SolveStats solve_contacts(ContactProblem& p, const SolverSettings& s) {
  SolveStats stats;
  apply_warm_start(p);
  if (p.contacts.empty()) {
    stats.converged = true;
    return stats;
  }
  const std::vector<std::uint32_t> order = sweep_order(p.contacts.size(), s);
  while (stats.sweeps < s.max_sweeps) {
    const int batch = std::min(s.check_every, s.max_sweeps - stats.sweeps);
    const auto t0 = Clock::now();
    for (int k = 0; k < batch; ++k) sweep(p, order, s.relaxation);
    stats.sweeps += batch;
    const auto t1 = Clock::now();
    stats.norms = convergence_norms(p, s.tol);
    ++stats.checks;
    stats.sweep_seconds += std::chrono::duration<double>(t1 - t0).count();
    stats.check_seconds += seconds_since(t1);
    if ((stats.converged = is_converged(stats.norms, s.norm))) break;
  }
  count_statuses(p, stats);
  if (!stats.converged && s.strict)
    throw SolverNotConverged("NLGS did not converge in " + std::to_string(stats.sweeps) +
                             " sweeps (QuadDV " + std::to_string(stats.norms.quad_dv) + ")");
  return stats;
}

}  // namespace unjam
