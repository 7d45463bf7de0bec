// Stress of the pile (SPEC §5.3), Love–Weber / Kruyt–Rothenburg, compression positive:
//   σ = −(1/V) sym Σ_grains p Σ_{c ∈ p} f_c ⊗ (x_c − x_p)   [Pa]
// A disk pair contributes (1/V) f ⊗ l with l = x_b − x_a and f the force on b, the paper's
// σ_ij = (1/V) Σ_α f_i^α l_j^α; a wall contact contributes −(1/V) f ⊗ (x_c − x_b) for its grain.
// V is the pile area of §5.6. Units: forces per unit thickness [N/m] × lengths [m] / area [m²]
// = [N/m²] = [Pa].
#pragma once

#include <cstdint>
#include <span>

#include "tensor2.hpp"
#include "world.hpp"

namespace unjam {

// σ over the contacts with mask[k] != 0 (all when empty) [Pa]; volume V [m²].
Tensor2 love_weber_stress(const World& world, double h, double volume,
                          std::span<const std::uint8_t> mask = {});
// σ from its moment sum (contact_moment or grain_moment) and V [m²]; zero when V ≤ 0.
Tensor2 stress_from_moment(const Tensor2& moment, double volume);

// σ of a representative volume: the grains p with inside[p] != 0 (one flag per disk), each
// with all its contacts, over their region's area V [m²] (docs/observables.md, window stress):
//   σ = −(1/V) sym Σ_{p inside} Σ_{c ∈ p} f_c ⊗ (x_c − x_p)   [Pa]
// Every grain inside gives love_weber_stress over the same V.
Tensor2 grain_stress(const World& world, double h, double volume,
                     std::span<const std::uint8_t> inside);

// The stress seen from the free surface of normal n_S (box frame, unit):
//   σ_N = n_S·σ n_S;  σ_T = −t_S·σ n_S with t_S = (n_S,y, −n_S,x), so that σ_T/σ_N > 0 for θ > 0
//   (|σ_T| = |σ n_S − σ_N n_S|, the paper's norm); Ψ = angle of the major principal axis from
//   n_S [°], positive clockwise, in (−90°, 90°].
struct SurfaceStress {
  double normal = 0;   // σ_N [Pa]
  double shear = 0;    // σ_T [Pa], signed
  double ratio = 0;    // σ_T / σ_N [-]; 0 when σ_N = 0
  double psi_deg = 0;  // Ψ [°]
};

SurfaceStress surface_stress(const Tensor2& sigma, Vec2 n_s);

}  // namespace unjam
