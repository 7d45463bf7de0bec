#include "fabric.hpp"

#include "contact_geometry.hpp"

namespace unjam {

bool enters_fabric(const World& w, const Contact& c) {
  return is_active(c) && !is_wall_contact(w, c);
}

Tensor2 fabric_tensor(const World& w, std::span<const std::uint8_t> mask) {
  Tensor2 t;
  int n = 0;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts[k];
    if ((!mask.empty() && !mask[k]) || !enters_fabric(w, c)) continue;
    t += fabric_term(c);
    ++n;
  }
  return fabric_from_sum(t, n);
}

double fabric_anisotropy(const Tensor2& t) {
  const PrincipalAxes p = principal_axes(t);
  return 2.0 * (p.major - p.minor);
}

double fabric_direction(const Tensor2& t, Vec2 n_s) {
  return major_direction_deg(t, n_s);
}

}  // namespace unjam
