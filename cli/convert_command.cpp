// unjam convert IN OUT: a pile between unjam's HDF5 snapshot, CSV and LAMMPS data files, and the
// contact network of a snapshot as CSV (docs/exchange.md); `unjam convert --rehash FILE...` adds
// unjam's checksum header to HDF5 files written without it (docs/hdf5.md).
#include <fmt/core.h>

#include <optional>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "hdf5_rehash.hpp"
#include "one_line.hpp"
#include "pile_exchange.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam::cli {
namespace {

enum class Format { hdf5, csv, lammps };

Format format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".h5" || ext == ".hdf5") return Format::hdf5;
  if (ext == ".csv") return Format::csv;
  if (ext == ".data" || ext == ".lmp" || ext == ".lammps") return Format::lammps;
  throw PileError(path + ": unknown format (.h5, .csv, or LAMMPS .data/.lmp)");
}

struct ConvertArgs {
  std::string in, out, contacts;
  double box_length = 0, density = 2600.0, h = 0;
  std::vector<std::string> rehash;
};

// Every file is tried; each failure is one line, and the command fails if any did.
void rehash_files(const std::vector<std::string>& files) {
  std::size_t failed = 0;
  for (const std::string& f : files) {
    try {
      const RehashOutcome done = rehash_hdf5_file(f);
      fmt::print("{}: {}\n", one_line(f),
                 done == RehashOutcome::rehashed ? "validated, checksum header added"
                                                 : "checksum header already valid, unchanged");
    } catch (const IoError& e) {
      fmt::print(stderr, "error: {}\n", one_line(e.what()));
      ++failed;
    }
  }
  if (failed > 0)
    throw IoError(fmt::format("{} of {} files not rehashed (above)", failed, files.size()));
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto a = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand(
      "convert", "convert a pile between .h5 (snapshot), .csv (x,y,r) and LAMMPS .data files");
  cmd->add_option("IN", a->in, "pile file: .h5, .csv or .data/.lmp")->check(CLI::ExistingFile);
  cmd->add_option("OUT", a->out, "pile file to write: .h5, .csv or .data/.lmp");
  cmd->add_option("--box-length", a->box_length, "CSV input: box length L [m] (else its comment)");
  cmd->add_option("--density", a->density, "CSV input without an m column: rho [kg/m^3]");
  cmd->add_option("--h", a->h,
                  "time step [s] for forces and .h5 output (default: the snapshot's, else 2e-4)");
  cmd->add_option("--contacts", a->contacts, "also write the contact network as CSV");
  cmd->add_option("--rehash", a->rehash,
                  "validate HDF5 files written without unjam's checksum header and add it "
                  "(in place; no IN/OUT)")
      ->expected(1, -1)
      ->check(CLI::ExistingFile);
  cmd->callback([a] {
    if (!a->rehash.empty()) {
      if (!a->in.empty()) throw CLI::ValidationError("--rehash", "takes the files, without IN");
      return rehash_files(a->rehash);
    }
    if (a->in.empty()) throw CLI::RequiredError("IN");
    const std::optional<double> length =
        a->box_length > 0 ? std::optional<double>(a->box_length) : std::nullopt;
    World world;
    double h = 2e-4;
    switch (format_of(a->in)) {
      case Format::hdf5: {
        Snapshot s = read_snapshot(a->in);
        world = std::move(s.world);
        h = s.h;
        break;
      }
      case Format::csv:
        world = read_pile_csv(a->in, length, a->density);
        break;
      case Format::lammps:
        world = read_lammps_data(a->in);
        break;
    }
    if (a->h > 0) h = a->h;
    if (a->out.empty() && a->contacts.empty()) throw CLI::CallForHelp();
    if (!a->out.empty()) switch (format_of(a->out)) {
        case Format::hdf5:
          write_snapshot(a->out, world, h);
          break;
        case Format::csv:
          write_pile_csv(a->out, world);
          break;
        case Format::lammps:
          write_lammps_data(a->out, world);
          break;
      }
    if (!a->contacts.empty()) write_contacts_csv(a->contacts, world, h);
    fmt::print("{} disks, {} contacts, box {} m\n", world.disks.size(), world.contacts.size(),
               world.box.length);
  });
}

}  // namespace unjam::cli
