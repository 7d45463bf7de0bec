// Hand-built configurations for the observable tests: disks placed with Disks::add and contacts
// filled field by field, with forces chosen so that the answers are known in closed form.
#pragma once

#include <cmath>
#include <vector>

#include "contact_detection.hpp"
#include "rng.hpp"
#include "world.hpp"

namespace unjam::test {

constexpr double kRho = 2600;  // [kg/m³]
constexpr double kH = 2e-4;    // time step turning impulses into forces [s]

// A disk pair contact a < b with its frame from the current centres, and impulses (rn, rt).
inline Contact pair_contact(const World& w, int a, int b, double rn, double rt = 0.0,
                            ContactStatus status = ContactStatus::stick, double mu = 0.5) {
  const Vec2 l = w.disks.centre(b) - w.disks.centre(a);
  const double dist = norm(l);
  Contact c;
  c.a = a;
  c.b = b;
  c.nx = l.x / dist;
  c.ny = l.y / dist;
  c.ra = w.disks.r[a];
  c.rb = w.disks.r[b];
  c.gap = dist - c.ra - c.rb;
  c.mu = mu;
  c.rn = rn;
  c.rt = rt;
  c.status = rn > 0 ? status : ContactStatus::open;
  return c;
}

// A contact of disk b with a wall, normal pointing into the box.
inline Contact wall_contact(const World& w, Wall wall, int b, double rn, double rt = 0.0,
                            ContactStatus status = ContactStatus::stick, double mu = 0.5) {
  const Vec2 n = w.box.inward_normal(wall);
  Contact c;
  c.a = wall_body(w.disks.size(), wall);
  c.b = b;
  c.nx = n.x;
  c.ny = n.y;
  c.rb = w.disks.r[b];
  c.gap = w.box.distance(wall, w.disks.centre(b)) - c.rb;
  c.mu = mu;
  c.rn = rn;
  c.rt = rt;
  c.status = rn > 0 ? status : ContactStatus::open;
  return c;
}

// Impulses such that the contact exerts the force f on body b [N/m]: R = h (f·n, f·t).
inline void set_force(Contact& c, Vec2 f, double h) {
  const Vec2 n{c.nx, c.ny};
  c.rn = h * dot(f, n);
  c.rt = h * dot(f, perp(n));
}

// nx × ny disks of diameter d on a square lattice of pitch d from (d/2, d/2), each centre moved
// by up to ±jitter·d in x and y (seeded); the box is nx·d long. Numbered row by row.
inline World square_lattice(int nx, int ny, double d, double jitter, std::uint64_t seed = 1) {
  Rng rng(seed);
  World w;
  w.box.length = nx * d;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 p{(i + 0.5) * d + jitter * d * rng.uniform(-1, 1),
                   (j + 0.5) * d + jitter * d * rng.uniform(-1, 1)};
      w.disks.add(p, 0.5 * d, kRho);
    }
  }
  return w;
}

// The horizontal and vertical neighbour contacts of square_lattice, each with impulse rn, in
// the order (i, j) → right, then up.
inline void add_lattice_contacts(World& w, int nx, int ny, double rn) {
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int k = j * nx + i;
      if (i + 1 < nx) w.contacts.push_back(pair_contact(w, k, k + 1, rn));
      if (j + 1 < ny) w.contacts.push_back(pair_contact(w, k, k + nx, rn));
    }
  }
}

// Rotation of p by `deg` counter-clockwise about the origin.
inline Vec2 rotate(Vec2 p, double deg) {
  const double a = deg_to_rad(deg), c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

}  // namespace unjam::test
