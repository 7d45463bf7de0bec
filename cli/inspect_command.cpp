// unjam inspect DIR: what a run is, how far it got, its key numbers.
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "inspect_ensemble.hpp"
#include "run_config.hpp"
#include "run_paths.hpp"

namespace unjam::cli {
namespace {

std::string read_text(const std::filesystem::path& p) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(p);
  return std::string(bytes.begin(), bytes.end());
}

// The last data row of series.csv, as "column = value" lines for a few key columns.
void print_last_sample(const std::filesystem::path& series) {
  std::ifstream in(series);
  std::string header, line, last;
  std::getline(in, header);
  std::size_t rows = 0;
  while (std::getline(in, line))
    if (!line.empty()) {
      last = line;
      ++rows;
    }
  fmt::print("samples     {}\n", rows);
  if (rows == 0) return;
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  for (std::stringstream v(last); std::getline(v, line, ',');) values.push_back(line);
  for (std::size_t k = 0; k < names.size() && k < values.size(); ++k)
    for (const char* key : {"step", "theta_g", "theta", "nu", "stress_ratio", "z", "ek", "sweeps"})
      if (names[k] == key) fmt::print("  last {:<12} {}\n", key, values[k]);
}

}  // namespace

void add_inspect_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "what a run or an ensemble is, how far it got, its key numbers");
  cmd->add_option("DIR", *dir, "run, ensemble or reproduce directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->callback([dir] {
    if (is_ensemble_dir(*dir)) return inspect_ensemble(*dir);
    const RunPaths paths(*dir);
    const RunConfig config = load_config(paths.config());
    fmt::print("run         {}\n", paths.dir.string());
    fmt::print("name        {}\nprotocol    {}\n", config.name,
               preset_name(config.protocol.preset));
    fmt::print("pile        {}\n", config.pile_file.empty()
                                       ? fmt::format("deposited: {} disks, seed {}",
                                                     config.pile.disks, config.pile.seed)
                                       : config.pile_file);
    fmt::print("checkpoint  {}\n", std::filesystem::exists(paths.checkpoints()) ? "yes" : "no");
    if (std::filesystem::exists(paths.series())) print_last_sample(paths.series());
    if (std::filesystem::exists(paths.summary()))
      fmt::print("summary\n{}", read_text(paths.summary()));
    else
      fmt::print("summary     none (not finished)\n");
  });
}

}  // namespace unjam::cli
