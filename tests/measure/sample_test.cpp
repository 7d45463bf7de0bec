#include "sample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "coordination.hpp"
#include "critical_fraction.hpp"
#include "measure_scenes.hpp"
#include "series_columns.hpp"
#include "static_scenes.hpp"
#include "stress.hpp"

namespace unjam {
namespace {

double column(const std::vector<double>& row, const std::string& name) {
  const std::vector<std::string> names = column_names(ColumnKind::observable);
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return row[k];
  ADD_FAILURE() << "no column " << name;
  return std::nan("");
}

// The column names the Python side reads, in this order (the interface of the brief).
TEST(Sample, ColumnNamesAreTheAgreedOnesInOrder) {
  const std::vector<std::string> expected = {"theta",
                                             "surface_slope",
                                             "nu",
                                             "nu_wall",
                                             "rc",
                                             "slip_mean",
                                             "slip_max",
                                             "slip_step",
                                             "sigma_xx",
                                             "sigma_yy",
                                             "sigma_xy",
                                             "sigma_n",
                                             "sigma_t",
                                             "stress_ratio",
                                             "psi",
                                             "sigma_xx_win",
                                             "sigma_yy_win",
                                             "sigma_xy_win",
                                             "sigma_n_win",
                                             "sigma_t_win",
                                             "stress_ratio_win",
                                             "psi_win",
                                             "volume_win",
                                             "fabric_xx",
                                             "fabric_yy",
                                             "fabric_xy",
                                             "lambda",
                                             "phi",
                                             "strong_fraction",
                                             "stress_ratio_s",
                                             "psi_s",
                                             "phi_s",
                                             "lambda_s",
                                             "stress_ratio_w",
                                             "psi_w",
                                             "phi_w",
                                             "lambda_w",
                                             "volume",
                                             "eps_v",
                                             "c_window",
                                             "ek",
                                             "z",
                                             "z_norattlers",
                                             "wall_bottom_fx",
                                             "wall_bottom_fy",
                                             "wall_left_fx",
                                             "wall_left_fy",
                                             "wall_right_fx",
                                             "wall_right_fy"};
  EXPECT_EQ(column_names(ColumnKind::observable), expected);
}

// A row of the static two-layer pile: its size, θ = θ_g − surface slope, V and ε_V against a
// reference, and the values of the single observables (the row must not re-derive them).
TEST(Sample, RowHoldsTheObservablesOfTheState) {
  World w = test::two_layer_pile(12.0, test::kH);
  const MeasureSettings s;
  const std::vector<double> row = measure_sample(w, test::kH, s, {});
  ASSERT_EQ(row.size(), column_names(ColumnKind::observable).size());
  const FreeSurface surface = free_surface(w.disks, w.box, s);
  const double volume = pile_volume(surface, w.box);
  EXPECT_DOUBLE_EQ(column(row, "theta"), 12.0 - surface.slope_deg);
  EXPECT_DOUBLE_EQ(column(row, "surface_slope"), surface.slope_deg);
  EXPECT_DOUBLE_EQ(column(row, "volume"), volume);
  EXPECT_EQ(column(row, "eps_v"), 0.0);  // no V0
  EXPECT_DOUBLE_EQ(column(measure_sample(w, test::kH, s, {0.5 * volume}), "eps_v"), 1.0);
  EXPECT_DOUBLE_EQ(column(row, "z"), coordination_number(w));
  EXPECT_DOUBLE_EQ(column(row, "nu"), critical_fraction(w));
  const Tensor2 sigma = love_weber_stress(w, test::kH, volume);
  EXPECT_DOUBLE_EQ(column(row, "sigma_yy"), sigma.yy);
  EXPECT_DOUBLE_EQ(column(row, "stress_ratio"),
                   surface_stress(sigma, surface_normal(surface)).ratio);
  const auto walls = wall_forces(w, test::kH);
  EXPECT_DOUBLE_EQ(column(row, "wall_right_fx"), walls[static_cast<int>(Wall::right)].x);
  EXPECT_DOUBLE_EQ(column(row, "wall_bottom_fy"), walls[static_cast<int>(Wall::bottom)].y);
  EXPECT_EQ(column(row, "ek"), 0.0);  // at rest
}

// The window columns: at margin 0 the window is the whole pile (every centre lies below its
// bin's top), so they repeat the pile's stress columns to rounding (the window's area is summed
// bin by bin: 1e-12 relative); a margin that leaves no grain (5 d̄ from each wall of this
// 4.5 d̄ box) gives NaN stresses and a zero area, not a zero stress that would read as a value.
TEST(Sample, WindowColumnsAreThePilesAtMarginZeroAndNaNWhenEmpty) {
  const World w = test::two_layer_pile(12.0, test::kH);
  MeasureSettings s;
  s.window_margin = 0;
  const std::vector<double> row = measure_sample(w, test::kH, s, {});
  for (const std::string name : {"sigma_xx", "sigma_yy", "sigma_xy", "sigma_n", "sigma_t",
                                 "stress_ratio", "psi", "volume"}) {
    SCOPED_TRACE(name);
    const double pile = column(row, name);
    EXPECT_NEAR(column(row, name + "_win"), pile, 1e-12 * std::abs(pile));
  }
  s.window_margin = 5;
  const std::vector<double> empty = measure_sample(w, test::kH, s, {});
  for (const std::string name : {"sigma_xx_win", "sigma_yy_win", "sigma_xy_win", "sigma_n_win",
                                 "sigma_t_win", "stress_ratio_win", "psi_win"})
    EXPECT_TRUE(std::isnan(column(empty, name))) << name;
  EXPECT_EQ(column(empty, "volume_win"), 0.0);
}

}  // namespace
}  // namespace unjam
