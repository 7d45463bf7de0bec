#include "apgd.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "local_update.hpp"
#include "nlgs.hpp"

namespace unjam {
namespace {

constexpr int kPowerIterations = 12;  // estimate of λ_max(D^-½ W D^-½)
const int kCheckEvery = std::getenv("APGD_CHECK")
                            ? std::atoi(std::getenv("APGD_CHECK"))
                            : 4;  // iterations between two evaluations of the criterion at Z

class Solver {
 public:
  Solver(ContactProblem& p, const ApgdSettings& s, ApgdWorkspace& ws)
      : p_(p), s_(s), ws_(ws), n_(p.contacts.size()) {}

  ApgdStats run();

 private:
  void load();
  void product(const std::vector<double>& xn, const std::vector<double>& xt, bool affine);
  double largest_eigenvalue();
  bool verify(const std::vector<double>& xn, const std::vector<double>& xt);
  void finish(const std::vector<double>& xn, const std::vector<double>& xt);

  ContactProblem& p_;
  const ApgdSettings& s_;
  ApgdWorkspace& ws_;
  std::size_t n_;
  ApgdStats stats_;
  double ratio_ = 0.0, last_ratio_ = 1e300;
};

void Solver::load() {
  ws_.rows.resize(n_);
  ws_.laws.resize(n_);
  for (auto* v :
       {&ws_.rn, &ws_.rt, &ws_.zn, &ws_.zt, &ws_.un, &ws_.ut, &ws_.vn, &ws_.vt, &ws_.cn, &ws_.ct})
    v->resize(n_);
  const double inv_h = 1.0 / p_.h;
  for (std::size_t k = 0; k < n_; ++k) {
    const Contact& c = p_.contacts[k];
    ws_.rows[k] = {c.a, c.b, c.nx, c.ny, c.ra, c.rb, c.ca, c.cb};
    ws_.laws[k] = {c.inv_w_nn, c.inv_w_tt, c.w_nn(),
                   c.w_tt(),   c.mu,       gap_term(c.gap, inv_h, p_.overlap_recovery)};
    ws_.rn[k] = ws_.zn[k] = c.rn;
    ws_.rt[k] = ws_.zt[k] = c.rt;
  }
  ws_.bodies.resize(p_.bodies.size());
}

// (un, ut) = W x (affine: W x + q, the local velocities at the impulses x, gap term included),
// through the bodies: velocities M⁻¹ Hᵀ x (plus v_free), then the local velocities.
void Solver::product(const std::vector<double>& xn, const std::vector<double>& xt, bool affine) {
  for (std::size_t i = 0; i < p_.bodies.size(); ++i) {
    const BodyVelocity& v = p_.bodies[i];
    ws_.bodies[i] = affine ? v : BodyVelocity{0.0, 0.0, 0.0, v.inv_m};
  }
  BodyVelocity* b = ws_.bodies.data();
  for (std::size_t k = 0; k < n_; ++k) {
    const ApgdWorkspace::Row& r = ws_.rows[k];
    apply_impulse(r, xn[k], xt[k], b[r.a], b[r.b]);
  }
  for (std::size_t k = 0; k < n_; ++k) {
    const ApgdWorkspace::Row& r = ws_.rows[k];
    const LocalVelocity lv = local_velocity(r, b[r.a], b[r.b]);
    ws_.un[k] = affine ? lv.un + ws_.laws[k].gap : lv.un;
    ws_.ut[k] = lv.ut;
  }
  ++stats_.matvecs;
}

// Power iterations x ← D⁻¹ W x from x = 1: ‖D⁻¹ W x‖_D / ‖x‖_D tends to λ_max of
// D^-½ W D^-½ (the same matrix in the variables D^½ x) from below.
double Solver::largest_eigenvalue() {
  std::vector<double>& xn = ws_.vn;
  std::vector<double>& xt = ws_.vt;
  std::fill(xn.begin(), xn.end(), 1.0);
  std::fill(xt.begin(), xt.end(), 1.0);
  double norm2 = 0.0;
  for (const ApgdWorkspace::Law& l : ws_.laws) norm2 += l.w_nn + l.w_tt;
  double lambda = 1.0;
  for (int it = 0; it < kPowerIterations; ++it) {
    product(xn, xt, false);
    double next2 = 0.0;
    for (std::size_t k = 0; k < n_; ++k) {
      const ApgdWorkspace::Law& l = ws_.laws[k];
      xn[k] = ws_.un[k] * l.inv_w_nn;
      xt[k] = ws_.ut[k] * l.inv_w_tt;
      next2 += l.w_nn * xn[k] * xn[k] + l.w_tt * xt[k] * xt[k];
    }
    if (!(next2 > 0.0) || !(norm2 > 0.0)) return 1.0;
    lambda = std::sqrt(next2 / norm2);
    const double inv = 1.0 / std::sqrt(next2);
    for (std::size_t k = 0; k < n_; ++k) {
      xn[k] *= inv;
      xt[k] *= inv;
    }
    norm2 = 1.0;
  }
  return lambda;
}

// The criterion at the impulses x, exactly as convergence_norms evaluates it (same operations
// in the same order, so the same bits as finish).
bool Solver::verify(const std::vector<double>& xn, const std::vector<double>& xt) {
  product(xn, xt, true);
  NormSums sums;
  for (std::size_t k = 0; k < n_; ++k) {
    const ApgdWorkspace::Law& l = ws_.laws[k];
    const LocalSolution r =
        project_coulomb(xn[k] - ws_.un[k] * l.inv_w_nn, xt[k] - ws_.ut[k] * l.inv_w_tt, l.mu);
    sums.add(xn[k], xt[k], r.rn, r.rt, l.w_nn, l.w_tt);
  }
  return is_converged(sums.norms(s_.tol), s_.norm);
}

// R = x into the contacts, v = v_free + M⁻¹ Hᵀ R in problem order, the statuses of the local
// solutions and the reference norms.
void Solver::finish(const std::vector<double>& xn, const std::vector<double>& xt) {
  for (std::size_t k = 0; k < n_; ++k) {
    p_.contacts[k].rn = xn[k];
    p_.contacts[k].rt = xt[k];
  }
  for (const Contact& c : p_.contacts) apply_impulse(c, c.rn, c.rt, p_.bodies[c.a], p_.bodies[c.b]);
  const double inv_h = 1.0 / p_.h;
  for (Contact& c : p_.contacts) {
    const LocalVelocity u = local_velocity(c, p_.bodies[c.a], p_.bodies[c.b]);
    c.status = local_solution(c, u, gap_term(c.gap, inv_h, p_.overlap_recovery)).status;
  }
  stats_.norms = convergence_norms(p_, s_.tol);
  stats_.converged = is_converged(stats_.norms, s_.norm);
}

ApgdStats Solver::run() {
  load();
  const double step = 1.0 / largest_eigenvalue();
  const bool debug = std::getenv("APGD_DEBUG") != nullptr;
  if (debug) std::fprintf(stderr, "lambda %.4g\n", 1.0 / step);
  double theta = 1.0;
  std::vector<double>&rn = ws_.rn, &rt = ws_.rt, &zn = ws_.zn, &zt = ws_.zt;
  std::vector<double>&next_n = ws_.vn, &next_t = ws_.vt;
  for (; stats_.iterations < s_.max_iterations; ++stats_.iterations) {
    product(zn, zt, true);
    const bool check = stats_.iterations % kCheckEvery == 0;
    NormSums sums;
    double turn = 0.0;  // (Z − R_{k+1})ᵀ D (R_{k+1} − R_k)
    for (std::size_t k = 0; k < n_; ++k) {
      const ApgdWorkspace::Law& l = ws_.laws[k];
      const double dn = ws_.un[k] * l.inv_w_nn, dt = ws_.ut[k] * l.inv_w_tt;
      const LocalSolution r = project_coulomb(zn[k] - step * dn, zt[k] - step * dt, l.mu);
      if (check) {
        const LocalSolution one = project_coulomb(zn[k] - dn, zt[k] - dt, l.mu);
        sums.add(zn[k], zt[k], one.rn, one.rt, l.w_nn, l.w_tt);
      }
      turn += l.w_nn * (zn[k] - r.rn) * (r.rn - rn[k]) + l.w_tt * (zt[k] - r.rt) * (r.rt - rt[k]);
      next_n[k] = r.rn;
      next_t[k] = r.rt;
    }
    if (check) {
      const ConvergenceNorms norms = sums.norms(s_.tol);
      ratio_ = criterion_ratio(norms, s_.norm);
      if (debug)
        std::fprintf(stderr, "it %d ratio %.3g restarts %d\n", stats_.iterations,
                     criterion_ratio(norms, s_.norm), stats_.restarts);
      if (is_converged(norms, s_.norm)) {
        // Z may lie outside the cone (an extrapolation): its projection onto the cone.
        std::vector<double>&cn = ws_.cn, &ct = ws_.ct;
        for (std::size_t k = 0; k < n_; ++k) {
          cn[k] = std::max(zn[k], 0.0);
          ct[k] = std::clamp(zt[k], -ws_.laws[k].mu * cn[k], ws_.laws[k].mu * cn[k]);
        }
        if (verify(cn, ct)) {
          finish(cn, ct);
          return stats_;
        }
      }
    }
    bool rising = false;
    if (check) {
      rising = last_ratio_ < ratio_;
      last_ratio_ = ratio_;
    }
    if (turn > 0.0 || rising) {  // restart: θ = 1, Z = R_{k+1}
      theta = 1.0;
      ++stats_.restarts;
      std::copy(next_n.begin(), next_n.end(), zn.begin());
      std::copy(next_t.begin(), next_t.end(), zt.begin());
    } else {
      const double theta_next = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * theta * theta));
      const double beta = (theta - 1.0) / theta_next;
      theta = theta_next;
      for (std::size_t k = 0; k < n_; ++k) {
        zn[k] = next_n[k] + beta * (next_n[k] - rn[k]);
        zt[k] = next_t[k] + beta * (next_t[k] - rt[k]);
      }
    }
    std::swap(rn, next_n);
    std::swap(rt, next_t);
  }
  finish(rn, rt);
  return stats_;
}

}  // namespace

ApgdStats solve_apgd(ContactProblem& p, const ApgdSettings& s, ApgdWorkspace& ws) {
  if (p.contacts.empty()) {
    ApgdStats stats;
    stats.converged = true;
    return stats;
  }
  return Solver(p, s, ws).run();
}

}  // namespace unjam
