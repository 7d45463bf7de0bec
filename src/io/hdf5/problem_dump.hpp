// Dump of one step's contact problem (SPEC §2.4) to HDF5, so a hard step can be solved again in
// a test or a benchmark. Layout (little-endian):
//   /          attributes format = "unjam-contact-problem", version, h [s], overlap_recovery [-],
//                         overlap_slop [m]
//   /bodies    vx, vy [m/s], w [rad/s], inv_m [1/kg] (disks then walls)
//   /contacts  every Contact field (contact_table_hdf5.hpp): frames, gaps, W blocks, μ, impulses
// The file starts with unjam's header (hdf5_header.hpp). The round trip is bit-exact; the file
// is written atomically.
#pragma once

#include <filesystem>

#include "contact_problem.hpp"
#include "hdf5_file.hpp"

namespace unjam {

void write_contact_problem(const std::filesystem::path& path, const ContactProblem& problem);
// Refuses a file without unjam's header unless `mode` says otherwise (hdf5_rehash.hpp).
ContactProblem read_contact_problem(const std::filesystem::path& path,
                                    Hdf5Open mode = Hdf5Open::checked);

}  // namespace unjam
