// ParaView output: one VTK XML PolyData file (.vtp, ASCII) per snapshot and a .pvd collection
// listing them with their timestep.
//
// Points are the disk centres (0..N−1) followed by one foot point per wall contact (the
// projection of the disk centre on the wall). Point data: radius [m], velocity (vx, vy, 0)
// [m/s], angular_velocity [rad/s], body (disk index, or the wall's body number at a foot point;
// foot points have radius, velocity and angular velocity 0). Contacts are lines, disk a → disk b
// or foot point → disk, with cell data N = rn/h, T = rt/h [N/m], mobilisation |T|/(μN) [-] and
// status (0 open, 1 stick, 2 slide). Field data: TimeValue [s], tilt_deg [°], step.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "world.hpp"

namespace unjam {

// Writes `world` at time step h > 0 [s] to `path` (atomically; IoError on failure).
void write_vtp(const std::filesystem::path& path, const World& world, double h);

struct PvdEntry {
  double timestep = 0;  // the value ParaView shows as time: θ_g [°] or t [s], as the run chooses
  std::string file;     // the .vtp, relative to the .pvd's directory
};

// Writes the collection of `entries` to `path` (atomically, the whole list each time).
void write_pvd(const std::filesystem::path& path, std::span<const PvdEntry> entries);

}  // namespace unjam
