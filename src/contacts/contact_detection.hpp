// Narrow phase: turns candidate pairs and disk–wall proximities into contacts with their frame,
// gap and diagonal W block (SPEC §2.2), at a given configuration (the predicted one, q_m).
#pragma once

#include <span>
#include <vector>

#include "box.hpp"
#include "broad_phase.hpp"
#include "contact.hpp"
#include "disks.hpp"

namespace unjam {

struct DetectionSettings {
  double alert = 0.0;  // a pair is a contact when its gap is below this [m]
};

// Body index of wall w in a system of n disks.
inline std::int32_t wall_body(std::size_t n_disks, Wall w) {
  return static_cast<std::int32_t>(n_disks) + static_cast<std::int32_t>(w);
}

// All contacts of the configuration (x, y) of `disks` (whose radii and masses are used), in
// the order disk–disk by (a, b), then bottom, left and right wall contacts by disk index.
// Each contact takes its friction coefficient from `law`. Impulses are zero; warm_start fills
// them.
void detect_contacts(const Disks& disks, std::span<const double> x, std::span<const double> y,
                     const Box& box, const DetectionSettings& settings, const ContactLaw& law,
                     BroadPhase& broad_phase, std::vector<Contact>& contacts);

}  // namespace unjam
