#include "contact_geometry.hpp"

#include <cmath>

namespace unjam {

Vec2 contact_point(const World& w, const Contact& c) {
  const Disks& d = w.disks;
  const Vec2 xb = d.centre(c.b);
  if (is_wall_contact(w, c)) return w.box.project(contact_wall(w, c), xb);
  const Vec2 xa = d.centre(c.a);
  const Vec2 l = xb - xa;
  const double dist = norm(l);
  const double gap = dist - d.r[c.a] - d.r[c.b];
  return xa + ((d.r[c.a] + 0.5 * gap) / dist) * l;
}

namespace {

// Contact c's term of the sum for the grains it is counted on (b, and a when a is a disk): on b
// f ⊗ (x_c − x_b), on a −f ⊗ (x_c − x_a), on both −f ⊗ (x_b − x_a), written without x_c.
Tensor2 moment_on(const World& w, const Contact& c, double h, bool on_a, bool on_b) {
  const Vec2 f = contact_force(c, h);
  const Vec2 xb = w.disks.centre(c.b);
  if (is_wall_contact(w, c)) return on_b ? outer(f, contact_point(w, c) - xb) : Tensor2{};
  const Vec2 xa = w.disks.centre(c.a);
  if (on_a && on_b) return outer(f, xa - xb);
  if (on_b) return outer(f, contact_point(w, c) - xb);
  if (on_a) return outer(-1.0 * f, contact_point(w, c) - xa);
  return {};
}

}  // namespace

Tensor2 contact_moment_term(const World& w, const Contact& c, double h) {
  return moment_on(w, c, h, true, true);
}

Tensor2 contact_moment(const World& w, double h, std::span<const std::uint8_t> mask) {
  Tensor2 m;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts[k];
    if ((!mask.empty() && !mask[k]) || !carries_impulse(c)) continue;
    m += contact_moment_term(w, c, h);
  }
  return m;
}

Tensor2 grain_moment(const World& w, double h, std::span<const std::uint8_t> inside) {
  const auto n = static_cast<std::int32_t>(w.disks.size());
  Tensor2 m;
  for (const Contact& c : w.contacts) {
    if (!carries_impulse(c)) continue;
    m += moment_on(w, c, h, c.a < n && inside[c.a], inside[c.b]);
  }
  return m;
}

}  // namespace unjam
