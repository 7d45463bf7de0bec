// Piles from and to other codes: a World built from plain arrays (checked), CSV pile files,
// LAMMPS data files (atom_style sphere, 2D) and the contact network as CSV. docs/exchange.md
// gives the formats; every value is SI and written in its shortest round-trip form, so
// import → export → import → export gives the same bytes.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "world.hpp"

namespace unjam {

// A pile that cannot be a World: what() is one line naming the file (if any), the disk and the
// reason, e.g. "pile.csv:5: disk 3: radius -0.001 m is not > 0".
class PileError : public std::runtime_error {
 public:
  explicit PileError(const std::string& what) : std::runtime_error(what) {}
};

// The grains of a pile as arrays, SI units, box frame (floor y = 0, walls x = 0 and x = L).
// x, y, r are required; an empty optional array means its default (at rest, phi = 0, and
// m = ρπr² from the density).
struct PileArrays {
  std::vector<double> x, y, r;    // centre [m], radius [m]
  std::vector<double> vx, vy, w;  // velocities [m/s], [rad/s]; empty = 0
  std::vector<double> phi;        // rotation [rad]; empty = 0
  std::vector<double> m;          // mass per unit thickness [kg/m]; empty = ρπr²
  double box_length = 0;          // L [m]
  double density = 2600.0;        // ρ [kg/m³], used when m is empty
  double gravity = 9.81;          // |g| [m/s²]
};

// Checks and builds: equal lengths, finite values, r > 0, m > 0, L > 0, every disk inside the
// box (at most 1e-6 r across a wall) and L > 2 r_max. Throws PileError.
World world_from_arrays(const PileArrays& pile, const std::string& where = "");

// The arrays of a world (the inverse of world_from_arrays, velocities and masses included).
PileArrays pile_arrays(const World& world);

// CSV pile: optional "# box_length = L" and other '#' comment lines, a header naming the
// columns (x, y, r required; vx, vy, w, phi, m optional, any order), one disk per line.
// `box_length` overrides the file's comment; one of the two is required.
World read_pile_csv(const std::filesystem::path& path, std::optional<double> box_length = {},
                    double density = 2600.0);
void write_pile_csv(const std::filesystem::path& path, const World& world);

// LAMMPS data file, `units si`, atom_style sphere in 2D: "Atoms # sphere" lines
// "id type diameter density x y z" and an optional Velocities section "id vx vy vz wx wy wz".
// The box is [xlo, xhi] (walls) and the floor is ylo; positions are shifted so xlo = ylo = 0.
// The mass per unit thickness is ρπr² (LAMMPS's density/disc reading of a 2D disk).
World read_lammps_data(const std::filesystem::path& path);
void write_lammps_data(const std::filesystem::path& path, const World& world);

// The contacts of the last step as CSV: a, b (bodies: disks 0..N−1, walls N + 0 bottom,
// N + 1 left, N + 2 right), nx, ny, gap [m], mu, rn, rt [N s/m], N, T [N/m] (= impulse / h),
// mobilisation, status (0 open, 1 stick, 2 slide). h is the time step [s].
void write_contacts_csv(const std::filesystem::path& path, const World& world, double h);

}  // namespace unjam
