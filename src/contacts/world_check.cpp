#include "world_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace unjam {
namespace {

constexpr double kPiValue = 3.14159265358979323846;

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

bool close(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

std::optional<WorldFault> check_disk_arrays(const Disks& d) {
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"disks/x", &d.x},        {"disks/y", &d.y},   {"disks/phi", &d.phi},
      {"disks/vx", &d.vx},      {"disks/vy", &d.vy}, {"disks/w", &d.w},
      {"disks/r", &d.r},        {"disks/m", &d.m},   {"disks/inv_m", &d.inv_m},
      {"disks/inv_i", &d.inv_i}};
  const std::size_t n = d.x.size();
  if (n < 2) return WorldFault{"disks/x", 0, std::to_string(n) + " disks: a pile needs at least 2"};
  for (const auto& [name, v] : arrays)
    if (v->size() != n)
      return WorldFault{name, std::min(v->size(), n),
                        std::to_string(v->size()) + " values for " + std::to_string(n) + " disks"};
  for (const auto& [name, v] : arrays)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite((*v)[i])) return WorldFault{name, i, number((*v)[i]) + " is not finite"};
  const double density = d.m[0] / (kPiValue * d.r[0] * d.r[0]);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(d.r[i] > 0))
      return WorldFault{"disks/r", i, "radius " + number(d.r[i]) + " m is not > 0"};
    if (!(d.m[i] > 0))
      return WorldFault{"disks/m", i, "mass " + number(d.m[i]) + " kg/m is not > 0"};
    if (!close(d.inv_m[i], 1.0 / d.m[i], 1e-9))
      return WorldFault{"disks/inv_m", i, number(d.inv_m[i]) + " is not 1/m"};
    if (!close(d.inv_i[i], 2.0 / (d.m[i] * d.r[i] * d.r[i]), 1e-9))
      return WorldFault{"disks/inv_i", i, number(d.inv_i[i]) + " is not 2/(m r^2)"};
    if (!close(d.m[i] / (kPiValue * d.r[i] * d.r[i]), density, 1e-6))
      return WorldFault{"disks/m", i,
                        "density m/(pi r^2) = " + number(d.m[i] / (kPiValue * d.r[i] * d.r[i])) +
                            " kg/m^3 differs from disk 0's " + number(density)};
  }
  return std::nullopt;
}

std::optional<WorldFault> check_scalars(const World& w) {
  const double two_r_max = 2 * *std::max_element(w.disks.r.begin(), w.disks.r.end());
  if (!std::isfinite(w.box.length) || !(w.box.length > two_r_max))
    return WorldFault{"box_length", 0,
                      number(w.box.length) + " m is not larger than the largest diameter " +
                          number(two_r_max) + " m"};
  if (!std::isfinite(w.gravity) || w.gravity < 0)
    return WorldFault{"gravity", 0, number(w.gravity) + " m/s^2 is not finite and >= 0"};
  if (!std::isfinite(w.tilt_deg) || std::abs(w.tilt_deg) > 90)
    return WorldFault{"tilt_deg", 0, number(w.tilt_deg) + " deg is not within [-90, 90]"};
  if (!std::isfinite(w.time) || w.time < 0)
    return WorldFault{"time", 0, number(w.time) + " s is not finite and >= 0"};
  if (w.step < 0) return WorldFault{"step", 0, std::to_string(w.step) + " is negative"};
  return std::nullopt;
}

std::optional<WorldFault> check_inside_box(const World& w, double tol) {
  const Disks& d = w.disks;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d.x[i] - d.r[i] < -tol || d.x[i] + d.r[i] > w.box.length + tol)
      return WorldFault{"disks/x", i,
                        "disk " + std::to_string(i) + " at x = " + number(d.x[i]) +
                            " m crosses a side wall (box length " + number(w.box.length) + " m)"};
    if (d.y[i] - d.r[i] < -tol)
      return WorldFault{
          "disks/y", i,
          "disk " + std::to_string(i) + " at y = " + number(d.y[i]) + " m crosses the floor"};
  }
  return std::nullopt;
}

