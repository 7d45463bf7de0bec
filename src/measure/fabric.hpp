// Fabric of the contact network (SPEC §5.4), Satake's tensor over the active grain–grain
// contacts:  t = (1/n_c) Σ_c n_c ⊗ n_c  [-], trace 1. Its eigenvalues t₁ ≥ t₂ give the
// anisotropic intensity Λ = 2 (t₁ − t₂) (0 isotropic, 2 all contacts along one direction), its
// major eigenvector the fabric anisotropic direction Φ, measured from n_S like Ψ.
#pragma once

#include <cstdint>
#include <span>

#include "tensor2.hpp"
#include "world.hpp"

namespace unjam {

// t over the active grain–grain contacts with mask[k] != 0 (all when empty); zero when none.
Tensor2 fabric_tensor(const World& world, std::span<const std::uint8_t> mask = {});

// Whether contact c enters the fabric (active, grain–grain), its term n ⊗ n, and t from the sum
// of the n terms of a set of contacts.
bool enters_fabric(const World& world, const Contact& c);
inline Tensor2 fabric_term(const Contact& c) {
  const Vec2 normal{c.nx, c.ny};
  return outer(normal, normal);
}
inline Tensor2 fabric_from_sum(const Tensor2& sum, int n) {
  return n == 0 ? sum : (1.0 / n) * sum;
}

// Λ = 2 (t₁ − t₂) [-].
double fabric_anisotropy(const Tensor2& fabric);

// Φ: angle of the major eigenvector from n_S [°], positive clockwise, in (−90°, 90°].
double fabric_direction(const Tensor2& fabric, Vec2 n_s);

}  // namespace unjam
