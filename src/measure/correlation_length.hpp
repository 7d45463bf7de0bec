// r_c, the correlation length of the critical contacts, in units of d̄ (SPEC §5.2): the paper's
// "mean size of clusters such that locally ν = ν_c". Three readings, chosen by
// MeasureSettings::correlation; all use the active grain–grain contacts and their points.
//
// disks (default): for each critical contact c, ν_c(r) = (critical contacts)/(active contacts)
//   at distance < r from c (c itself included, so ν_c(0) = 1), for r = k d̄/2, k = 1, 2, …;
//   r_c(c) = the first r where ν_c(r) ≤ ν_crit, linearly interpolated between the two steps
//   around the crossing; if ν_c stays above ν_crit up to the pile thickness H = V/L, r_c(c) = H.
//   r_c = mean of r_c(c) over the critical contacts.
// cells: the same with ν of the square cell that contains c in a tiling of the box from its
//   corner (0, 0), the cells growing with the steps; a cell of side ℓ is reported by its
//   equal-area radius ℓ/√π (so steps are again d̄/2 and a compact cluster gives the same r_c).
// clusters: clusters of critical contacts connected through shared grains; r_c = the radius of
//   gyration of the contact points of c's cluster, averaged over the critical contacts c (the
//   percolation "mean cluster size", weighting each cluster by its number of contacts).
// No critical contact: r_c = 0.
#pragma once

#include "measure_settings.hpp"
#include "surface.hpp"
#include "world.hpp"

namespace unjam {

double correlation_length(const World& world, const FreeSurface& surface,
                          const MeasureSettings& settings);

}  // namespace unjam
