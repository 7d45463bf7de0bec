// ParaView output: per snapshot a multiblock file STEM.vtm of three VTK XML PolyData blocks in
// STEM/, binary (appended raw data, each array compressed by zlib, UInt64 headers), and a .pvd
// collection listing the .vtm files with their time.
//
//   disks.vtp          one vertex per disk: id, radius [m], velocity (vx, vy, 0) [m/s], speed
//                      [m/s], angular_velocity [rad/s]
//   contacts.vtp       grain–grain contacts, lines from disk a to disk b (points: the N disk
//                      centres, so a point's index is the disk id)
//   wall_contacts.vtp  grain–wall contacts, lines from the foot of the perpendicular on the wall
//                      to the disk centre (two points per contact)
//
// Contact cell data: id (index in the world's contact list), a, b (bodies: disks 0..N−1, wall w
// is N + w), wall (−1, or 0 bottom, 1 left, 2 right), N = rn/h and T = rt/h [N/m], mobilisation
// |T|/(μN) [-], status (0 open, 1 stick, 2 slide), the accumulated slips slip and slip_total
// [m] (contact_slip.hpp), normal n (from a to b) [-] and force N n + T t [N/m] as 3-vectors.
// Field data of every block: TimeValue [s], theta_g [°], step.
//
// Frames: "box" (default) draws the box upright with gravity tilted by θ_g, as the simulation
// computes it; "lab" rotates positions and vectors by −θ_g about the box's bottom-left corner,
// so gravity points down the screen and the pile is drawn tilted.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "world.hpp"

namespace unjam {

struct VtkOptions {
  bool lab_frame = false;  // draw the pile tilted by θ_g (gravity down the screen)
};

// Writes `world` at time step h > 0 [s]: `vtm` and the directory of its blocks beside it (its
// stem), each file atomically; IoError on failure.
void write_vtk_snapshot(const std::filesystem::path& vtm, const World& world, double h,
                        const VtkOptions& options = {});

struct PvdEntry {
  double timestep = 0;  // the value ParaView shows as time: θ_g [°] or t [s], as the run chooses
  std::string file;     // the .vtm (or .vtp), relative to the .pvd's directory
};

// Writes the collection of `entries` to `path` (atomically, the whole list each time).
void write_pvd(const std::filesystem::path& path, std::span<const PvdEntry> entries);

}  // namespace unjam
