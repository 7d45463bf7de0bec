#include "disks.hpp"

#include <algorithm>
#include <numeric>

namespace unjam {

void Disks::add(Vec2 centre, double radius, double density) {
  const double mass = density * kPi * radius * radius;
  x.push_back(centre.x);
  y.push_back(centre.y);
  phi.push_back(0.0);
  vx.push_back(0.0);
  vy.push_back(0.0);
  w.push_back(0.0);
  r.push_back(radius);
  m.push_back(mass);
  inv_m.push_back(1.0 / mass);
  inv_i.push_back(2.0 / (mass * radius * radius));
}

void Disks::permute(const std::vector<std::size_t>& order) {
  for (std::vector<double>* a : {&x, &y, &phi, &vx, &vy, &w, &r, &m, &inv_m, &inv_i}) {
    std::vector<double> out(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = (*a)[order[k]];
    *a = std::move(out);
  }
}

double Disks::mean_diameter() const {
  return size() == 0 ? 0.0 : 2.0 * std::accumulate(r.begin(), r.end(), 0.0) / size();
}

double Disks::mean_mass() const {
  return size() == 0 ? 0.0 : std::accumulate(m.begin(), m.end(), 0.0) / size();
}

double Disks::min_radius() const {
  return *std::min_element(r.begin(), r.end());
}
double Disks::max_radius() const {
  return *std::max_element(r.begin(), r.end());
}

double kinetic_energy(const Disks& d) {
  double e = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double inertia = 0.5 * d.m[i] * d.r[i] * d.r[i];
    e += 0.5 * d.m[i] * (d.vx[i] * d.vx[i] + d.vy[i] * d.vy[i]) + 0.5 * inertia * d.w[i] * d.w[i];
  }
  return e;
}

}  // namespace unjam
