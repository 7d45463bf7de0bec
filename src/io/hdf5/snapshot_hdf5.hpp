// Snapshot of a World in HDF5, for analysis (h5py) and as the pile file of a deposited pile.
// Layout (all little-endian):
//   /            attributes format = "unjam-snapshot", version, h [s], box_length [m],
//                gravity [m/s²], tilt_deg [°], step, time [s]
//   /disks       x, y [m], phi [rad], vx, vy [m/s], w [rad/s], r [m], m [kg/m], inv_m, inv_i
//   /contacts    every Contact field (contact_table_hdf5.hpp), impulses and status included
//   /forces      N = rn/h, T = rt/h [N/m], mobilisation = |T|/(μN) [-] (derived, not read back)
//   /run/state   (snapshots written by a run only) the run's position in its protocol, opaque
//                bytes of the run layer, for `pile.start = "continue"`
// Every dataset has a string attribute `unit`; the root's attribute `units` lists the root's.
// docs/hdf5.md describes every object.
// The file starts with unjam's 512-byte header (length, CRC-32: hdf5_header.hpp), checked before
// libhdf5 parses it. The file is written atomically; reading it gives back the World bit for bit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "hdf5_file.hpp"
#include "world.hpp"

namespace unjam {

struct Snapshot {
  World world;
  double h = 0;                         // time step of the run that wrote it [s]
  std::vector<std::uint8_t> run_state;  // /run/state; empty for a pile or a world saved alone
};

// Throws IoError on failure (and leaves any older file at `path` untouched), std::invalid_argument
// unless h > 0.
void write_snapshot(const std::filesystem::path& path, const World& world, double h,
                    std::span<const std::uint8_t> run_state = {});
// Refuses a file without unjam's header unless `mode` says otherwise (hdf5_rehash.hpp).
Snapshot read_snapshot(const std::filesystem::path& path, Hdf5Open mode = Hdf5Open::checked);

}  // namespace unjam
