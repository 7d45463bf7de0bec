#include "world.hpp"

#include <cmath>

#include "state_hash.hpp"

namespace unjam {

Vec2 World::gravity_vector() const {
  const double t = deg_to_rad(tilt_deg);
  return {gravity * std::sin(t), -gravity * std::cos(t)};
}

std::uint64_t state_hash(const World& w) {
  StateHash h;
  const Disks& d = w.disks;
  for (const std::vector<double>* a :
       {&d.x, &d.y, &d.phi, &d.vx, &d.vy, &d.w, &d.r, &d.m, &d.inv_m, &d.inv_i})
    h.add(std::span<const double>(*a));
  h.add(w.box.length);
  h.add(w.gravity);
  h.add(w.tilt_deg);
  h.add(w.time);
  const std::int32_t step[2] = {static_cast<std::int32_t>(w.step),
                                static_cast<std::int32_t>(w.step >> 32)};
  h.add(std::span<const std::int32_t>(step));
  // Field by field: the struct has padding bytes, whose values are unspecified.
  for (const Contact& c : w.contacts) {
    const std::int32_t ids[3] = {c.a, c.b, static_cast<std::int32_t>(c.status)};
    h.add(std::span<const std::int32_t>(ids));
    for (double v :
         {c.nx, c.ny, c.ra, c.rb, c.ca, c.cb, c.gap, c.mu, c.inv_w_nn, c.inv_w_tt, c.rn, c.rt})
      h.add(v);
  }
  return h.value();
}

}  // namespace unjam
