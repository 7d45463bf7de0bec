#include "contact_slip.hpp"

#include <cmath>

#include "local_update.hpp"

namespace unjam {
namespace {

// Body k's velocity: disk k, or a wall (immovable, zero velocity) for k ≥ N.
BodyVelocity body_velocity(const Disks& d, std::int32_t k) {
  if (static_cast<std::size_t>(k) >= d.size()) return BodyVelocity{};
  return {d.vx[k], d.vy[k], d.w[k], d.inv_m[k]};
}

}  // namespace

double step_slip(const World& w, const Contact& c, double h) {
  const LocalVelocity u =
      local_velocity(c, body_velocity(w.disks, c.a), body_velocity(w.disks, c.b));
  return std::abs(u.ut) * h;
}

void accumulate_slip(World& w, double h) {
  for (Contact& c : w.contacts) {
    const double s = step_slip(w, c, h);
    c.slip_total += s;
    if (is_critical(c)) c.slip += s;
  }
}

void reset_slip(World& w) {
  for (Contact& c : w.contacts) c.slip = c.slip_total = 0.0;
}

}  // namespace unjam
