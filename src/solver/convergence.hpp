// The convergence test of the contact solvers: LMGC90's norms of the local residual (the change
// of local velocity an exact local solve would make), and the criteria on them. The norms are
// computed from the impulses a solver returns (convergence_norms in nlgs.hpp is the reference;
// the NLGS check pass and the Anderson sweeps accumulate the same sums, NormSums, in problem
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

// The terms one contact adds to the sums of the norms (NormSums), from its current impulse
// R⁻ = (rn, rt), its local solution R⁺ = (rn_local, rt_local) and its diagonal W block, with
// ΔU = W(R⁺ − R⁻) and R̄ = (R⁻ + R⁺)/2. Written once for one contact (T = double) and for the W
// contacts of a packet (T a vector of doubles: the check pass, packet_kernel.hpp), with the same
// operations in the same order in every lane, so both give the same bits.
template <class T>
struct NormTerms {
  T mrn, mrt;  // R̄: the contact counts if R̄ ≠ 0
  T wr2;       // ½(|WR⁻|² + |WR⁺|²)
  T wrr;       // ½(R⁻·WR⁻ + R⁺·WR⁺)
  T du2;       // |ΔU|²
  T du2r2;     // |ΔU|²|R̄|²
  T rdu;       // R̄·ΔU
};

template <class T>
inline NormTerms<T> norm_terms(T rn, T rt, T rn_local, T rt_local, T w_nn, T w_tt) {
  NormTerms<T> t;
  t.mrn = 0.5 * (rn + rn_local);
  t.mrt = 0.5 * (rt + rt_local);
  const T dun = w_nn * (rn_local - rn), dut = w_tt * (rt_local - rt);
  t.du2 = dun * dun + dut * dut;
  const T r2 = t.mrn * t.mrn + t.mrt * t.mrt;
  const T wrn0 = w_nn * rn, wrt0 = w_tt * rt, wrn1 = w_nn * rn_local, wrt1 = w_tt * rt_local;
  t.wr2 = 0.5 * (wrn0 * wrn0 + wrt0 * wrt0 + wrn1 * wrn1 + wrt1 * wrt1);
  t.wrr = 0.5 * (rn * wrn0 + rt * wrt0 + rn_local * wrn1 + rt_local * wrt1);
  t.du2r2 = t.du2 * r2;
  t.rdu = t.mrn * dun + t.mrt * dut;
  return t;
}

// Sums of the norms (see convergence_norms), accumulated contact by contact in problem order.
class NormSums {
 public:
  // R⁻ = (rn, rt), R⁺ = (rn_local, rt_local).
  void add(double rn, double rt, double rn_local, double rt_local, double w_nn, double w_tt) {
    add(norm_terms(rn, rt, rn_local, rt_local, w_nn, w_tt));
  }

  // One contact's terms; a contact with R̄ = 0 adds nothing.
  void add(const NormTerms<double>& t) {
    if (t.mrn == 0.0 && t.mrt == 0.0) return;
    ++n_;
    wr2_ += t.wr2;
    wrr_ += t.wrr;
    du2_ += t.du2;
    du2r2_ += t.du2r2;
    rdu_ += t.rdu;
    // The maxima of |ΔU| and |ΔU||R̄| are taken on the squares: √ is monotonic and correctly
    // rounded, so √(max x) = max √x exactly, for one square root per check instead of two per
    // contact.
    max_du2_ = std::max(max_du2_, t.du2);
    max_du2r2_ = std::max(max_du2r2_, t.du2r2);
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
