#include "critical_fraction.hpp"

#include <cmath>

#include "contact_geometry.hpp"

namespace unjam {
namespace {

double critical_ratio(const World& w, bool walls) {
  int active = 0, critical = 0;
  for (const Contact& c : w.contacts) {
    if (is_wall_contact(w, c) != walls || !is_active(c)) continue;
    ++active;
    if (is_critical(c)) ++critical;
  }
  return active == 0 ? 0.0 : static_cast<double>(critical) / active;
}

}  // namespace

double critical_fraction(const World& w) {
  return critical_ratio(w, false);
}

double wall_critical_fraction(const World& w) {
  return critical_ratio(w, true);
}

std::vector<double> friction_mobilization(const World& w) {
  std::vector<double> m(w.contacts.size(), 0.0);
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts[k];
    if (is_active(c) && c.mu > 0) m[k] = std::abs(c.rt) / (c.mu * c.rn);
  }
  return m;
}

}  // namespace unjam
