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

}  // namespace unjam
