// The contacts' accumulated slip as series columns (contact_slip.hpp for the sums): over the
// active grain–grain contacts, the set of ν, the mean and the largest accumulated slip of the
// contacts of the current state, and the slip of the last step summed over its critical
// contacts. Lengths in mean diameters d̄.
#pragma once

#include "world.hpp"

namespace unjam {

struct SlipObservables {
  double mean = 0;  // ⟨slip⟩ over the active grain–grain contacts [d̄]; 0 when none is active
  double max = 0;   // their largest slip [d̄]
  double step = 0;  // Σ |u_t| h over the critical grain–grain contacts in the last step [d̄]
};

// h [s] is the step the world's velocities were computed with.
SlipObservables accumulated_slip(const World& world, double h);

}  // namespace unjam
