// Settings of the observables (SPEC §5). Lengths are in units of the mean diameter d̄.
#pragma once

namespace unjam {

// Definitions of r_c, the correlation length of critical contacts (SPEC §5.2).
enum class CorrelationMethod {
  disks,     // ν_c(r) within growing disks around each critical contact (the default)
  cells,     // ν in square cells of growing size
  clusters,  // radius of gyration of clusters of critical contacts sharing a grain
};

struct MeasureSettings {
  double nu_crit = 0.08;  // ν_c of the r_c definition [-]
  CorrelationMethod correlation = CorrelationMethod::disks;
  double depth_bin = 2.0;            // depth bins of the strong/weak split [d̄]
  double surface_bin = 1.0;          // bins of the surface profile h(x) [d̄]
  double surface_wall_margin = 5.0;  // surface-fit bins at least this far from the walls [d̄]
  double window_margin = 5.0;        // C window: this far from walls, floor and surface [d̄]
};

}  // namespace unjam
