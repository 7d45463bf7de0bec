// Warm start: a contact that existed at the previous step (same pair of bodies) starts the solver
// from the impulses it had then, and keeps its accumulated slip; a new contact starts from zero.
// This matching is what a contact's life is: from the step its pair is first detected (gap below
// the alert distance) to the last step it is.
#pragma once

#include <span>
#include <vector>

#include "contact.hpp"

namespace unjam {

// Copies rn, rt, status, slip and slip_total from `previous` to the contacts of `current` with the
// same (a, b). Both lists must be sorted by pair_less. Returns the number of contacts matched.
std::size_t warm_start(std::span<const Contact> previous, std::span<Contact> current);

}  // namespace unjam
