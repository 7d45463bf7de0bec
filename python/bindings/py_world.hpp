// unjam.World: a World with its stepper and the time step of its last steps. The C++ state is
// owned here; Python gets copies of its arrays (never views: contacts are reallocated by every
// step, and a view that silently changes under a script is worse than a copy).
#pragma once

#include <pybind11/pybind11.h>

#include "moreau_jean.hpp"
#include "world.hpp"

namespace unjam::python {

struct PyWorld {
  World world;
  double h = 2e-4;     // time step [s] of the last step (or of the file it was read from)
  MoreauJean stepper;  // scratch memory only: a fresh one gives the same bits
};

void bind_world(pybind11::module_& m);

}  // namespace unjam::python
