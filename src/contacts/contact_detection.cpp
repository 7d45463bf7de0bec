#include "contact_detection.hpp"

#include <cmath>

namespace unjam {
namespace {

Contact disk_disk_contact(const Disks& d, std::span<const double> x, std::span<const double> y,
                          std::int32_t a, std::int32_t b, double mu) {
  const double dx = x[b] - x[a], dy = y[b] - y[a];
  const double dist = std::sqrt(dx * dx + dy * dy);
  Contact c;
  c.a = a;
  c.b = b;
  c.nx = dx / dist;
  c.ny = dy / dist;
  c.ra = d.r[a];
  c.rb = d.r[b];
  c.ca = d.r[a] * d.inv_i[a];
  c.cb = d.r[b] * d.inv_i[b];
  c.gap = dist - d.r[a] - d.r[b];
  c.mu = mu;
  const double w_nn = d.inv_m[a] + d.inv_m[b];
  c.inv_w_nn = 1.0 / w_nn;
  c.inv_w_tt = 1.0 / (w_nn + c.ra * c.ca + c.rb * c.cb);
  return c;
}

Contact disk_wall_contact(const Disks& d, Vec2 centre, const Box& box, Wall wall, std::int32_t b,
                          double mu) {
  const Vec2 n = box.inward_normal(wall);
  Contact c;
  c.a = wall_body(d.size(), wall);
  c.b = b;
  c.nx = n.x;
  c.ny = n.y;
  c.rb = d.r[b];
  c.cb = d.r[b] * d.inv_i[b];
  c.gap = box.distance(wall, centre) - d.r[b];
  c.mu = mu;
  c.inv_w_nn = 1.0 / d.inv_m[b];
  c.inv_w_tt = 1.0 / (d.inv_m[b] + c.rb * c.cb);
  return c;
}

}  // namespace

void detect_contacts(const Disks& disks, std::span<const double> x, std::span<const double> y,
                     const Box& box, const DetectionSettings& s, BroadPhase& broad_phase,
                     std::vector<Contact>& contacts) {
  contacts.clear();
  for (const CandidatePair& p : broad_phase.find_pairs(x, y, disks.r, s.alert)) {
    Contact c = disk_disk_contact(disks, x, y, p.i, p.j, s.mu_grain);
    if (c.gap < s.alert) contacts.push_back(c);
  }
  for (Wall wall : kWalls) {
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(disks.size()); ++i) {
      const Vec2 centre{x[i], y[i]};
      if (box.distance(wall, centre) - disks.r[i] < s.alert)
        contacts.push_back(disk_wall_contact(disks, centre, box, wall, i, s.mu_wall));
    }
  }
}

}  // namespace unjam
