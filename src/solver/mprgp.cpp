#include "mprgp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "local_update.hpp"
#include "nlgs.hpp"

namespace unjam {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGamma = 1.0;        // Γ of the proportioning test
constexpr int kPowerIterations = 12;  // estimate of λ_max(A)
constexpr int kCheckEvery = 4;        // iterations between two evaluations of the residuals
// The thresholds are updated when the Tresca residual is below this fraction of the Coulomb one.
const double kLagShare = std::getenv("MPRGP_LAG") ? std::atof(std::getenv("MPRGP_LAG")) : 0.5;

double dot(const std::vector<double>& u, const std::vector<double>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) sum += u[i] * v[i];
  return sum;
}

class Solver {
 public:
  Solver(ContactProblem& p, const MprgpSettings& s, MprgpWorkspace& ws)
      : p_(p), s_(s), ws_(ws), n_(p.contacts.size()) {}

  MprgpStats run();

 private:
  void load();
  void product(const std::vector<double>& u, std::vector<double>& out, bool affine);
  void gradient() { product(ws_.y, ws_.g, true); }
  double largest_eigenvalue();
  void set_thresholds();
  void split();
  bool proportional() const;
  double feasible_step(const std::vector<double>& d) const;
  void step(const std::vector<double>& d, const std::vector<double>& ad, double alpha);
  void project(std::vector<double>& x) const;
  void iterate();
  struct Residuals {
    double coulomb, tresca;
    bool converged;
  };
  Residuals residuals() const;
  void finish();

  ContactProblem& p_;
  const MprgpSettings& s_;
  MprgpWorkspace& ws_;
  std::size_t n_;
  double step_length_ = 0;  // ᾱ of the expansion step
  MprgpStats stats_;

 public:
  int dbg_cg_ = 0, dbg_exp_ = 0, dbg_prop_ = 0;
};

// The contacts' geometry, scaling, gap terms and starting impulses into the workspace.
void Solver::load() {
  const std::size_t m = 2 * n_;
  for (auto* v : {&ws_.y, &ws_.g, &ws_.p, &ws_.ap, &ws_.phi, &ws_.beta, &ws_.lo, &ws_.hi,
                  &ws_.scale, &ws_.inv_scale, &ws_.w})
    v->assign(m, 0.0);
  ws_.rows.resize(n_);
  ws_.gap.resize(n_);
  ws_.mu.resize(n_);
  const double inv_h = 1.0 / p_.h;
  for (std::size_t k = 0; k < n_; ++k) {
    const Contact& c = p_.contacts[k];
    ws_.rows[k] = {c.a, c.b, c.nx, c.ny, c.ra, c.rb, c.ca, c.cb};
    ws_.gap[k] = gap_term(c.gap, inv_h, p_.overlap_recovery);
    ws_.mu[k] = c.mu;
    ws_.w[2 * k] = c.w_nn();
    ws_.w[2 * k + 1] = c.w_tt();
    for (std::size_t i : {2 * k, 2 * k + 1}) {
      ws_.scale[i] = std::sqrt(ws_.w[i]);
      ws_.inv_scale[i] = 1.0 / ws_.scale[i];
    }
    ws_.y[2 * k] = std::max(0.0, c.rn) * ws_.scale[2 * k];
    ws_.y[2 * k + 1] = c.rt * ws_.scale[2 * k + 1];
  }
  ws_.bodies.resize(p_.bodies.size());
}

// out = A u (affine: A u + D^-½ q, the gradient at u), through the bodies: velocities
// M⁻¹ Hᵀ D^-½ u (plus v_free), then the local velocities, scaled by D^-½.
void Solver::product(const std::vector<double>& u, std::vector<double>& out, bool affine) {
  for (std::size_t i = 0; i < p_.bodies.size(); ++i) {
    const BodyVelocity& v = p_.bodies[i];
    ws_.bodies[i] = affine ? v : BodyVelocity{0.0, 0.0, 0.0, v.inv_m};
  }
  BodyVelocity* b = ws_.bodies.data();
  for (std::size_t k = 0; k < n_; ++k) {
    const MprgpWorkspace::Row& r = ws_.rows[k];
    apply_impulse(r, u[2 * k] * ws_.inv_scale[2 * k], u[2 * k + 1] * ws_.inv_scale[2 * k + 1],
                  b[r.a], b[r.b]);
  }
  for (std::size_t k = 0; k < n_; ++k) {
    const MprgpWorkspace::Row& r = ws_.rows[k];
    const LocalVelocity lv = local_velocity(r, b[r.a], b[r.b]);
    out[2 * k] = (affine ? lv.un + ws_.gap[k] : lv.un) * ws_.inv_scale[2 * k];
    out[2 * k + 1] = lv.ut * ws_.inv_scale[2 * k + 1];
  }
  ++stats_.matvecs;
}

