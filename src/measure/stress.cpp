#include "stress.hpp"

#include "contact_geometry.hpp"

namespace unjam {

Tensor2 stress_from_moment(const Tensor2& moment, double volume) {
  if (volume <= 0) return {};
  return (-1.0 / volume) * symmetric_part(moment);
}

Tensor2 love_weber_stress(const World& w, double h, double volume,
                          std::span<const std::uint8_t> mask) {
  return stress_from_moment(contact_moment(w, h, mask), volume);
}

Tensor2 grain_stress(const World& w, double h, double volume,
                     std::span<const std::uint8_t> inside) {
  return stress_from_moment(grain_moment(w, h, inside), volume);
}

SurfaceStress surface_stress(const Tensor2& sigma, Vec2 n_s) {
  const Tensor2 s = symmetric_part(sigma);
  const Vec2 traction = apply(s, n_s);
  SurfaceStress out;
  out.normal = dot(n_s, traction);
  out.shear = -dot(surface_tangent(n_s), traction);
  out.ratio = out.normal != 0 ? out.shear / out.normal : 0.0;
  out.psi_deg = major_direction_deg(s, n_s);
  return out;
}

}  // namespace unjam
