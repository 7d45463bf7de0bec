// Anderson-accelerated NLGS: the fallback of solve_contacts for the steps the sweeps do not
// solve (SolverSettings::anderson_after).
//
// Glossary: x the impulses of all contacts (R_n, R_t each), G(x) one NLGS sweep from x (the
// exact law at every contact, velocities v_free + M⁻¹ H x), D = diag(W_nn, W_tt) the diagonal
// blocks of the Delassus operator, g_k = D (G(x_k) − x_k) the change of local velocity a sweep
// makes (the criterion's ΔU, summed over a sweep).
//
// The method (Anderson mixing, "type II", Walker & Ni 2011). Keep the differences
// Δx_i = x_{i+1} − x_i and Δg_i = g_{i+1} − g_i of the last m iterates; with
//     γ = argmin |g_k − Σ γ_i Δg_i|²,
//     x_{k+1} = x_k + D⁻¹ g_k − Σ γ_i (Δx_i + D⁻¹ Δg_i) = G(x_k) − Σ γ_i (Δx_i + D⁻¹ Δg_i),
// the next point is the sweep of the combination of the last m points whose linearised residual
// is least. On a piece where the statuses do not change the sweep is an affine map and this is
// GMRES on it (the sweep its preconditioner); when statuses change, the old differences leave
// the window after m iterations. The fixed points are the NLGS's. The iterate x_{k+1} may leave
// the friction cone; the impulses returned are always a sweep's output G(x_k), which obeys the
// law exactly at every contact (R_n ≥ 0, |R_t| ≤ μR_n), checked by the NLGS's norms (NormSums
// in problem order, as convergence_norms) on it and the velocities the sweep left.
//   Why. On the 18 steps of 1000-disk tilts the accelerated NLGS leaves unconverged at the
// 10 000-sweep cap the check ratio drifts and cycles between 1.3 and 10. On two of them (pile 1,
// steps 19 532 and 19 543) about 100 of 2100 contacts change status over the sweeps, the residual
// sits on a few heavily loaded contacts at or near the Coulomb limit near the floor (the top 100
// contacts carry 3/4 of Σ|ΔU||R|), and there the impulses swing by up to a factor 4 over
// thousands of sweeps: Gauss–Seidel is slow on that cluster's modes and the momentum restarts on
// every status flip. Anderson's window keeps the recent modes. With the restart of anderson.cpp
// (kRestartAfter) all 18 converge, from where the momentum stopped or after the fallback.
// Rejected (rows in bench/results/vm_experiments_hard_problems.csv, 18 steps): a non-smooth
// Newton on F(R) = R − Π(R − D⁻¹ u(R)) with GMRES (W matrix-free, the sweep on the linearised law
// as preconditioner) and a line search on |D F|²: the full steps cross many kinks, and with a
// Levenberg shift it stalls at non-zero local minima of |D F|² (4–12 of 18 converge, 12 when
// sweeps are taken where no step descends); De Saxcé's cone sweeps with the friction shift
// μ|u_t| updated every 1, 10, 50 sweeps (a convex QP between the updates): 12, 6, 8; averaging
// the iterates over windows of 20–100 sweeps: no gain on a step tried.
#pragma once

#include <vector>

#include "contact_problem.hpp"
#include "convergence.hpp"
#include "nlgs.hpp"

namespace unjam {

struct AndersonStats {
  int sweeps = 0;  // sweeps G(x) done
  bool converged = false;
  ConvergenceNorms norms;  // of the returned impulses and velocities
};

// Solves the problem from its contacts' impulses (where the NLGS stopped), the free velocities
// given (the bodies on input of solve_contacts), with at most max_sweeps sweeps in the direction
// of settings.order (forward or backward) and the criterion of settings. Writes the impulses and
// statuses of the sweep that met the criterion, else of the one with the lowest criterion ratio,
// to the contacts and the velocities that sweep left to the bodies.
AndersonStats solve_anderson(ContactProblem& problem,
                             const std::vector<BodyVelocity>& free_velocities,
                             const SolverSettings& settings, int max_sweeps);

}  // namespace unjam