// Power iterations from the vector of ones: ‖A v‖ for ‖v‖ = 1, a lower estimate of λ_max.
double Solver::largest_eigenvalue() {
  std::vector<double>& v = ws_.p;
  std::vector<double>& av = ws_.ap;
  std::fill(v.begin(), v.end(), 1.0 / std::sqrt(static_cast<double>(v.size())));
  double lambda = 1.0;
  for (int k = 0; k < kPowerIterations; ++k) {
    product(v, av, false);
    lambda = std::sqrt(dot(av, av));
    if (!(lambda > 0.0)) return 1.0;
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = av[i] / lambda;
  }
  return lambda;
}

// s = μ R_n: the box of each tangent, and the iterate projected onto it.
void Solver::set_thresholds() {
  for (std::size_t k = 0; k < n_; ++k) {
    const double rn = ws_.y[2 * k] * ws_.inv_scale[2 * k];
    ws_.lo[2 * k] = 0.0;
    ws_.hi[2 * k] = kInf;
    const double s = ws_.mu[k] * rn * ws_.scale[2 * k + 1];
    ws_.lo[2 * k + 1] = -s;
    ws_.hi[2 * k + 1] = s;
  }
  project(ws_.y);
  gradient();
  split();
  std::copy(ws_.phi.begin(), ws_.phi.end(), ws_.p.begin());
}

void Solver::project(std::vector<double>& x) const {
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], ws_.lo[i], ws_.hi[i]);
}

// φ and β of the current iterate.
void Solver::split() {
  for (std::size_t i = 0; i < ws_.y.size(); ++i) {
    const double x = ws_.y[i], g = ws_.g[i], lo = ws_.lo[i], hi = ws_.hi[i];
    const bool free = lo < x && x < hi;
    ws_.phi[i] = free ? g : 0.0;
    ws_.beta[i] = free || lo == hi ? 0.0 : x <= lo ? std::min(g, 0.0) : std::max(g, 0.0);
  }
}

// βᵀβ ≤ Γ² φ̃ᵀφ, with φ̃ the free gradient limited to the feasible steps of length ᾱ.
bool Solver::proportional() const {
  double beta2 = 0.0, phi2 = 0.0;
  for (std::size_t i = 0; i < ws_.y.size(); ++i) {
    const double f = ws_.phi[i];
    const double reduced = f > 0.0 ? std::min((ws_.y[i] - ws_.lo[i]) / step_length_, f)
                                   : std::max((ws_.y[i] - ws_.hi[i]) / step_length_, f);
    beta2 += ws_.beta[i] * ws_.beta[i];
    phi2 += reduced * f;
  }
  return beta2 <= kGamma * kGamma * phi2;
}

// The largest α with y − α d in the box.
double Solver::feasible_step(const std::vector<double>& d) const {
  double alpha = kInf;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0.0) alpha = std::min(alpha, (ws_.y[i] - ws_.lo[i]) / d[i]);
    if (d[i] < 0.0) alpha = std::min(alpha, (ws_.y[i] - ws_.hi[i]) / d[i]);
  }
  return std::max(alpha, 0.0);
}

// y −= α d, g −= α A d, projected onto the box (a bound reached lands on it exactly).
void Solver::step(const std::vector<double>& d, const std::vector<double>& ad, double alpha) {
  for (std::size_t i = 0; i < d.size(); ++i) {
    ws_.y[i] = std::clamp(ws_.y[i] - alpha * d[i], ws_.lo[i], ws_.hi[i]);
    ws_.g[i] -= alpha * ad[i];
  }
}

