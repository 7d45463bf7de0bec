// The contact problem of one step, complete enough to be solved without the rest of the engine:
// free velocities and inverse masses of the bodies, contacts with frames, gaps, W blocks, μ and
// starting impulses. A step's problem can be captured, dumped (io layer) and solved again.
#pragma once

#include <vector>

#include "contact.hpp"

namespace unjam {

// The hot body data of the sweep: velocity and inverse mass. The last kWallCount bodies are the
// walls, immovable: all fields +0 (solve_contacts refuses anything else).
struct BodyVelocity {
  double vx = 0, vy = 0, w = 0;  // [m/s], [rad/s]
  double inv_m = 0;              // [1/kg] per unit thickness
};

struct ContactProblem {
  double h = 0;                      // time step [s]
  double overlap_recovery = 0;       // β of gap_term (local_law.hpp) [-]
  double overlap_slop = 0;           // s of gap_term: overlaps kept as they are up to s [m]
  std::vector<BodyVelocity> bodies;  // velocities: free on input, final on output
  std::vector<Contact> contacts;     // impulses: warm start on input, solution on output
};

}  // namespace unjam
