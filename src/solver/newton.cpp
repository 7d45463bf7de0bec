#include "newton.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "local_update.hpp"
#include "nlgs.hpp"

namespace unjam {
namespace {

// The impulses of all contacts: R_n and R_t of contact k at 2k and 2k + 1.
using Vector = std::vector<double>;

double dot(const Vector& a, const Vector& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// y += a x
void axpy(double a, const Vector& x, Vector& y) {
  for (std::size_t i = 0; i < x.size(); ++i) y[i] += a * x[i];
}

// A contact's impulses, as local_solution reads them.
struct Trial {
  double rn, rt, inv_w_nn, inv_w_tt, mu;
};

// The slope of Π at a contact's trial impulses: dR⁺_n = n dR_n*, dR⁺_t = tn dR_n* + tt dR_t*.
struct Slope {
  double n = 0, tn = 0, tt = 0;
};

Slope slope_of(const LocalSolution& s, double mu) {
  switch (s.status) {
    case ContactStatus::open:
      return {0.0, 0.0, 0.0};
    case ContactStatus::stick:
      return {1.0, 0.0, 1.0};
    case ContactStatus::slide:
      break;
  }
  return {1.0, std::copysign(mu, s.rt), 0.0};
}

// A point of the iteration: impulses, the velocities v_free + M⁻¹ H R, and the check on them.
struct Iterate {
  Vector r;
  std::vector<BodyVelocity> v;
  std::vector<Slope> slopes;  // of Π at R* (the check's)
  ConvergenceNorms norms;
  double ratio = std::numeric_limits<double>::infinity();
};

// The operators of the method on one problem (see newton.hpp), each one pass over the contacts
// counted in `passes` (a product by W, a sweep or a velocity update with a check).
class NewtonSystem {
 public:
  NewtonSystem(const ContactProblem& p, const std::vector<BodyVelocity>& free,
               const NewtonSettings& s)
      : p_(p), free_(free), s_(s), status_(p.contacts.size()) {
    const double inv_h = 1.0 / p.h;
    for (const Contact& c : p.contacts) {
      gap_.push_back(gap_term(c.gap, inv_h, p.overlap_recovery, p.overlap_slop));
      w_nn_.push_back(c.w_nn());
      w_tt_.push_back(c.w_tt());
    }
  }

  // The velocities of it.r, then its check: F(R) into f, the slopes of Π at R*, the norms.
  void evaluate(Iterate& it, Vector& f) {
    it.v = free_;
    for (std::size_t k = 0; k < p_.contacts.size(); ++k) {
      const Contact& c = p_.contacts[k];
      apply_impulse(c, it.r[2 * k], it.r[2 * k + 1], it.v[c.a], it.v[c.b]);
    }
    check(it, f);
  }

  // The check of it (velocities given): F(R) into f, the slopes, the norms (NormSums, problem
  // order, as the NLGS's check pass).
  void check(Iterate& it, Vector& f) {
    NormSums sums;
    f.resize(it.r.size());
    it.slopes.resize(p_.contacts.size());
    for (std::size_t k = 0; k < p_.contacts.size(); ++k) {
      const Contact& c = p_.contacts[k];
      const double rn = it.r[2 * k], rt = it.r[2 * k + 1];
      const LocalSolution s = local_solution(Trial{rn, rt, c.inv_w_nn, c.inv_w_tt, c.mu},
                                             local_velocity(c, it.v[c.a], it.v[c.b]), gap_[k]);
      f[2 * k] = rn - s.rn;
      f[2 * k + 1] = rt - s.rt;
      it.slopes[k] = slope_of(s, c.mu);
      sums.add(rn, rt, s.rn, s.rt, w_nn_[k], w_tt_[k]);
    }
    it.norms = sums.norms(s_.tol);
    it.ratio = criterion_ratio(it.norms, s_.norm);
    ++passes;
  }

  // y = D J x = D (x − P (x − D⁻¹ W x)), W x the local velocities of the body velocities M⁻¹ Hᵀ x,
  // P the slopes of the last check.
  void apply(const Iterate& it, const Vector& x, Vector& y, double shift) {
    reset_scratch();
    for (std::size_t k = 0; k < p_.contacts.size(); ++k) {
      const Contact& c = p_.contacts[k];
      apply_impulse(c, x[2 * k], x[2 * k + 1], dv_[c.a], dv_[c.b]);
    }
    y.resize(x.size());
    for (std::size_t k = 0; k < p_.contacts.size(); ++k) {
      const Contact& c = p_.contacts[k];
      const LocalVelocity u = local_velocity(c, dv_[c.a], dv_[c.b]);
      const double xn = x[2 * k], xt = x[2 * k + 1];
      const double zn = xn - u.un * c.inv_w_nn, zt = xt - u.ut * c.inv_w_tt;
      const Slope& s = it.slopes[k];
      y[2 * k] = scale_[k] * w_nn_[k] * ((1.0 + shift) * xn - s.n * zn);
      y[2 * k + 1] = scale_[k] * w_tt_[k] * ((1.0 + shift) * xt - (s.tn * zn + s.tt * zt));
    }
    ++passes;
  }

  // z ≈ (D J)⁻¹ y, the preconditioner: `sweeps` Gauss–Seidel sweeps (backward, forward in turn)
  // from z = 0 on the linear system J z = D⁻¹ y. At contact k, with o_k the local velocity of
  // the other contacts' z and W_kk = D_k, row k of J reads z_k + P_k D_k⁻¹ o_k = D_k⁻¹ y_k: the
  // update is z_k = D_k⁻¹ y_k + P_k z_k*, z_k* = z_k − D_k⁻¹ u_k the trial of the NLGS's update
  // (u_k the local velocity of all of z): the NLGS sweep on the linearised law.
  void precondition(const Iterate& it, const Vector& y, Vector& z, int sweeps, double shift) {
    z.assign(y.size(), 0.0);
    reset_scratch();
    const std::size_t n = p_.contacts.size();
    for (int sweep = 0; sweep < sweeps; ++sweep) {
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = sweep % 2 == 0 ? n - 1 - i : i;
        const Contact& c = p_.contacts[k];
        const LocalVelocity u = local_velocity(c, dv_[c.a], dv_[c.b]);
        const double tn = z[2 * k] - u.un * c.inv_w_nn, tt = z[2 * k + 1] - u.ut * c.inv_w_tt;
        const Slope& s = it.slopes[k];
        const double yn = y[2 * k] / scale_[k], yt = y[2 * k + 1] / scale_[k];
        const double zn = (yn * c.inv_w_nn + s.n * tn) / (1.0 + shift);
        const double zt = (yt * c.inv_w_tt + s.tn * tn + s.tt * tt) / (1.0 + shift);
        apply_impulse(c, zn - z[2 * k], zt - z[2 * k + 1], dv_[c.a], dv_[c.b]);
        z[2 * k] = zn;
        z[2 * k + 1] = zt;
      }
      ++passes;
    }
  }

  // −S D f, the right-hand side of the Newton step.
  Vector scaled_residual(const Vector& f) const {
    Vector b(f.size());
    for (std::size_t k = 0; k < w_nn_.size(); ++k) {
      b[2 * k] = -scale_[k] * w_nn_[k] * f[2 * k];
      b[2 * k + 1] = -scale_[k] * w_tt_[k] * f[2 * k + 1];
    }
    return b;
  }

  // The row weights S of the merit |S D F|², frozen for a Newton step: the criterion's quad norms
  // weigh |ΔU_k|² by 1/QuadWR² (QuadDV) and by |R̄_k|²/MeanWRR² (QuadDVR); with R for R̄,
  // |S D F|² ≈ n tol² (QuadDV² + QuadDVR²).
  void set_weights(const Iterate& it) {
    double wr2 = 0, wrr = 0;
    int n = 0;
    for (std::size_t k = 0; k < w_nn_.size(); ++k) {
      const double rn = it.r[2 * k], rt = it.r[2 * k + 1];
      if (rn == 0.0 && rt == 0.0) continue;
      ++n;
      wr2 += w_nn_[k] * w_nn_[k] * rn * rn + w_tt_[k] * w_tt_[k] * rt * rt;
      wrr += w_nn_[k] * rn * rn + w_tt_[k] * rt * rt;
    }
    scale_.assign(w_nn_.size(), 1.0);
    if (n == 0 || !(wr2 > 0.0) || !(wrr > 0.0)) return;
    wr2 /= n;
    wrr /= n;
    for (std::size_t k = 0; k < w_nn_.size(); ++k) {
      const double r2 = it.r[2 * k] * it.r[2 * k] + it.r[2 * k + 1] * it.r[2 * k + 1];
      scale_[k] = std::sqrt(1.0 / wr2 + r2 / (wrr * wrr));
    }
  }

  // One backward NLGS sweep on it, relaxed by ω (1: the exact law at every contact), statuses
  // recorded.
  void sweep(Iterate& it, double omega) {
    for (std::size_t k = p_.contacts.size(); k-- > 0;) {
      const Contact& c = p_.contacts[k];
      BodyVelocity &a = it.v[c.a], &b = it.v[c.b];
      const double rn = it.r[2 * k], rt = it.r[2 * k + 1];
      const LocalSolution s = local_solution(Trial{rn, rt, c.inv_w_nn, c.inv_w_tt, c.mu},
                                             local_velocity(c, a, b), gap_[k]);
      const double drn = omega * (s.rn - rn), drt = omega * (s.rt - rt);
      apply_impulse(c, drn, drt, a, b);
      it.r[2 * k] = rn + drn;
      it.r[2 * k + 1] = rt + drt;
      status_[k] = s.status;
    }
    ++passes;
  }

  // One backward sweep of block Gauss–Seidel on the convex problem with the normal velocities
  // shifted by s_k (De Saxcé): each contact's impulse the D-metric projection onto the cone
  // |R_t| ≤ μ R_n of its trial impulse.
  void cone_sweep(Iterate& it, const Vector& shifts) {
    for (std::size_t k = p_.contacts.size(); k-- > 0;) {
      const Contact& c = p_.contacts[k];
      BodyVelocity &a = it.v[c.a], &b = it.v[c.b];
      const double rn = it.r[2 * k], rt = it.r[2 * k + 1];
      const LocalVelocity u = local_velocity(c, a, b);
      const double tn = rn - (u.un + gap_[k] + shifts[k]) * c.inv_w_nn;
      const double tt = rt - u.ut * c.inv_w_tt;
      double n = tn, t = tt;
      if (!(std::abs(tt) <= c.mu * tn)) {
        const double along = w_nn_[k] * tn + c.mu * w_tt_[k] * std::abs(tt);
        if (along <= 0.0) {
          n = t = 0.0;
        } else {
          n = along / (w_nn_[k] + c.mu * c.mu * w_tt_[k]);
          t = std::copysign(c.mu * n, tt);
        }
      }
      apply_impulse(c, n - rn, t - rt, a, b);
      it.r[2 * k] = n;
      it.r[2 * k + 1] = t;
    }
    ++passes;
  }

  // s_k = μ |u_t| of the current velocities.
  void saxce_shifts(const Iterate& it, Vector& shifts) const {
    shifts.resize(p_.contacts.size());
    for (std::size_t k = 0; k < p_.contacts.size(); ++k) {
      const Contact& c = p_.contacts[k];
      shifts[k] = c.mu * std::abs(local_velocity(c, it.v[c.a], it.v[c.b]).ut);
    }
  }

  const std::vector<ContactStatus>& statuses() const { return status_; }
  double scale(std::size_t k) const { return scale_[k]; }

  // dv_ = 0 with the bodies' 1/m: the velocities of impulses alone.
  void reset_scratch() {
    dv_.resize(free_.size());
    for (std::size_t b = 0; b < free_.size(); ++b) dv_[b] = BodyVelocity{0, 0, 0, free_[b].inv_m};
  }

  int passes = 0;

 private:
  const ContactProblem& p_;
  const std::vector<BodyVelocity>& free_;
  const NewtonSettings& s_;
  Vector gap_, w_nn_, w_tt_;
  Vector scale_;  // S
  std::vector<ContactStatus> status_;  // of the last sweep
  std::vector<BodyVelocity> dv_;       // scratch of apply
};

// GMRES from d = 0 on D J d = b (no restart): at most `krylov` products, until
// |b − D J d| ≤ forcing |b|. Modified Gram–Schmidt, Givens rotations.
Vector gmres(NewtonSystem& sys, const Iterate& it, const Vector& b, int krylov, double forcing, int sweeps,
             double shift) {
  Vector d(b.size(), 0.0);
  const double beta = std::sqrt(dot(b, b));
  if (!(beta > 0.0)) return d;
  std::vector<Vector> basis(1, b);
  for (double& x : basis[0]) x /= beta;
  std::vector<Vector> h;  // columns of the Hessenberg matrix, rotated: upper triangular
  std::vector<Vector> z;  // the preconditioned basis
  Vector cs, sn, g(1, beta);
  Vector w;
  for (int j = 0; j < krylov; ++j) {
    z.emplace_back();
    sys.precondition(it, basis[j], z[j], sweeps, shift);
    sys.apply(it, z[j], w, shift);
    Vector col(j + 2, 0.0);
    for (int i = 0; i <= j; ++i) {
      col[i] = dot(w, basis[i]);
      axpy(-col[i], basis[i], w);
    }
    col[j + 1] = std::sqrt(dot(w, w));
    for (int i = 0; i < j; ++i) {  // the earlier rotations
      const double t = cs[i] * col[i] + sn[i] * col[i + 1];
      col[i + 1] = -sn[i] * col[i] + cs[i] * col[i + 1];
      col[i] = t;
    }
    const double r = std::hypot(col[j], col[j + 1]);
    cs.push_back(r > 0.0 ? col[j] / r : 1.0);
    sn.push_back(r > 0.0 ? col[j + 1] / r : 0.0);
    const double next = col[j + 1];
    col[j] = r;
    col[j + 1] = 0.0;
    g.push_back(-sn[j] * g[j]);
    g[j] *= cs[j];
    h.push_back(std::move(col));
    if (std::abs(g[j + 1]) <= forcing * beta || !(next > 0.0)) break;
    basis.push_back(w);
    for (double& x : basis.back()) x /= next;
  }
  // Back substitution; a vanishing pivot (a singular J on the Krylov space) drops its direction.
  const int m = static_cast<int>(h.size());
  Vector y(m, 0.0);
  for (int i = m - 1; i >= 0; --i) {
    double t = g[i];
    for (int k = i + 1; k < m; ++k) t -= h[k][i] * y[k];
    y[i] = std::abs(h[i][i]) > 1e-14 * h[0][0] ? t / h[i][i] : 0.0;
  }
  for (int i = 0; i < m; ++i) axpy(y[i], z[i], d);
  if (std::getenv("NT")) std::fprintf(stderr, "  gmres %d its rel %.3g\n", m, std::abs(g[m]) / beta);
  return d;
}

double merit(const Vector& b) { return dot(b, b); }  // |D F|² of b = −D F

// The Newton step from it along d with backtracking (α = 1, ½, … ≥ 1/256) until |D F|² falls by
// the Armijo factor; false if no step does.
bool line_search(NewtonSystem& sys, Iterate& it, Vector& f, const Vector& d, double& accepted) {
  const double phi = merit(sys.scaled_residual(f));
  Iterate trial;
  Vector ft;
  for (double alpha = 1.0; alpha >= 1.0 / 256; alpha *= 0.5) {
    trial.r = it.r;
    axpy(alpha, d, trial.r);
    sys.evaluate(trial, ft);
    if (std::getenv("NT")) std::fprintf(stderr, "  alpha %g merit %.3g -> %.3g ratio %.3g\n", alpha, phi, merit(sys.scaled_residual(ft)), trial.ratio);
    if (merit(sys.scaled_residual(ft)) <= (1.0 - 1e-4 * alpha) * phi) {
      it = std::move(trial);
      f = std::move(ft);
      accepted = alpha;
      return true;
    }
  }
  return false;
}

}  // namespace

NewtonStats solve_fixed_point(ContactProblem& p, const std::vector<BodyVelocity>& free,
                         const NewtonSettings& s) {
  NewtonSystem sys(p, free, s);
  Iterate it;
  for (const Contact& c : p.contacts) {
    it.r.push_back(c.rn);
    it.r.push_back(c.rt);
  }
  Vector f, shifts;
  sys.evaluate(it, f);
  NewtonStats stats;
  stats.converged = is_converged(it.norms, s.norm);
  const int every = std::getenv("FP_EVERY") ? std::atoi(std::getenv("FP_EVERY")) : 1;
  int sweeps = 0;
  while (!stats.converged && sys.passes < s.max_products) {
    if (sweeps % every == 0) sys.saxce_shifts(it, shifts);
    sys.cone_sweep(it, shifts);
    ++sweeps;
    if (sweeps % 10 == 0) {
      sys.evaluate(it, f);
      stats.converged = is_converged(it.norms, s.norm);
      if (std::getenv("NT") && sweeps % 200 == 0) std::fprintf(stderr, "fp %d ratio %.3g\n", sweeps, it.ratio);
    }
  }
  stats.iterations = sweeps;
  stats.products = sys.passes;
  stats.norms = it.norms;
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    Contact& c = p.contacts[k];
    c.rn = it.r[2 * k];
    c.rt = it.r[2 * k + 1];
    c.status = c.rn > 0 ? (std::abs(c.rt) < c.mu * c.rn ? ContactStatus::stick : ContactStatus::slide) : ContactStatus::open;
  }
  sys.evaluate(it, f);
  p.bodies = it.v;
  stats.norms = it.norms;
  stats.converged = is_converged(it.norms, s.norm);
  return stats;
}

