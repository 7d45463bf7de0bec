// One contact as the observables see it (SPEC §5): whether it is active, the force it exerts on
// body b, and its point. Forces are impulses / h; the frame (n, t) is the contact's own (from
// detection), the positions are the disks' current ones.
#pragma once

#include <cstdint>
#include <span>

#include "tensor2.hpp"
#include "world.hpp"

namespace unjam {

// is_active and is_critical are the contact's own (contact.hpp): the engine's slip uses them too.

// A wall contact has a = N + wall (contact.hpp).
inline bool is_wall_contact(const World& w, const Contact& c) {
  return c.a >= static_cast<std::int32_t>(w.disks.size());
}
inline Wall contact_wall(const World& w, const Contact& c) {
  return static_cast<Wall>(c.a - static_cast<std::int32_t>(w.disks.size()));
}

// f = (R_n n + R_t t) / h, the force on body b [N/m], t = (−n_y, n_x).
inline Vec2 contact_force(const Contact& c, double h) {
  const Vec2 n{c.nx, c.ny};
  return (1.0 / h) * (c.rn * n + c.rt * perp(n));
}

// The contact point [m]: for a disk pair the middle of the gap on the line of centres; for a
// wall contact the foot of the perpendicular from the disk centre on the wall.
Vec2 contact_point(const World& w, const Contact& c);

// Σ_p Σ_{c ∈ p} f_c ⊗ (x_c − x_p) [N] (forces per unit thickness × lengths), unsymmetrised, over
// the contacts with mask[k] != 0 (all when the mask is empty). A disk pair adds −f ⊗ (x_b − x_a) (f
// on b), which does not depend on where x_c is; a wall contact adds f ⊗ (x_c − x_b).
Tensor2 contact_moment(const World& w, double h, std::span<const std::uint8_t> mask = {});

// Whether contact c enters contact_moment (it carries an impulse), and its term there.
inline bool carries_impulse(const Contact& c) {
  return c.rn != 0 || c.rt != 0;
}
Tensor2 contact_moment_term(const World& w, const Contact& c, double h);

// The same sum over the grains p with inside[p] != 0 only (one flag per disk): a contact of two
// such grains adds what contact_moment adds, a contact of one of them (a wall contact, or a pair
// across the edge of a window) only that grain's term f_p ⊗ (x_c − x_p), f_p the force on p.
Tensor2 grain_moment(const World& w, double h, std::span<const std::uint8_t> inside);

}  // namespace unjam
