#include "coordination.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "contact_geometry.hpp"

namespace unjam {

double coordination_number(const World& w) {
  if (w.disks.size() == 0) return 0.0;
  int ends = 0;
  for (const Contact& c : w.contacts) {
    if (is_active(c)) ends += is_wall_contact(w, c) ? 1 : 2;
  }
  return static_cast<double>(ends) / static_cast<double>(w.disks.size());
}

double coordination_number_without_rattlers(const World& w) {
  const std::size_t n = w.disks.size();
  std::vector<int> degree(n, 0);
  std::vector<std::uint8_t> kept(n, 1);
  for (const Contact& c : w.contacts) {
    if (!is_active(c)) continue;
    ++degree[c.b];
    if (!is_wall_contact(w, c)) ++degree[c.a];
  }
  // Remove rattlers until none is left; each pass lowers the degrees of their neighbours.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (kept[i] && degree[i] < 2) {
        kept[i] = 0;
        changed = true;
      }
    }
    std::fill(degree.begin(), degree.end(), 0);
    for (const Contact& c : w.contacts) {
      if (!is_active(c) || !kept[c.b]) continue;
      if (is_wall_contact(w, c)) {
        ++degree[c.b];
      } else if (kept[c.a]) {
        ++degree[c.a];
        ++degree[c.b];
      }
    }
  }
  long ends = 0, grains = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!kept[i]) continue;
    ends += degree[i];
    ++grains;
  }
  return grains == 0 ? 0.0 : static_cast<double>(ends) / static_cast<double>(grains);
}

std::array<Vec2, kWallCount> wall_forces(const World& w, double h) {
  std::array<Vec2, kWallCount> f{};
  for (const Contact& c : w.contacts) {
    if (!is_active(c) || !is_wall_contact(w, c)) continue;
    Vec2& sum = f[static_cast<int>(contact_wall(w, c))];
    sum = sum - contact_force(c, h);
  }
  return f;
}

}  // namespace unjam
