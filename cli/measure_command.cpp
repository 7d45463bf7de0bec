// unjam measure SNAPSHOT: every observable of a saved snapshot.
#include <fmt/core.h>

#include "commands.hpp"
#include "run_config.hpp"
#include "sample.hpp"
#include "series_columns.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam::cli {

void add_measure_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto config_file = std::make_shared<std::string>();
  auto csv = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("measure", "every observable (SPEC §5) of a snapshot (.h5)");
  cmd->add_option("SNAPSHOT", *file, "snapshot or pile file (HDF5)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--config", *config_file, "take the [measure] settings from this configuration");
  cmd->add_flag("--csv", *csv, "print a header line and a value line instead of name = value");
  cmd->callback([file, config_file, csv] {
    const Snapshot snap = read_snapshot(*file);
    const MeasureSettings settings =
        config_file->empty() ? MeasureSettings{} : load_config(*config_file).measure;
    const std::vector<std::string> names = column_names(ColumnKind::observable);
    const std::vector<double> values = measure_sample(snap.world, snap.h, settings, {});
    if (*csv) {
      for (std::size_t k = 0; k < names.size(); ++k) fmt::print("{}{}", k ? "," : "", names[k]);
      fmt::print("\n");
      for (std::size_t k = 0; k < values.size(); ++k)
        fmt::print("{}{:.17g}", k ? "," : "", values[k]);
      fmt::print("\n");
      return;
    }
    for (std::size_t k = 0; k < names.size(); ++k)
      fmt::print("{:<16} {:.10g}\n", names[k], values[k]);
  });
}

}  // namespace unjam::cli
