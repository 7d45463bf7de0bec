#include "coordination.hpp"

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

// The rattlers are peeled off as a queue: a grain with fewer than two contacts leaves, and each
// grain it touched loses one. What is left is the 2-core of the contact graph (walls count for
// their grain), which does not depend on the order of removal: the same set, and so the same
// integer sums, as repeated full passes, in one pass over the contacts and one over the removals.
double coordination_number_without_rattlers(const World& w) {
  const std::size_t n = w.disks.size();
  std::vector<int> degree(n, 0), first(n + 1, 0), neighbour;
  for (const Contact& c : w.contacts) {
    if (!is_active(c)) continue;
    ++degree[c.b];
    if (!is_wall_contact(w, c)) ++degree[c.a];
  }
  for (std::size_t i = 0; i < n; ++i) first[i + 1] = first[i] + degree[i];
  neighbour.resize(first[n]);
  std::vector<int> next(first.begin(), first.end() - 1);
  for (const Contact& c : w.contacts) {
    if (!is_active(c)) continue;
    const bool wall = is_wall_contact(w, c);
    neighbour[next[c.b]++] = wall ? -1 : static_cast<int>(c.a);
    if (!wall) neighbour[next[c.a]++] = static_cast<int>(c.b);
  }
  std::vector<std::uint8_t> kept(n, 1);
  std::vector<int> leaving;
  for (std::size_t i = 0; i < n; ++i) {
    if (degree[i] >= 2) continue;
    kept[i] = 0;
    leaving.push_back(static_cast<int>(i));
  }
  for (std::size_t k = 0; k < leaving.size(); ++k) {
    const int i = leaving[k];
    for (int e = first[i]; e < first[i + 1]; ++e) {
      const int j = neighbour[e];
      if (j < 0 || !kept[j]) continue;
      if (--degree[j] >= 2) continue;
      kept[j] = 0;
      leaving.push_back(j);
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
