#include "sample.hpp"

#include <array>
#include <limits>
#include <string_view>

#include "accumulated_slip.hpp"
#include "coordination.hpp"
#include "correlation_length.hpp"
#include "critical_fraction.hpp"
#include "energy.hpp"
#include "networks.hpp"
#include "series_columns.hpp"
#include "stress.hpp"

namespace unjam {
namespace {

void put_network(ColumnRow& row, const NetworkObservables& o, std::string_view suffix) {
  row.put(std::string("stress_ratio") += suffix, o.surface.ratio);
  row.put(std::string("psi") += suffix, o.surface.psi_deg);
  row.put(std::string("phi") += suffix, o.fabric_deg);
  row.put(std::string("lambda") += suffix, o.anisotropy);
}

// The window stress columns (docs/observables.md), NaN when the window holds no grain.
void put_window(ColumnRow& row, const World& w, double h, const FreeSurface& surface, Vec2 n_s,
                const MeasureSettings& s) {
  const StressWindow window =
      stress_window(w.disks, w.box, surface, s.window_margin * w.disks.mean_diameter());
  const Tensor2 sigma = grain_stress(w, h, window.area, window.inside);
  const SurfaceStress on_surface = surface_stress(sigma, n_s);
  const double none = std::numeric_limits<double>::quiet_NaN();
  const bool empty = window.grains == 0;
  row.put("sigma_xx_win", empty ? none : sigma.xx);
  row.put("sigma_yy_win", empty ? none : sigma.yy);
  row.put("sigma_xy_win", empty ? none : sigma.xy);
  row.put("sigma_n_win", empty ? none : on_surface.normal);
  row.put("sigma_t_win", empty ? none : on_surface.shear);
  row.put("stress_ratio_win", empty ? none : on_surface.ratio);
  row.put("psi_win", empty ? none : on_surface.psi_deg);
  row.put("volume_win", window.area);
}

}  // namespace

SampleReference sample_reference(const World& w, const MeasureSettings& s) {
  const FreeSurface surface = free_surface(w.disks, w.box, s);
  return {pile_volume(surface, w.box), interior_window(surface, w.box, w.disks.mean_diameter(), s)};
}

std::vector<double> measure_sample(const World& w, double h, const MeasureSettings& s,
                                   const SampleReference& ref) {
  const FreeSurface surface = free_surface(w.disks, w.box, s);
  const Vec2 n_s = surface_normal(surface);
  const double volume = pile_volume(surface, w.box);
  const NetworkSplit split = split_networks(w, surface, s);
  const PileNetworks networks = pile_networks(w, h, volume, n_s, split);
  const NetworkObservables& all = networks.all;
  const Rect window =
      ref.window.empty() ? interior_window(surface, w.box, w.disks.mean_diameter(), s) : ref.window;
  ColumnRow row(ColumnKind::observable);
  row.put("theta", w.tilt_deg - surface.slope_deg);
  row.put("surface_slope", surface.slope_deg);
  row.put("nu", critical_fraction(w));
  row.put("nu_wall", wall_critical_fraction(w));
  row.put("rc", correlation_length(w, surface, s));
  const SlipObservables slip = accumulated_slip(w, h);
  row.put("slip_mean", slip.mean);
  row.put("slip_max", slip.max);
  row.put("slip_step", slip.step);
  row.put("sigma_xx", all.stress.xx);
  row.put("sigma_yy", all.stress.yy);
  row.put("sigma_xy", all.stress.xy);
  row.put("sigma_n", all.surface.normal);
  row.put("sigma_t", all.surface.shear);
  row.put("stress_ratio", all.surface.ratio);
  row.put("psi", all.surface.psi_deg);
  put_window(row, w, h, surface, n_s, s);
  row.put("fabric_xx", all.fabric.xx);
  row.put("fabric_yy", all.fabric.yy);
  row.put("fabric_xy", all.fabric.xy);
  row.put("lambda", all.anisotropy);
  row.put("phi", all.fabric_deg);
  row.put("strong_fraction", split.strong_fraction);
  put_network(row, networks.strong, "_s");
  put_network(row, networks.weak, "_w");
  row.put("volume", volume);
  row.put("eps_v", volumetric_strain(volume, ref.volume0));
  row.put("c_window", solid_fraction(w.disks, window));
  row.put("ek", kinetic_energy_per_grain(w.disks, w.gravity));
  row.put("z", coordination_number(w));
  row.put("z_norattlers", coordination_number_without_rattlers(w));
  const std::array<Vec2, kWallCount> walls = wall_forces(w, h);
  for (Wall wall : kWalls) {
    static constexpr std::array<std::string_view, kWallCount> kName = {"bottom", "left", "right"};
    const std::string prefix = "wall_" + std::string(kName[static_cast<int>(wall)]);
    row.put(prefix + "_fx", walls[static_cast<int>(wall)].x);
    row.put(prefix + "_fy", walls[static_cast<int>(wall)].y);
  }
  return row.take();
}

}  // namespace unjam
