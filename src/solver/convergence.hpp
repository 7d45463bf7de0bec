// The convergence test of the contact solvers: LMGC90's norms of the local residual (the change
// of local velocity an exact local solve would make), and the criteria on them. The norms are
// computed from the impulses a solver returns (convergence_norms in nlgs.hpp is the reference;
// the NLGS check pass and the MPRGP solver accumulate the same sums, NormSums, in problem
// order). is_converged and criterion_ratio are defined in nlgs.cpp.
#pragma once

#include <algorithm>
#include <cmath>

namespace unjam {

enum class ConvergenceNorm { quad, maxm, qm16 };

// LMGC90's norms, already divided by tol: converged when below 1 (or 16.666).
struct ConvergenceNorms {
  double mean_dvor = 0, quad_dv = 0, quad_dvr = 0, maxm_dv = 0, maxm_dvr = 0;
  int active = 0;  // n: contacts with R̄ ≠ 0
};

// "quad": |MeanDVoR|, QuadDV, QuadDVR < 1; "maxm": MaxmDV, MaxmDVR < 1; "qm16" (LMGC90's QM/16):
// the quad norms < 1 and the max norms < 16.666.
bool is_converged(const ConvergenceNorms& norms, ConvergenceNorm criterion);
// The criterion's worst norm relative to its bound (16.666 for the max norms of qm16): below 1
// when converged, up to rounding; 0 without active contacts. Guides the check cadence only.
double criterion_ratio(const ConvergenceNorms& norms, ConvergenceNorm criterion);

// Sums of the norms (see convergence_norms), accumulated contact by contact in problem order.
// With R⁻ the current impulse, R⁺ the local solution and the diagonal W block:
class NormSums {
 public:
  // R⁻ = (rn, rt), R⁺ = (rn_local, rt_local).
  void add(double rn, double rt, double rn_local, double rt_local, double w_nn, double w_tt) {
    const double mrn = 0.5 * (rn + rn_local), mrt = 0.5 * (rt + rt_local);
    if (mrn == 0.0 && mrt == 0.0) return;
    ++n_;
    const double dun = w_nn * (rn_local - rn), dut = w_tt * (rt_local - rt);
    const double du2 = dun * dun + dut * dut, r2 = mrn * mrn + mrt * mrt;
    const double wrn0 = w_nn * rn, wrt0 = w_tt * rt, wrn1 = w_nn * rn_local, wrt1 = w_tt * rt_local;
    wr2_ += 0.5 * (wrn0 * wrn0 + wrt0 * wrt0 + wrn1 * wrn1 + wrt1 * wrt1);
    wrr_ += 0.5 * (rn * wrn0 + rt * wrt0 + rn_local * wrn1 + rt_local * wrt1);
    du2_ += du2;
    du2r2_ += du2 * r2;
    rdu_ += mrn * dun + mrt * dut;
    // The maxima of |ΔU| and |ΔU||R̄| are taken on the squares: √ is monotonic and correctly
    // rounded, so √(max x) = max √x exactly, for one square root per check instead of two per
    // contact.
    max_du2_ = std::max(max_du2_, du2);
    max_du2r2_ = std::max(max_du2r2_, du2 * r2);
  }

  ConvergenceNorms norms(double tol) const {
    ConvergenceNorms norms;
    norms.active = n_;
    if (n_ == 0) return norms;
    const double quad_wr = std::sqrt(wr2_ / n_), mean_wrr = wrr_ / n_;
    norms.quad_dv = std::sqrt(du2_ / n_) / (quad_wr * tol);
    norms.quad_dvr = std::sqrt(du2r2_ / n_) / (mean_wrr * tol);
    norms.mean_dvor = rdu_ / (wrr_ * tol);
    norms.maxm_dv = std::sqrt(max_du2_) / (quad_wr * tol);
    norms.maxm_dvr = std::sqrt(max_du2r2_) / (mean_wrr * tol);
    return norms;
  }

 private:
  double wr2_ = 0, wrr_ = 0, du2_ = 0, du2r2_ = 0, rdu_ = 0, max_du2_ = 0, max_du2r2_ = 0;
  int n_ = 0;
};

}  // namespace unjam
