// The columns of series.csv, written once: name, unit and kind of each, in file order. The
// sample row (measure_sample), the run's index and solver columns, `unjam columns --json` and
// python/unjam all take their names from this table. Formulas: docs/observables.md.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace unjam {

enum class ColumnKind {
  index,       // the protocol state of a sample: step, time, θ_g and the labels
  observable,  // measured from the state (measure_sample)
  solver,      // statistics of the step's contact solve
};

struct SeriesColumn {
  std::string_view name;
  std::string_view unit;  // "deg", "s", "Pa", "m^2", "N/m", "d" (mean diameters), "-"
  ColumnKind kind;
  bool axial = false;  // the direction of an axis, defined modulo 180° in (−90°, 90°]
};

// Every column, index columns first, then the observables, then the solver's.
std::span<const SeriesColumn> series_columns();
// The names of the columns of one kind, in order; of all of them without a kind.
std::vector<std::string> column_names(ColumnKind kind);
std::vector<std::string> column_names();
std::string_view column_kind_name(ColumnKind kind);  // "index", "observable", "solver"

// The values of the columns of one kind, appended in table order: each value is put with its
// column's name, checked against the table, so the names and the values cannot drift apart.
class ColumnRow {
 public:
  explicit ColumnRow(ColumnKind kind);
  void put(std::string_view name, double value);
  // The values; throws std::logic_error when a column was left out.
  std::vector<double> take();

 private:
  std::vector<std::string_view> names_;
  std::vector<double> values_;
};

}  // namespace unjam
