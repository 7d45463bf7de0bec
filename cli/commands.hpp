// The subcommands of the `unjam` program, each registering itself on the CLI11 app.
#pragma once

#include <CLI/CLI.hpp>

namespace unjam::cli {

// Exit codes: 0 done, 1 failure, 2 bad input (configuration, arguments), 75 interrupted and
// resumable (unjam resume DIR).
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
// The most runs at once (--jobs): each is a process and a thread; more fail to start.
constexpr int kMaxJobs = 256;

void add_config_command(CLI::App& app);
void add_run_commands(CLI::App& app);  // deposit, run, resume
void add_inspect_command(CLI::App& app);
void add_measure_command(CLI::App& app);
void add_ensemble_commands(CLI::App& app);  // ensemble, reproduce
void add_columns_command(CLI::App& app);
void add_convert_command(CLI::App& app);  // piles to and from CSV, LAMMPS, HDF5
void add_movie_command(CLI::App& app);    // a run's snapshots as an MP4 (ffmpeg)

}  // namespace unjam::cli
