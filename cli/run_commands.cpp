// unjam config | deposit | run | resume.
#include <fmt/core.h>

#include <cmath>
#include <fstream>

#include "checkpoint.hpp"
#include "commands.hpp"
#include "config_paths.hpp"
#include "interrupt.hpp"
#include "run.hpp"
#include "run_paths.hpp"

namespace unjam::cli {
namespace {

[[noreturn]] void exit_with(const RunOutcome& outcome) {
  switch (outcome.status) {
    case RunStatus::already_complete:
      fmt::print(stderr, "already complete: nothing to do\n");
      std::exit(0);
    case RunStatus::interrupted:
      fmt::print(stderr, "interrupted at step {}: resume with `unjam resume DIR`\n", outcome.steps);
      std::exit(kExitResumable);
    case RunStatus::complete:
      fmt::print("complete: {} steps, hash {:016x}", outcome.steps, outcome.hash);
      if (!std::isnan(outcome.theta_a)) fmt::print(", θa {:.3f}°", outcome.theta_a);
      if (!std::isnan(outcome.theta_r)) fmt::print(", θr {:.3f}°", outcome.theta_r);
      if (outcome.unconverged_steps)
        fmt::print(", {} unconverged steps", outcome.unconverged_steps);
      fmt::print("\n");
      std::exit(0);
  }
  std::exit(kExitFailure);
}

// A new run that fails before it has anything to resume from (no checkpoint, no sample after
// the first) leaves no directory behind: nothing in it is worth keeping but the error message.
RunOutcome execute_new_run(const std::filesystem::path& dir, const RunOptions& options) {
  try {
    return execute_run(dir, options);
  } catch (...) {
    const RunPaths paths(dir);
    std::ifstream series(paths.series());
    int lines = 0;
    for (std::string line; lines < 3 && std::getline(series, line);) ++lines;
    if (!has_checkpoint(paths.checkpoints()) && lines <= 2) std::filesystem::remove_all(dir);
    throw;
  }
}

struct RunArgs {
  std::string config, out;
  bool force = false, quiet = false;
};

void add_run_like(CLI::App& app, const char* name, const char* help, bool deposit_only) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("CONFIG", args->config, "run configuration (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->out, "run directory (default: runs/NAME)");
  cmd->add_flag("--force", args->force, "replace an existing run directory");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress or warnings on the terminal");
  cmd->callback([args, deposit_only] {
    RunConfig config = load_config(args->config);
    if (deposit_only) {
      config.protocol.preset = ProtocolPreset::deposit;
      config.pile_file.clear();
    }
    resolve_config_paths(config, args->config);
    check_referenced_files(config, args->config);
    const std::string dir = args->out.empty() ? "runs/" + config.name : args->out;
    const RunOptions options{args->force, args->quiet};
    install_interrupt_handlers();  // before any write: SIGXFSZ ignored, signals held
    create_run(config, dir, options);
    exit_with(execute_new_run(dir, options));
  });
}

}  // namespace

void add_config_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("config", "print or check a configuration");
  auto defaults = std::make_shared<bool>(false);
  auto check = std::make_shared<std::string>();
  cmd->add_flag("--defaults", *defaults, "print the complete default configuration, with comments");
  cmd->add_option("--check", *check,
                  "check a configuration file and the files it names; print it resolved");
  cmd->callback([defaults, check] {
    if (*defaults) fmt::print("{}", default_config_toml());
    if (!check->empty()) {
      RunConfig config = load_config(*check);
      resolve_config_paths(config, *check);
      check_referenced_files(config, *check);
      fmt::print("{}", resolved_config_toml(config));
    }
    if (!*defaults && check->empty()) throw CLI::CallForHelp();
  });
}

void add_run_commands(CLI::App& app) {
  add_run_like(app, "deposit", "deposit a pile (SPEC §3): DIR/pile.h5 is its final state", true);
  add_run_like(app, "run", "run a configuration: deposit or load the pile, then its protocol",
               false);
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto accept = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("resume", "continue an interrupted run from its checkpoint");
  cmd->add_option("DIR", *dir, "run directory")->required()->check(CLI::ExistingDirectory);
  cmd->add_flag("-q,--quiet", *quiet, "no progress or warnings on the terminal");
  cmd->add_flag("--accept-changed-config", *accept,
                "continue although config.toml changed since the run began");
  cmd->callback([dir, quiet, accept] {
    install_interrupt_handlers();
    exit_with(execute_run(*dir, RunOptions{false, *quiet, *accept}));
  });
}

}  // namespace unjam::cli
