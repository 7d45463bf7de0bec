// The row of observables written every sample interval (SPEC §5): a pure function of the state.
// The columns are those of kind observable in series_columns.hpp; their formulas, units and
// signs are listed in docs/observables.md.
#pragma once

#include <string>
#include <vector>

#include "measure_settings.hpp"
#include "surface.hpp"
#include "world.hpp"

namespace unjam {

// What a row is measured against, fixed at the start of a protocol.
struct SampleReference {
  double volume0 = 0;  // V0, pile area at the start [m²]; 0: eps_v = 0
  Rect window{};       // window of c_window [m]; empty: interior_window of the current state
};

// V0 and the C window of `world`, to be taken when a protocol starts.
SampleReference sample_reference(const World& world, const MeasureSettings& settings);

// One row: the observable columns of series_columns(), in order; h [s] turns impulses into
// forces.
std::vector<double> measure_sample(const World& world, double h, const MeasureSettings& settings,
                                   const SampleReference& reference);

}  // namespace unjam