NewtonStats solve_averaged(ContactProblem& p, const std::vector<BodyVelocity>& free,
                         const NewtonSettings& s) {
  NewtonSystem sys(p, free, s);
  Iterate it;
  for (const Contact& c : p.contacts) {
    it.r.push_back(c.rn);
    it.r.push_back(c.rt);
  }
  Vector f;
  sys.evaluate(it, f);
  NewtonStats stats;
  stats.converged = is_converged(it.norms, s.norm);
  const int window = std::getenv("AV_WINDOW") ? std::atoi(std::getenv("AV_WINDOW")) : 50;
  const double omega = std::getenv("AV_OMEGA") ? std::atof(std::getenv("AV_OMEGA")) : 1.0;
  const bool saxce = std::getenv("AV_SAXCE") != nullptr;
  Vector sum(it.r.size(), 0.0), shifts;
  Iterate avg;
  int sweeps = 0;
  while (!stats.converged && sys.passes < s.max_products) {
    if (saxce) { sys.saxce_shifts(it, shifts); sys.cone_sweep(it, shifts); } else sys.sweep(it, omega);
    ++sweeps;
    axpy(1.0, it.r, sum);
    if (sweeps % 10 == 0) {
      sys.evaluate(it, f);
      stats.converged = is_converged(it.norms, s.norm);
      if (std::getenv("FLIPS")) {
        static std::vector<int> last, flips; static std::vector<double> share;
        const auto& st = sys.statuses();
        if (last.size() != st.size()) { last.assign(st.size(), -1); flips.assign(st.size(), 0); share.assign(st.size(), 0); }
        for (std::size_t k = 0; k < st.size(); ++k) { int x = static_cast<int>(st[k]); if (last[k] >= 0 && x != last[k]) ++flips[k]; last[k] = x;
          double du = std::hypot(f[2*k] / p.contacts[k].inv_w_nn, f[2*k+1] / p.contacts[k].inv_w_tt); share[k] += du * std::hypot(it.r[2*k], it.r[2*k+1]); }
        if (sweeps % 2000 == 0) {
          int f1=0,f10=0,f50=0, wall=0; for (std::size_t k=0;k<st.size();++k){ f1+=flips[k]>=1; f10+=flips[k]>=10; f50+=flips[k]>=50; if (flips[k]>=10 && p.contacts[k].a >= (int)p.bodies.size()-3) ++wall;}
          std::vector<double> sh(share); std::sort(sh.rbegin(), sh.rend()); double tot=0; for(double x:sh) tot+=x; double top10=0, top100=0; for (int i=0;i<100&&i<(int)sh.size();++i){ if(i<10) top10+=sh[i]; top100+=sh[i]; }
          std::fprintf(stderr, "sweeps %d: contacts flipping >=1 %d >=10 %d >=50 %d (wall %d); residual share top10 %.2f top100 %.2f of %zu\n", sweeps, f1, f10, f50, wall, top10/tot, top100/tot, sh.size());
          std::vector<std::size_t> idx(st.size()); for (std::size_t k=0;k<idx.size();++k) idx[k]=k; std::sort(idx.begin(), idx.end(), [&](auto a, auto b){return share[a]>share[b];});
          for (int i=0;i<8;++i){ auto k=idx[i]; const Contact& c=p.contacts[k]; std::fprintf(stderr, "   k %zu a %d b %d status %d flips %d rn %.3g rt %.3g mu*rn %.3g share %.3f\n", k, c.a, c.b, (int)st[k], flips[k], it.r[2*k], it.r[2*k+1], c.mu*it.r[2*k], share[k]/tot); }
        }
      }
      if (stats.converged) break;
    }
    if (sweeps % window == 0) {
      avg.r = sum;
      for (double& x : avg.r) x /= window;
      std::fill(sum.begin(), sum.end(), 0.0);
      sys.evaluate(avg, f);
      if (std::getenv("NT")) std::fprintf(stderr, "avg %d ratio %.3g (iterate %.3g)\n", sweeps, avg.ratio, it.ratio);
      it = avg;
      stats.converged = is_converged(it.norms, s.norm);
    }
  }
  stats.iterations = sweeps;
  stats.products = sys.passes;
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    Contact& c = p.contacts[k];
    c.rn = it.r[2 * k];
    c.rt = it.r[2 * k + 1];
    c.status = c.rn > 0 ? (std::abs(c.rt) < c.mu * c.rn ? ContactStatus::stick : ContactStatus::slide) : ContactStatus::open;
  }
  sys.evaluate(it, f);
  p.bodies = it.v;
  stats.norms = it.norms;
  stats.converged = is_converged(it.norms, s.norm);
  return stats;
}