// Overlaps by a cell list: cells of 2 r_max, disks sorted by cell, each disk against the disks
// of its own and the 8 neighbouring cells. O(N log N), whatever the coordinates.
std::optional<WorldFault> check_overlaps(const Disks& d, double tol) {
  const double cell = 2 * *std::max_element(d.r.begin(), d.r.end());
  using Key = std::pair<double, double>;
  std::vector<std::pair<Key, std::size_t>> items;
  items.reserve(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    items.push_back({{std::floor(d.x[i] / cell), std::floor(d.y[i] / cell)}, i});
  std::sort(items.begin(), items.end());
  // The first overlapping pair (i, j) in index order, and its overlap.
  std::size_t worst_i = d.size(), worst_j = d.size();
  double worst = 0;
  for (const auto& [key, i] : items)
    for (double dx : {-1.0, 0.0, 1.0})
      for (double dy : {-1.0, 0.0, 1.0}) {
        const Key k{key.first + dx, key.second + dy};
        auto it = std::lower_bound(items.begin(), items.end(), std::pair{k, std::size_t{0}});
        for (; it != items.end() && it->first == k; ++it) {
          const std::size_t j = it->second;
          if (j <= i) continue;
          const double overlap = d.r[i] + d.r[j] - std::hypot(d.x[i] - d.x[j], d.y[i] - d.y[j]);
          if (overlap > tol && std::pair{i, j} < std::pair{worst_i, worst_j})
            worst = overlap, worst_i = i, worst_j = j;
        }
      }
  if (worst_i == d.size()) return std::nullopt;
  return WorldFault{"disks/x", worst_i,
                    "disks " + std::to_string(worst_i) + " and " + std::to_string(worst_j) +
                        " overlap by " + number(worst / d.mean_diameter()) +
                        " mean diameters (at most " + number(kOverlapTolerance) + ")"};
}

std::optional<WorldFault> check_contacts(const World& w) {
  const auto n = static_cast<std::int64_t>(w.disks.size());
  const std::vector<Contact>& cs = w.contacts;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const Contact& c = cs[k];
    const bool pair = c.a >= 0 && c.a < c.b && c.b < n;
    const bool wall = c.a >= n && c.a < n + kWallCount && c.b >= 0 && c.b < n;
    if (!pair && !wall)
      return WorldFault{"contacts/a", k,
                        "bodies (" + std::to_string(c.a) + ", " + std::to_string(c.b) +
                            ") are not a disk pair a < b < " + std::to_string(n) +
                            " nor a wall and a disk"};
    if (k > 0 && !pair_less(cs[k - 1], c))
      return WorldFault{"contacts/a", k, "contacts not sorted by (a, b) or repeated"};
    const std::array<std::pair<const char*, double>, 14> fields{{{"nx", c.nx},
                                                                 {"ny", c.ny},
                                                                 {"ra", c.ra},
                                                                 {"rb", c.rb},
                                                                 {"ca", c.ca},
                                                                 {"cb", c.cb},
                                                                 {"gap", c.gap},
                                                                 {"mu", c.mu},
                                                                 {"inv_w_nn", c.inv_w_nn},
                                                                 {"inv_w_tt", c.inv_w_tt},
                                                                 {"rn", c.rn},
                                                                 {"rt", c.rt},
                                                                 {"slip", c.slip},
                                                                 {"slip_total", c.slip_total}}};
    for (const auto& [name, v] : fields)
      if (!std::isfinite(v))
        return WorldFault{std::string("contacts/") + name, k, number(v) + " is not finite"};
    if (std::abs(c.nx * c.nx + c.ny * c.ny - 1) > 1e-6)
      return WorldFault{"contacts/nx", k, "the normal is not a unit vector"};
    if (c.rn < 0) return WorldFault{"contacts/rn", k, number(c.rn) + " < 0 (Signorini)"};
    if (!(c.inv_w_nn > 0) || !(c.inv_w_tt > 0))
      return WorldFault{"contacts/inv_w_nn", k, "1/W is not > 0"};
    if (c.mu < 0 || c.ra < 0 || c.rb < 0 || c.ca < 0 || c.cb < 0)
      return WorldFault{"contacts/mu", k, "mu, lever arms and r/I must be >= 0"};
    if (c.slip < 0 || c.slip_total < c.slip)
      return WorldFault{"contacts/slip", k, "slip must be >= 0 and at most slip_total"};
  }
  return std::nullopt;
}

}  // namespace

std::optional<WorldFault> check_world(const World& world) {
  if (auto f = check_disk_arrays(world.disks)) return f;
  if (auto f = check_scalars(world)) return f;
  const double tol = kOverlapTolerance * world.disks.mean_diameter();
  if (auto f = check_inside_box(world, tol)) return f;
  if (auto f = check_overlaps(world.disks, tol)) return f;
  return check_contacts(world);
}

}  // namespace unjam
