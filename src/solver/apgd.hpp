// APGD for the hard contact problems: the exact Signorini–Coulomb law solved by Nesterov's
// accelerated projected gradient (Heyn, Anitescu, Tasora, Negrut 2013; Mazhar et al. 2015), with
// the local law of the NLGS as the projection and Jacobi scaling, restarted adaptively.
//
// Glossary: R = (R_n, R_t) the impulses of the m contacts; W = H M⁻¹ Hᵀ the Delassus matrix,
// applied matrix-free through the bodies (Hᵀ R accumulated onto body velocities as the NLGS
// velocity update does, then H v read per contact as the local velocity); q the local
// velocities of the free velocities plus the gap term of the normal (local_law.hpp, gap_term);
// u(R) = W R + q the local velocities; D = diag(W_nn, W_tt) the diagonal blocks.
//
// Derivation. The local solution of the NLGS and of the criterion is R⁺ = F₁(R), with
//     F_t(R) = coulomb_projection(R − t D⁻¹ u(R), μ)        (local_law.hpp, per contact)
// the "projected Jacobi" map of step t. For every t > 0 its fixed points are the Signorini–
// Coulomb solutions: the normal part max(0, R_n − t u_n/W_nn) = R_n is Signorini for any t > 0,
// and where R_n > 0 then u_n = 0, so the trial normal is R_n itself and the tangent part is
// Coulomb's with the threshold μ R_n. With thresholds s fixed, F_t is the projected gradient
// step of the box-constrained QP ½ Rᵀ W R + qᵀ R (R_n ≥ 0, |R_t| ≤ s) in the metric D, whose
// KKT conditions with s = μ R_n are the same law: the threshold simply follows R_n at every
// step instead of in an outer loop. Nesterov's extrapolation
//     R_{k+1} = F_t(Z_k),  θ_{k+1} = (1 + √(1 + 4θ_k²))/2,
//     Z_{k+1} = R_{k+1} + (θ_k − 1)/θ_{k+1} (R_{k+1} − R_k)
// needs about √κ iterations where the plain map (and the NLGS) needs about κ, κ the condition
// number of D^-½ W D^-½, which grows like the square of the number of layers of the pile.
// Step t = 1/λ, λ ≈ λ_max(D^-½ W D^-½) by power iterations (an estimate, not a bound; the
// Gershgorin bound of a scaled row, 2z for a grain with z contacts, is about 2.5 × λ in a pile
// and would shorten every step as much). The momentum restarts (θ = 1, Z = R) when the step
// turns against the last one, (Z_k − R_{k+1})ᵀ D (R_{k+1} − R_k) > 0 (O'Donoghue & Candès):
// the law is not the gradient of anything, so monotonicity is not guaranteed without it.
//   The criterion is evaluated cheaply at Z_k from u(Z_k) (no extra product by W) every few
// iterations; when it holds there, the candidate R_{k+1} is verified exactly (one product) and
// returned; the caller falls back to NLGS sweeps if the cap is reached first.
//   Rejected (measured on 5 hard problems of a 4000-disk pile, 968 NLGS sweeps on average):
// MPRGP (Dostál) on the Tresca QP with s = μ R_n updated in an outer loop: 660 iterations,
// 1400 products by W, 7× slower than the NLGS. Thousands of contacts sit near a bound (stick
// contacts near the cone's edge, nearly open ones), so almost every CG step was cut by a bound
// (an expansion step): the CG never got going; and each threshold update restarted it.
#pragma once

#include <cstdint>
#include <vector>

#include "contact_problem.hpp"
#include "convergence.hpp"

namespace unjam {

struct ApgdSettings {
  ConvergenceNorm norm = ConvergenceNorm::qm16;  // criterion
  double tol = 1.666e-4;                         // tolerance of the norms [-]
  int max_iterations = 2000;                     // iteration cap
};

struct ApgdStats {
  int iterations = 0;      // accelerated steps
  int matvecs = 0;         // products by W (incl. power iterations and verifications)
  int restarts = 0;        // momentum restarts
  bool converged = false;  // criterion met on the impulses returned (convergence_norms)
  ConvergenceNorms norms;  // of the impulses returned
};

// Scratch memory, kept by the caller between solves (nothing carries over between solves).
struct ApgdWorkspace {
  struct Row {  // one contact as local_velocity and apply_impulse read it
    std::int32_t a = 0, b = 0;
    double nx = 0, ny = 0, ra = 0, rb = 0, ca = 0, cb = 0;
  };
  struct Law {  // one contact's local law
    double inv_w_nn = 0, inv_w_tt = 0, w_nn = 0, w_tt = 0, mu = 0, gap = 0;
  };
  std::vector<Row> rows;
  std::vector<Law> laws;
  std::vector<double> rn, rt;        // R_k
  std::vector<double> zn, zt;        // Z_k
  std::vector<double> un, ut;        // u(Z_k), gap term included in u_n
  std::vector<double> vn, vt;        // R_{k+1}; the power iterations
  std::vector<double> cn, ct;        // a candidate: Z projected onto the cones
  std::vector<BodyVelocity> bodies;  // velocities of the products by W
};

// Solves `problem` from its contacts' impulses: bodies hold the free velocities on input; on
// output bodies = v_free + M⁻¹ Hᵀ R (accumulated in problem order), contacts carry R and the
// status of their local solve, and the stats say whether the criterion holds there
// (convergence_norms). Single-threaded, fixed order: the same input gives the same bits.
ApgdStats solve_apgd(ContactProblem& problem, const ApgdSettings& settings,
                     ApgdWorkspace& workspace);

}  // namespace unjam