// Solves the m × m system (A + reg I) x = b (Gaussian elimination; A symmetric positive).
Vector small_solve(std::vector<Vector> a, Vector b) {
  const std::size_t m = b.size();
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      const double l = a[j][i] / a[i][i];
      for (std::size_t k = i; k < m; ++k) a[j][k] -= l * a[i][k];
      b[j] -= l * b[i];
    }
  }
  Vector x(m, 0.0);
  for (std::size_t i = m; i-- > 0;) {
    double t = b[i];
    for (std::size_t k = i + 1; k < m; ++k) t -= a[i][k] * x[k];
    x[i] = t / a[i][i];
  }
  return x;
}

NewtonStats solve_anderson(ContactProblem& p, const std::vector<BodyVelocity>& free,
                         const NewtonSettings& s) {
  NewtonSystem sys(p, free, s);
  Iterate x;
  for (const Contact& c : p.contacts) {
    x.r.push_back(c.rn);
    x.r.push_back(c.rt);
  }
  Vector f;
  sys.evaluate(x, f);
  NewtonStats stats;
  stats.converged = is_converged(x.norms, s.norm);
  const int depth = std::getenv("AA_M") ? std::atoi(std::getenv("AA_M")) : 10;
  const double beta = std::getenv("AA_BETA") ? std::atof(std::getenv("AA_BETA")) : 1.0;
  const double rise = std::getenv("AA_RISE") ? std::atof(std::getenv("AA_RISE")) : 1e300;
  const std::size_t n = x.r.size();
  Vector wscale(n);
  for (std::size_t k = 0; k < p.contacts.size(); ++k) { wscale[2*k] = p.contacts[k].w_nn(); wscale[2*k+1] = p.contacts[k].w_tt(); }
  if (std::getenv("AA_W")) {
    sys.set_weights(x);
    for (std::size_t k = 0; k < p.contacts.size(); ++k) { wscale[2*k] *= sys.scale(k); wscale[2*k+1] *= sys.scale(k); }
  }
  std::vector<Vector> gram;  // dg_i · dg_j
  std::vector<Vector> dx, dg;  // differences of x and of the scaled residual D (G(x) − x)
  Vector g_prev, x_prev;
  Iterate gx, best = x;
  double last_ratio = 1e300;
  while (!stats.converged && sys.passes < s.max_products) {
    ++stats.iterations;
    gx = x;
    if (std::getenv("AA_SAXCE")) { Vector sh; sys.saxce_shifts(gx, sh); sys.cone_sweep(gx, sh); } else
    sys.sweep(gx, std::getenv("AA_OMEGA") ? std::atof(std::getenv("AA_OMEGA")) : 1.0);
    sys.evaluate(gx, f);  // exact velocities, and the check of the sweep's output
    if (gx.ratio < best.ratio) best = gx;
    if (is_converged(gx.norms, s.norm)) { stats.converged = true; break; }
    if (std::getenv("NT") && stats.iterations % 50 == 0) std::fprintf(stderr, "aa %d ratio %.3g\n", stats.iterations, gx.ratio);
    Vector g(n);
    for (std::size_t i = 0; i < n; ++i) g[i] = wscale[i] * (gx.r[i] - x.r[i]);
    if (gx.ratio > rise * last_ratio) { dx.clear(); dg.clear(); gram.clear(); g_prev.clear(); }
    last_ratio = gx.ratio;
    if (!g_prev.empty()) {
      Vector a(n), b(n);
      for (std::size_t i = 0; i < n; ++i) { a[i] = x.r[i] - x_prev[i]; b[i] = g[i] - g_prev[i]; }
      dx.push_back(std::move(a));
      dg.push_back(std::move(b));
      if (static_cast<int>(dx.size()) > depth) { dx.erase(dx.begin()); dg.erase(dg.begin()); gram.erase(gram.begin()); for (auto& row : gram) row.erase(row.begin()); }
      Vector row(dg.size());
      for (std::size_t j = 0; j < dg.size(); ++j) row[j] = dot(dg.back(), dg[j]);
      for (std::size_t j = 0; j + 1 < dg.size(); ++j) gram[j].push_back(row[j]);
      gram.push_back(row);
    }
    x_prev = x.r;
    g_prev = g;
    Vector next(n);
    for (std::size_t i = 0; i < n; ++i) next[i] = x.r[i] + beta * g[i] / wscale[i];
    if (!dx.empty()) {
      const std::size_t m = dx.size();
      std::vector<Vector> a(m, Vector(m));
      Vector rhs(m);
      double trace = 0;
      for (std::size_t i = 0; i < m; ++i) {
        for (std::size_t j = 0; j < m; ++j) a[i][j] = gram[i][j];
        rhs[i] = dot(dg[i], g);
        trace += a[i][i];
      }
      for (std::size_t i = 0; i < m; ++i) a[i][i] += 1e-10 * trace / m;
      const Vector gamma = small_solve(a, rhs);
      for (std::size_t j = 0; j < m; ++j)
        for (std::size_t i = 0; i < n; ++i) next[i] -= gamma[j] * (dx[j][i] + beta * dg[j][i] / wscale[i]);
    }
    x.r = next;
    sys.evaluate(x, f);
  }
  stats.products = sys.passes;
  Iterate& out = stats.converged ? gx : best;
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    Contact& c = p.contacts[k];
    c.rn = out.r[2 * k];
    c.rt = out.r[2 * k + 1];
    c.status = c.rn > 0 ? (std::abs(c.rt) < c.mu * c.rn ? ContactStatus::stick : ContactStatus::slide) : ContactStatus::open;
  }
  p.bodies = out.v;
  stats.norms = out.norms;
  stats.converged = is_converged(out.norms, s.norm);
  return stats;
}

