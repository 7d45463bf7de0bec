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

Tensor2 contact_moment(const World& w, double h, std::span<const std::uint8_t> mask) {
  Tensor2 m;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts[k];
    if (!mask.empty() && !mask[k]) continue;
    if (c.rn == 0 && c.rt == 0) continue;
    const Vec2 f = contact_force(c, h);
    const Vec2 xb = w.disks.centre(c.b);
    if (is_wall_contact(w, c)) {
      m += outer(f, contact_point(w, c) - xb);
    } else {
      m += outer(f, w.disks.centre(c.a) - xb);
    }
  }
  return m;
}

}  // namespace unjam