// One MPRGP iteration (see mprgp.hpp); φ, β and p are those of the current iterate on entry and
// on return.
void Solver::iterate() {
  std::vector<double>& p = ws_.p;
  std::vector<double>& ap = ws_.ap;
  if (proportional()) {
    product(p, ap, false);
    const double pap = dot(p, ap);
    if (!(pap > 0.0)) {  // p = 0 (nothing free) or rounding: a projected gradient step
      for (std::size_t i = 0; i < p.size(); ++i) ws_.y[i] -= step_length_ * ws_.g[i];
      project(ws_.y);
      gradient();
      split();
      std::copy(ws_.phi.begin(), ws_.phi.end(), p.begin());
      return;
    }
    const double cg = dot(ws_.g, p) / pap, feasible = feasible_step(p);
    if (cg <= feasible) {  // conjugate gradient step
      ++dbg_cg_;
      step(p, ap, cg);
      split();
      const double gamma = dot(ws_.phi, ap) / pap;
      for (std::size_t i = 0; i < p.size(); ++i) p[i] = ws_.phi[i] - gamma * p[i];
      return;
    }
    // Expansion: to the boundary along p, then y ← P(y − ᾱ φ(y)).
    ++dbg_exp_;
    if (std::getenv("MPRGP_PROJCG")) {
      for (std::size_t i = 0; i < p.size(); ++i) ws_.y[i] -= cg * p[i];
      project(ws_.y);
    } else {
      step(p, ap, feasible);
      split();
      for (std::size_t i = 0; i < p.size(); ++i) ws_.y[i] -= step_length_ * ws_.phi[i];
      project(ws_.y);
    }
    gradient();
  } else {  // proportioning along −β
    ++dbg_prop_;
    std::vector<double>& d = ws_.beta;
    product(d, ap, false);
    const double dad = dot(d, ap);
    if (dad > 0.0) step(d, ap, std::min(dot(ws_.g, d) / dad, feasible_step(d)));
  }
  split();
  std::copy(ws_.phi.begin(), ws_.phi.end(), p.begin());
}

// The Coulomb residual (the criterion's ratio, criterion_ratio) and the Tresca one (the same
// norms of the QP's own local solve, s frozen), from y and g.
Solver::Residuals Solver::residuals() const {
  NormSums coulomb, tresca;
  for (std::size_t k = 0; k < n_; ++k) {
    const std::size_t i = 2 * k, j = 2 * k + 1;
    const double rn = ws_.y[i] * ws_.inv_scale[i], rt = ws_.y[j] * ws_.inv_scale[j];
    // R* = R − W_kk⁻¹ u, with u = D^½ g: R − g / √W_kk.
    const double rn_trial = rn - ws_.g[i] * ws_.inv_scale[i];
    const double rt_trial = rt - ws_.g[j] * ws_.inv_scale[j];
    const LocalSolution c = project_coulomb(rn_trial, rt_trial, ws_.mu[k]);
    coulomb.add(rn, rt, c.rn, c.rt, ws_.w[i], ws_.w[j]);
    const double s = ws_.hi[j] * ws_.inv_scale[j];
    tresca.add(rn, rt, std::max(rn_trial, 0.0), std::clamp(rt_trial, -s, s), ws_.w[i], ws_.w[j]);
  }
  const ConvergenceNorms cn = coulomb.norms(s_.tol), tn = tresca.norms(s_.tol);
  return {criterion_ratio(cn, s_.norm), criterion_ratio(tn, s_.norm), is_converged(cn, s_.norm)};
}

// R = D^-½ y into the contacts, v = v_free + M⁻¹ Hᵀ R in problem order, the statuses and the
// reference norms.
void Solver::finish() {
  for (std::size_t k = 0; k < n_; ++k) {
    Contact& c = p_.contacts[k];
    c.rn = ws_.y[2 * k] * ws_.inv_scale[2 * k];
    c.rt = ws_.y[2 * k + 1] * ws_.inv_scale[2 * k + 1];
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

MprgpStats Solver::run() {
  load();
  step_length_ = 1.9 / largest_eigenvalue();
  if (std::getenv("MPRGP_DEBUG")) std::fprintf(stderr, "lambda %.4g\n", 1.9 / step_length_);
  set_thresholds();
  for (int since_check = kCheckEvery; stats_.iterations < s_.max_iterations; ++since_check) {
    if (since_check == kCheckEvery) {
      since_check = 0;
      const Residuals r = residuals();
      if (std::getenv("MPRGP_DEBUG"))
        std::fprintf(stderr, "it %d coulomb %.3g tresca %.3g cg %d exp %d prop %d upd %d\n",
                     stats_.iterations, r.coulomb, r.tresca, dbg_cg_, dbg_exp_, dbg_prop_,
                     stats_.threshold_updates);
      if (r.converged) break;
      if (r.tresca < kLagShare * r.coulomb) {
        set_thresholds();
        ++stats_.threshold_updates;
      }
    }
    iterate();
    ++stats_.iterations;
  }
  finish();
  return stats_;
}

}  // namespace

MprgpStats solve_mprgp(ContactProblem& p, const MprgpSettings& s, MprgpWorkspace& ws) {
  if (p.contacts.empty()) {
    MprgpStats stats;
    stats.converged = true;
    return stats;
  }
  return Solver(p, s, ws).run();
}

}  // namespace unjam
