// unjam ensemble | reproduce: many runs, on this machine (--jobs) or over MPI ranks (mpirun).
#include <fmt/core.h>
#include <mpi.h>
#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>

#include "child_process.hpp"
#include "commands.hpp"
#include "config_limits.hpp"
#include "ensemble.hpp"
#include "interrupt.hpp"
#include "protocol_catalogue.hpp"
#include "run_lock.hpp"

#ifndef UNJAM_PYTHON_DIR
#define UNJAM_PYTHON_DIR ""
#endif

namespace unjam::cli {
namespace {

// MPI is initialised only when the program was started by an MPI launcher, so the same binary
// runs alone on a laptop and as P ranks on a cluster.
class MpiSession {
 public:
  MpiSession() {
    if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE")) return;
    MPI_Init(nullptr, nullptr);
    active_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() {
    if (active_) MPI_Finalize();
  }
  void barrier() const {
    if (active_) MPI_Barrier(MPI_COMM_WORLD);
  }
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

std::filesystem::path self_program() {
  return std::filesystem::read_symlink("/proc/self/exe");
}

// The aggregation or report of the ensemble in `dir`, by Debian's Python and python/unjam.
// The source tree's python/ when it is there; else (an installed program) Python's own path,
// where `cmake --install` put the package.
int run_python(const char* module, const std::string& dir) {
  const bool source_tree = std::filesystem::is_directory(UNJAM_PYTHON_DIR "/unjam");
  const char* inherited = std::getenv("PYTHONPATH");
  const std::string path = std::string("PYTHONPATH=") + (source_tree ? UNJAM_PYTHON_DIR
                                                         : inherited ? inherited
                                                                     : "");
  fmt::print("{} /usr/bin/python3 -m {} {}\n", path, module, dir);
  return run_process({"/usr/bin/python3", "-m", module, dir}, {path}) == 0 ? 0 : kExitFailure;
}

int run_and_report(const EnsembleSpec& spec, const std::string& dir, int jobs, bool force,
                   const char* python_module) {
  MpiSession mpi;
  EnsembleOptions o{jobs, mpi.rank(), mpi.size(), force, true, self_program()};
  prepare_ensemble(spec, dir, o);
  // Rank 0 holds the ensemble's lock for everyone: a second ensemble on DIR is refused.
  std::optional<DirectoryLock> lock;
  if (mpi.rank() == 0) lock.emplace(dir, "ensemble");
  mpi.barrier();
  install_interrupt_handlers();
  EnsembleOutcome out;
  std::exception_ptr failure;
  try {
    out = run_ensemble(spec, dir, o);
  } catch (...) {
    failure = std::current_exception();
  }
  // Every rank reaches the barrier, interrupted, failed or not: the others wait there.
  mpi.barrier();
  if (failure) std::rethrow_exception(failure);
  fmt::print("rank {}/{}: {} runs completed, {} already complete{}\n", mpi.rank(), mpi.size(),
             out.completed, out.skipped,
             out.interrupted ? ", interrupted (resubmit to continue)" : "");
  if (out.interrupted) return kExitResumable;
  if (mpi.rank() != 0) return 0;
  return run_python(python_module, dir);
}

}  // namespace

void add_ensemble_commands(CLI::App& app) {
  {
    struct Args {
      std::string file, out;
      int jobs = 1;
      bool force = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("ensemble", "run K piles x protocols, then aggregate them");
    cmd->add_option("CONFIG", a->file, "ensemble file (base, piles, master_seed, protocols)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", a->out,
                    "ensemble directory (default: CONFIG's name without .toml)");
    cmd->add_option("-j,--jobs", a->jobs, "runs at once on this machine")
        ->check(CLI::Range(1, kMaxJobs));
    cmd->add_flag("--force", a->force,
                  "accept an ensemble directory made from another specification");
    cmd->callback([a] {
      const EnsembleSpec spec = load_ensemble_spec(a->file);
      const std::string dir =
          a->out.empty() ? std::filesystem::path(a->file).stem().string() : a->out;
      std::exit(run_and_report(spec, dir, a->jobs, a->force, "unjam.aggregate"));
    });
  }
  {
    struct Args {
      std::string preset = "quick", out;
      int piles = 0, jobs = 1;
      bool force = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "reproduce", "the paper's numerical experiment: piles, all protocols, Figs. 2-15, report");
    cmd->add_option("--preset", a->preset, "quick | paper (or any run preset)");
    cmd->add_option("--piles", a->piles, "number of piles (default: quick 8, paper 50)")
        ->check(CLI::Range(1, kMaxPiles));
    cmd->add_option("-j,--jobs", a->jobs, "runs at once on this machine")
        ->check(CLI::Range(1, kMaxJobs));
    cmd->add_option("-o,--output", a->out, "ensemble directory (default: reproduce-PRESET)");
    cmd->add_flag("--force", a->force,
                  "accept an ensemble directory made from another specification");
    cmd->callback([a] {
      EnsembleSpec spec;
      spec.base = a->preset;
      spec.piles = a->piles > 0 ? a->piles : (a->preset == "paper" ? 50 : 8);
      spec.protocols = standard_protocol_names();
      ensemble_base_config(spec);
      const std::string dir = a->out.empty() ? "reproduce-" + a->preset : a->out;
      std::exit(run_and_report(spec, dir, a->jobs, a->force, "unjam.report"));
    });
  }
}

}  // namespace unjam::cli
