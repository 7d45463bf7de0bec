#include "hdf5_rehash.hpp"

#include <fmt/format.h>

#include "atomic_file.hpp"
#include "hdf5_file.hpp"
#include "hdf5_header.hpp"
#include "problem_dump.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam {
namespace {

std::string format_attribute(const std::filesystem::path& path) {
  const Hdf5Session session;
  const Hdf5Location file = Hdf5Location::open_file(path, Hdf5Open::accept_legacy);
  if (!file.has_attribute("format"))
    throw IoError(fmt::format("{}: no `format` attribute: not an unjam file", path.string()));
  return file.string_attribute("format");
}

}  // namespace

RehashOutcome rehash_hdf5_file(const std::filesystem::path& path) {
  const Hdf5HeaderCheck header = inspect_hdf5_image(read_file_bytes(path), path.string());
  if (header.state == Hdf5HeaderState::valid) return RehashOutcome::already_valid;
  if (header.state == Hdf5HeaderState::invalid) throw IoError(header.reason);
  const std::string format = format_attribute(path);
  if (format == "unjam-snapshot") {
    const Snapshot s = read_snapshot(path, Hdf5Open::accept_legacy);
    write_snapshot(path, s.world, s.h, s.run_state);
  } else if (format == "unjam-contact-problem") {
    write_contact_problem(path, read_contact_problem(path, Hdf5Open::accept_legacy));
  } else {
    throw IoError(
        fmt::format("{}: format \"{}\" is neither an unjam snapshot nor a contact problem",
                    path.string(), format));
  }
  return RehashOutcome::rehashed;
}

}  // namespace unjam
