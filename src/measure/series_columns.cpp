#include "series_columns.hpp"

#include <array>
#include <stdexcept>

namespace unjam {
namespace {

constexpr ColumnKind I = ColumnKind::index;
constexpr ColumnKind O = ColumnKind::observable;
constexpr ColumnKind S = ColumnKind::solver;

constexpr std::array<SeriesColumn, 61> kColumns{{
    {"step", "-", I},
    {"time", "s", I},
    {"theta_g", "deg", I},
    {"segment", "-", I},
    {"branch", "-", I},  // 1 loading (|θ_g| rising), −1 unloading, 0 hold
    {"cycle", "-", I},
    {"theta", "deg", O},
    {"surface_slope", "deg", O},
    {"nu", "-", O},
    {"nu_wall", "-", O},
    {"rc", "d", O},
    {"slip_mean", "d", O},  // accumulated slip of the active grain–grain contacts
    {"slip_max", "d", O},
    {"slip_step", "d", O},  // Σ|u_t|h over the critical contacts in the last step
    {"sigma_xx", "Pa", O},
    {"sigma_yy", "Pa", O},
    {"sigma_xy", "Pa", O},
    {"sigma_n", "Pa", O},
    {"sigma_t", "Pa", O},
    {"stress_ratio", "-", O},
    {"psi", "deg", O, true},
    {"sigma_xx_win", "Pa", O},  // the window stress: grains away from walls, floor, surface
    {"sigma_yy_win", "Pa", O},
    {"sigma_xy_win", "Pa", O},
    {"sigma_n_win", "Pa", O},
    {"sigma_t_win", "Pa", O},
    {"stress_ratio_win", "-", O},
    {"psi_win", "deg", O, true},
    {"volume_win", "m^2", O},
    {"fabric_xx", "-", O},
    {"fabric_yy", "-", O},
    {"fabric_xy", "-", O},
    {"lambda", "-", O},
    {"phi", "deg", O, true},
    {"strong_fraction", "-", O},
    {"stress_ratio_s", "-", O},
    {"psi_s", "deg", O, true},
    {"phi_s", "deg", O, true},
    {"lambda_s", "-", O},
    {"stress_ratio_w", "-", O},
    {"psi_w", "deg", O, true},
    {"phi_w", "deg", O, true},
    {"lambda_w", "-", O},
    {"volume", "m^2", O},
    {"eps_v", "-", O},
    {"c_window", "-", O},
    {"ek", "-", O},  // per grain, in units of m̄ |g| d̄
    {"z", "-", O},
    {"z_norattlers", "-", O},
    {"wall_bottom_fx", "N/m", O},
    {"wall_bottom_fy", "N/m", O},
    {"wall_left_fx", "N/m", O},
    {"wall_left_fy", "N/m", O},
    {"wall_right_fx", "N/m", O},
    {"wall_right_fy", "N/m", O},
    {"sweeps", "-", S},
    {"converged", "-", S},  // 1 or 0
    {"max_overlap", "d", S},
    {"open", "-", S},
    {"stick", "-", S},
    {"slide", "-", S},
}};

}  // namespace

std::span<const SeriesColumn> series_columns() {
  return kColumns;
}

std::vector<std::string> column_names(ColumnKind kind) {
  std::vector<std::string> names;
  for (const SeriesColumn& c : kColumns)
    if (c.kind == kind) names.emplace_back(c.name);
  return names;
}

std::vector<std::string> column_names() {
  std::vector<std::string> names;
  for (const SeriesColumn& c : kColumns) names.emplace_back(c.name);
  return names;
}

std::string_view column_kind_name(ColumnKind kind) {
  switch (kind) {
    case ColumnKind::index:
      return "index";
    case ColumnKind::observable:
      return "observable";
    case ColumnKind::solver:
      return "solver";
  }
  return "?";
}

ColumnRow::ColumnRow(ColumnKind kind) {
  for (const SeriesColumn& c : kColumns)
    if (c.kind == kind) names_.push_back(c.name);
  values_.reserve(names_.size());
}

void ColumnRow::put(std::string_view name, double value) {
  if (values_.size() >= names_.size() || names_[values_.size()] != name)
    throw std::logic_error("series column out of order: " + std::string(name));
  values_.push_back(value);
}

std::vector<double> ColumnRow::take() {
  if (values_.size() != names_.size())
    throw std::logic_error("series row incomplete: " + std::to_string(values_.size()) + " of " +
                           std::to_string(names_.size()) + " columns");
  return std::move(values_);
}

}  // namespace unjam