NewtonStats solve_newton(ContactProblem& p, const std::vector<BodyVelocity>& free,
                         const NewtonSettings& s) {
  if (std::getenv("AA")) return solve_anderson(p, free, s);
  if (std::getenv("AV")) return solve_averaged(p, free, s);
  if (std::getenv("FP")) return solve_fixed_point(p, free, s);
  NewtonSystem sys(p, free, s);
  Iterate it;
  for (const Contact& c : p.contacts) {
    it.r.push_back(c.rn);
    it.r.push_back(c.rt);
  }
  Vector f;
  sys.evaluate(it, f);
  NewtonStats stats;
  Iterate best = it;  // the starting impulses, returned unchanged if nothing does better
  bool best_is_start = true;
  std::vector<ContactStatus> best_status;
  stats.converged = is_converged(it.norms, s.norm);
  double shift = s.shift;
  while (!stats.converged && sys.passes < s.max_products) {
    ++stats.iterations;
    sys.set_weights(it);
    const Vector d = gmres(sys, it, sys.scaled_residual(f), s.krylov, s.forcing, s.sweeps, shift);
    double alpha = 0;
    if (!line_search(sys, it, f, d, alpha)) {  // no descent: a shorter, steeper step
      shift *= 10;
      if (shift > s.max_shift) {  // a kink where no step descends: sweeps move off it
        for (int k = 0; k < s.stall_sweeps; ++k) sys.sweep(it, s.stall_relaxation);
        sys.evaluate(it, f);
        shift = s.shift;
      }
      continue;
    }
    if (alpha == 1.0) shift /= 3;
    if (std::getenv("NT")) std::fprintf(stderr, "shift %g\n", shift);
    Iterate candidate = it;  // handed back through one sweep: in the cone
    sys.sweep(candidate, 1.0);
    Vector fc;
    sys.evaluate(candidate, fc);  // v_free + M⁻¹ H R exactly, not as the sweep left it
    if (candidate.ratio < best.ratio) {
      best = candidate;
      best_is_start = false;
      best_status = sys.statuses();
      stats.converged = is_converged(best.norms, s.norm);
    }
    if (std::getenv("NT")) { int o=0,st=0,sl=0; for (auto x: sys.statuses()) { o+= x==ContactStatus::open; st += x==ContactStatus::stick; sl+= x==ContactStatus::slide;} std::fprintf(stderr, "   cand qdv %.3g qdvr %.3g mdv %.3g mdvr %.3g mean %.3g active %d\n", candidate.norms.quad_dv, candidate.norms.quad_dvr, candidate.norms.maxm_dv/16.666, candidate.norms.maxm_dvr/16.666, candidate.norms.mean_dvor, candidate.norms.active); std::fprintf(stderr, "it %d ratio %.3g cand %.3g best %.3g passes %d  open %d stick %d slide %d\n", stats.iterations, it.ratio, candidate.ratio, best.ratio, sys.passes, o, st, sl); }
  }
  stats.products = sys.passes;
  stats.norms = best.norms;
  if (best_is_start) return stats;
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    Contact& c = p.contacts[k];
    c.rn = best.r[2 * k];
    c.rt = best.r[2 * k + 1];
    c.status = best_status[k];
  }
  p.bodies = best.v;
  return stats;
}

}  // namespace unjam
