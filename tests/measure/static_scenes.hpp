// A small static configuration in exact force balance under tilted gravity, for the stress and
// wall-force tests: four disks on the floor (the first touching the left wall, the last the
// right wall), three disks each resting on two neighbours of the bottom row. Tangential forces
// are chosen freely; the normal forces then follow from Σ_c f_c + m_p g = 0 for each grain.
#pragma once

#include <array>
#include <cmath>

#include "measure_scenes.hpp"

namespace unjam::test {

// The force with components (fn, ft) in the frame of c, on body b [N/m].
inline Vec2 frame_force(const Contact& c, double fn, double ft) {
  const Vec2 n{c.nx, c.ny};
  return fn * n + ft * perp(n);
}

// Sum of the forces that the contacts of w exert on disk p [N/m].
inline Vec2 force_on(const World& w, int p, double h) {
  Vec2 f{};
  for (const Contact& c : w.contacts) {
    const Vec2 fc = (1.0 / h) * frame_force(c, c.rn, c.rt);
    if (c.b == p) f = f + fc;
    if (c.a == p) f = f - fc;
  }
  return f;
}

inline World two_layer_pile(double tilt_deg, double h) {
  const std::array<double, 4> rb = {1.1e-3, 1.3e-3, 1.0e-3, 1.2e-3};
  const std::array<double, 3> rt = {1.25e-3, 1.15e-3, 1.35e-3};
  World w;
  w.tilt_deg = tilt_deg;
  double x = 0;
  for (int i = 0; i < 4; ++i) {
    x += rb[i];
    w.disks.add({x, rb[i]}, rb[i], kRho);
    x += rb[i] + 0.5e-3;  // 0.5 mm between neighbours of the bottom row
  }
  w.box.length = x - 0.5e-3;
  for (int j = 0; j < 3; ++j) {
    // Centre at distance r_i + R from both supports: intersection of two circles, upper one.
    const Vec2 p = w.disks.centre(j), q = w.disks.centre(j + 1);
    const double d1 = rb[j] + rt[j], d2 = rb[j + 1] + rt[j];
    const double base = norm(q - p);
    const double along = (base * base + d1 * d1 - d2 * d2) / (2 * base);
    const Vec2 u = (1.0 / base) * (q - p);
    w.disks.add(p + along * u + std::sqrt(d1 * d1 - along * along) * perp(u), rt[j], kRho);
  }
  const Vec2 g = w.gravity_vector();
  // Top disks: chosen tangential forces, normal forces from the 2×2 balance (Cramer's rule).
  for (int j = 0; j < 3; ++j) {
    const int top = 4 + j;
    Contact c1 = pair_contact(w, j, top, 1, 0), c2 = pair_contact(w, j + 1, top, 1, 0);
    const double weight = w.disks.m[top] * w.gravity;
    const double t1 = 0.05 * weight, t2 = -0.03 * weight * (j + 1);
    const Vec2 need =
        (-1.0) * (w.disks.m[top] * g + frame_force(c1, 0, t1) + frame_force(c2, 0, t2));
    const Vec2 n1{c1.nx, c1.ny}, n2{c2.nx, c2.ny};
    const double det = cross(n1, n2);
    c1.rn = h * cross(need, n2) / det;
    c2.rn = h * cross(n1, need) / det;
    c1.rt = h * t1;
    c2.rt = h * t2;
    w.contacts.push_back(c1);
    w.contacts.push_back(c2);
  }
  // Side walls: chosen forces; the floor balances what is left on each bottom disk.
  Contact left = wall_contact(w, Wall::left, 0, 0), right = wall_contact(w, Wall::right, 3, 0);
  set_force(left, frame_force(left, 0.2 * w.disks.m[0] * w.gravity, 0.01), h);
  set_force(right, frame_force(right, 0.3 * w.disks.m[3] * w.gravity, -0.02), h);
  w.contacts.push_back(left);
  w.contacts.push_back(right);
  for (int i = 0; i < 4; ++i) {
    Contact floor = wall_contact(w, Wall::bottom, i, 0);
    set_force(floor, (-1.0) * (w.disks.m[i] * g + force_on(w, i, h)), h);
    w.contacts.push_back(floor);
  }
  return w;
}

}  // namespace unjam::test
