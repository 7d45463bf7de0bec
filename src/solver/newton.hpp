// Non-smooth Newton on the NLGS's fixed-point equation: the fallback of solve_contacts for the
// steps where the sweeps do not meet the criterion (SolverSettings::newton_after).
//
// Glossary: R the impulses of all contacts (R_n, R_t each), u(R) = W R + q their local
// velocities (q: free velocities and gap terms), D = diag(W_nn, W_tt) the diagonal blocks of the
// Delassus operator W = H M⁻¹ Hᵀ, Π the exact law coulomb_projection applied contact by contact.
//
// The equation. The NLGS's local solution of every contact at once (its check pass) is
// R⁺ = Π(R*), R* = R − D⁻¹ u(R), and the solutions of the step are the zeros of
//     F(R) = R − Π(R − D⁻¹ u(R)).
// The check's ΔU is −D F: driving F to 0 drives every norm of the criterion to 0. With W_nt = 0
// (disks) Π is piecewise linear in R*: its Jacobian P per contact is 0 (open), I (stick) or
// [[1, 0], [μ sgn R_t*, 0]] (slide), so F is piecewise affine with the generalised Jacobian
//     J = I − P (I − D⁻¹ W).
// A Newton step J d = −F lands on the exact zero of the piece it is on; from a point near a
// solution, whose statuses are nearly right, a few steps find it.
//   Solve. J is not symmetric (slide rows) and W is singular (more contact constraints than
// degrees of freedom: the impulses of a hyperstatic pile are not unique), so GMRES on D J
// (minimising |D(J d + F)|, the linearised ΔU) with W applied matrix-free from the contact
// frames: M⁻¹ Hᵀ d into body velocities, then the contacts' local velocities, about one sweep.
// A backtracking line search on |D F|² guards the steps that cross pieces.
//   Output. Newton's iterates need not lie in the friction cone, so each iterate is handed back
// through one NLGS sweep (backward, the exact law at every contact) and the result checked with
// the same norms as the NLGS (NormSums): the returned impulses obey R_n ≥ 0, |R_t| ≤ μR_n exactly
// and meet the criterion as the sweeps' would.
//   Why this method (bench/hard_problems, the 18 steps of 1000-disk tilts the NLGS does not solve
// in 10 000 sweeps): there the sweeps' check ratio cycles between 1.3 and 10, near a solution
// but not at it. Rejected in nlgs.cpp: APGD and MPRGP (on Tresca), the momentum variants and
// relaxations: see there.
#pragma once

#include <vector>

#include "contact_problem.hpp"
#include "convergence.hpp"

namespace unjam {

struct NewtonSettings {
  double tol = 1.666e-4;                       // tolerance of the norms [-]
  ConvergenceNorm norm = ConvergenceNorm::qm16;  // criterion (is_converged)
  int max_products = 10000;                    // budget: products by W (each about a sweep)
  int krylov = 100;                            // GMRES: iterations per Newton step (no restart)
  int sweeps = 2;                              // GMRES: preconditioner sweeps
  double shift = 0.1;                          // λ of (J + λ I) d = −F, adapted
  double max_shift = 10;                       // above it: sweeps instead of a Newton step
  int stall_sweeps = 10;                       // ... that many
  double stall_relaxation = 1.0;               // ... relaxed by ω
  double forcing = 1e-3;                       // GMRES: relative residual |D(J d + F)| / |D F|
};

struct NewtonStats {
  int iterations = 0;  // Newton steps
  int products = 0;    // products by W, the sweeps of the candidates included
  bool converged = false;
  ConvergenceNorms norms;  // of the returned impulses
};

// Solves the problem from its contacts' impulses (the warm start, or where the sweeps stopped),
// with the given free velocities (the problem's bodies on input of solve_contacts). Writes the
// returned impulses and statuses to the contacts and v_free + M⁻¹ H R to the bodies: the best
// checked candidate (the lowest criterion ratio), the starting impulses included if they were
// better.
NewtonStats solve_newton(ContactProblem& problem, const std::vector<BodyVelocity>& free_velocities,
                         const NewtonSettings& settings);

}  // namespace unjam
