// Everything the next time step depends on: the disks, the box, the gravity direction and the
// contacts of the last step (whose impulses warm-start the next solve).
#pragma once

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "contact.hpp"
#include "disks.hpp"
#include "vec2.hpp"

namespace unjam {

struct World {
  Disks disks;
  Box box;
  double gravity = 9.81;  // |g| [m/s²]
  double tilt_deg = 0.0;  // θ_g [°]: g = |g| (sin θ_g, −cos θ_g); > 0 clockwise, downhill x = L
  std::vector<Contact> contacts;  // of the last step, with impulses
  std::int64_t step = 0;          // steps taken
  double time = 0.0;              // [s]

  Vec2 gravity_vector() const;
};

// FNV-1a hash of the exact bits of everything the next step depends on: the disk arrays, the
// box, gravity, step, time and the contacts with their frames and impulses. Equal hashes mean
// bit-identical states (up to collisions); used by determinism tests and checkpoints.
std::uint64_t state_hash(const World& world);

}  // namespace unjam
