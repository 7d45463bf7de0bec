// Per-contact forces as written to snapshots, VTK files and pictures: force = impulse / h.
#pragma once

#include <span>
#include <vector>

#include "contact.hpp"

namespace unjam {

struct ForceColumns {
  std::vector<double> normal;        // N = rn / h [N/m]
  std::vector<double> tangential;    // T = rt / h [N/m]
  std::vector<double> mobilisation;  // |T| / (μ N) [-], 1 on a sliding contact; 0 where N = 0
};

// The forces of `contacts` over a step of length h > 0 [s].
ForceColumns force_columns(std::span<const Contact> contacts, double h);

}  // namespace unjam
