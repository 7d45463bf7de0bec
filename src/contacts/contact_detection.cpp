#include "contact_detection.hpp"

#include <cmath>

namespace unjam {
namespace {

// Two doubles divided at once (GCC/Clang vector extension): the same IEEE quotients as two
// scalar divisions, at half the cost: detection does four divisions per contact.
using v2d = double __attribute__((vector_size(16)));

// The contact of disks a < b at distance dist = |x_b − x_a| (gap below the alert distance),
// built from all its fields at once (value-initialising a Contact and then filling it costs
// more than the divisions).
Contact disk_disk_contact(const Disks& d, double dx, double dy, double dist, double gap,
                          std::int32_t a, std::int32_t b, double mu) {
  const v2d n = v2d{dx, dy} / v2d{dist, dist};
  const double ra = d.r[a], rb = d.r[b], ca = d.r[a] * d.inv_i[a], cb = d.r[b] * d.inv_i[b];
  const double w_nn = d.inv_m[a] + d.inv_m[b];
  const v2d inv_w = v2d{1.0, 1.0} / v2d{w_nn, w_nn + ra * ca + rb * cb};
  return Contact{a,        b,        n[0], n[1], ra,
                 rb,       ca,       cb,   gap,  mu,
                 inv_w[0], inv_w[1], 0.0,  0.0,  ContactStatus::open,
                 0.0,      0.0};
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
                     const Box& box, const DetectionSettings& s, const ContactLaw& law,
                     BroadPhase& broad_phase, std::vector<Contact>& contacts) {
  const std::vector<double>& r = disks.r;
  const std::vector<CandidatePair>& pairs = broad_phase.find_pairs(x, y, r, s.alert);
  // Each disk–disk contact is assigned into a list sized for all the candidates, then the list
  // is cut to the contacts found: push_back would build the contact on the stack and copy it,
  // and its stores are then read back before they reach memory (a failed store forwarding
  // that stalled this loop). The list's old elements are overwritten, field by field.
  contacts.resize(pairs.size());
  std::size_t found = 0;
  for (const CandidatePair& p : pairs) {
    const double dx = x[p.j] - x[p.i], dy = y[p.j] - y[p.i];
    const double dist = std::sqrt(dx * dx + dy * dy);
    const double gap = dist - r[p.i] - r[p.j];
    if (gap < s.alert)
      contacts[found++] = disk_disk_contact(disks, dx, dy, dist, gap, p.i, p.j, law.mu_grain);
  }
  contacts.resize(found);
  for (Wall wall : kWalls) {
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(disks.size()); ++i) {
      const Vec2 centre{x[i], y[i]};
      if (box.distance(wall, centre) - disks.r[i] < s.alert)
        contacts.push_back(disk_wall_contact(disks, centre, box, wall, i, law.mu_wall));
    }
  }
}

}  // namespace unjam
