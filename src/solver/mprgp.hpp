// MPRGP for the hard contact problems: the exact Signorini–Coulomb law solved by conjugate
// gradients on a sequence of bound-constrained QPs (Dostál's modified proportioning with reduced
// gradient projections; the friction thresholds updated in an outer "Tresca" loop).
//
// Glossary: R = (R_n, R_t) the impulses of the m contacts (2m unknowns); W = H M⁻¹ Hᵀ the Delassus
// matrix, applied matrix-free through the bodies (Hᵀ R accumulated onto body velocities as the
// NLGS velocity update does, then H v read per contact as the local velocity); q the local
// velocities of the free velocities plus the gap term of the normal (local_law.hpp, gap_term).
// The local velocity after the solve is u = W R + q: the gradient of the QP below.
//
// Derivation. With the thresholds s_k fixed, the problem
//     minimise f(R) = ½ Rᵀ W R + qᵀ R   subject to R_n ≥ 0, −s ≤ R_t ≤ s
// is a convex QP with box constraints. Its KKT conditions, contact by contact, are
//     R_n ≥ 0, u_n ≥ 0, R_n u_n = 0;   |R_t| ≤ s, and u_t = 0 if |R_t| < s, else u_t R_t ≤ 0,
// which with s = μ R_n are exactly the Signorini–Coulomb conditions (local_law.hpp): a KKT point
// whose thresholds are its own μ R_n is a fixed point of the NLGS. The outer loop therefore sets
// s = μ R_n from the current iterate and the inner loop solves the QP approximately.
//   Scaling: with D = diag(W_nn, W_tt) (Jacobi) the unknowns are y = D^½ R, the matrix
// A = D^-½ W D^-½ has unit diagonal, and the box stays a box. A's largest eigenvalue λ is
// estimated by power iterations (an estimate, not a bound; the Gershgorin bound of a scaled row
// is 2 z for a grain with z contacts, about 2.5 × the estimate in a pile, which would shorten
// every expansion step as much).
//   Inner loop (Dostál 2005; Dostál & Schöberl 2005), g = ∇f(y), free set F = {l < y < u}:
// free gradient φ = g on F, chopped gradient β = the part of g at a bound pointing into the box,
// reduced free gradient φ̃ (φ limited so that a step ᾱ stays feasible). If βᵀβ ≤ Γ² φ̃ᵀφ the
// iterate is proportional: a CG step along the conjugate direction p (exact line search) if it
// stays feasible, else an expansion step: as far as feasible along p, then the projected
// gradient step y ← P(y − ᾱ φ) with fixed ᾱ = 1.9/λ (∈ (0, 2/‖A‖]), and p = φ. Otherwise a
// proportioning step along −β releases the constraints whose multipliers have the wrong sign.
//   Outer loop: every few iterations the residuals are evaluated from y and g (no product by
// W): the Coulomb one (LMGC90's norms of the local solve, exactly what the criterion measures)
// and the Tresca one (the same norms with the thresholds s frozen). When the Tresca residual is
// well below the Coulomb one, the remaining error is the thresholds' lag: s = μ R_n, R_t
// projected onto the new box, the gradient recomputed exactly, CG restarted.
//   Rejected: a single loop with s = μ R_n after every step (Renouf & Alart's CPG): it changes
// the box under the CG recurrence at each iteration and restarts it as often; the NLGS sweeps of
// the fallback, since nothing here changes the law.
#pragma once

#include <cstdint>
#include <vector>

#include "contact_problem.hpp"
#include "convergence.hpp"

namespace unjam {

struct MprgpSettings {
  ConvergenceNorm norm = ConvergenceNorm::qm16;  // criterion
  double tol = 1.666e-4;                         // tolerance of the norms [-]
  int max_iterations = 2000;                     // cap of inner iterations
};

struct MprgpStats {
  int iterations = 0;         // inner iterations (CG, expansion, proportioning steps)
  int matvecs = 0;            // products by W (incl. exact gradients and power iterations)
  int threshold_updates = 0;  // outer iterations: s = μ R_n
  bool converged = false;     // criterion met on the impulses returned (convergence_norms)
  ConvergenceNorms norms;     // of the impulses returned
};

// Scratch memory, kept by the caller between solves (nothing carries over between solves).
struct MprgpWorkspace {
  struct Row {  // the geometry of one contact, as local_velocity and apply_impulse read it
    std::int32_t a = 0, b = 0;
    double nx = 0, ny = 0, ra = 0, rb = 0, ca = 0, cb = 0;
  };
  std::vector<Row> rows;
  // Per unknown, 2k the normal and 2k + 1 the tangent of contact k:
  std::vector<double> y, g, p, ap, phi, beta;  // iterate, gradient, direction, A p, φ, β
  std::vector<double> lo, hi;                  // the box
  std::vector<double> scale, inv_scale;        // √W_kk, 1/√W_kk
  std::vector<double> w;                       // W_kk (the norms' weights)
  std::vector<double> gap, mu;                 // per contact: gap term [m/s], μ
  std::vector<BodyVelocity> bodies;            // velocities of the product by W
};

// Solves `problem` from its contacts' impulses: bodies hold the free velocities on input; on
// output bodies = v_free + M⁻¹ Hᵀ R (accumulated in problem order), contacts carry R and the
// status of their local solve, and the stats say whether the criterion holds there
// (convergence_norms). Single-threaded, fixed order: the same input gives the same bits.
MprgpStats solve_mprgp(ContactProblem& problem, const MprgpSettings& settings,
                       MprgpWorkspace& workspace);

}  // namespace unjam
