// The slip of a contact: how far its two surfaces slide past each other. Over one step it is
// |u_t| h, with u_t the relative tangential velocity at the end of the step (SPEC §2.2), the
// velocity the Coulomb law of the step was solved for (Moreau–Jean: the law holds on u_{i+1}).
// A contact accumulates it over its life (warm_start.hpp: from the step its pair is first
// detected to the last), in two sums [m]:
//   slip        Σ |u_t| h over the steps the contact ended critical (is_critical: active and
//               sliding, the contacts of ν) — the slip the paper's plastic variable stands for;
//   slip_total  Σ |u_t| h over all its steps, critical or not: a sticking contact adds only
//               the solver's residual velocity, of the order of its tolerance, but an open one
//               (R_n = 0, a pair detected within the alert distance) adds its free sliding.
// The sums are history, never read by a step: they leave the dynamics and the state hash as
// they were.
#pragma once

#include "world.hpp"

namespace unjam {

// |u_t| h of contact c of `world` [m], u_t from the disks' current velocities (those of the end of
// the step that made c) in c's frame; a wall does not move.
double step_slip(const World& world, const Contact& c, double h);

// Adds each contact's step_slip to its slip_total, and to its slip when it is critical; called
// by MoreauJean::step once the step's velocities and contacts are in `world`.
void accumulate_slip(World& world, double h);

// Sets every contact's slip and slip_total to 0: the sums count from here (a protocol's start).
void reset_slip(World& world);

}  // namespace unjam
