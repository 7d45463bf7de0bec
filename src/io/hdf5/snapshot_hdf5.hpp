// Snapshot of a World in HDF5, for analysis (h5py) and as the pile file of a deposited pile.
// Layout (all little-endian):
//   /            attributes format = "unjam-snapshot", version, h [s], box_length [m],
//                gravity [m/s²], tilt_deg [°], step, time [s]
//   /disks       x, y [m], phi [rad], vx, vy [m/s], w [rad/s], r [m], m [kg/m], inv_m, inv_i
//   /contacts    every Contact field (contact_table_hdf5.hpp), impulses and status included
//   /forces      N = rn/h, T = rt/h [N/m], mobilisation = |T|/(μN) [-] (derived, not read back)
// The file is written atomically; reading it gives back the World bit for bit.
#pragma once

#include <filesystem>

#include "world.hpp"

namespace unjam {

struct Snapshot {
  World world;
  double h = 0;  // time step of the run that wrote it [s]
};

// Throws IoError on failure (and leaves any older file at `path` untouched), std::invalid_argument
// unless h > 0.
void write_snapshot(const std::filesystem::path& path, const World& world, double h);
Snapshot read_snapshot(const std::filesystem::path& path);

}  // namespace unjam
