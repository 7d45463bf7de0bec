#include "snapshot_hdf5.hpp"

#include <fmt/format.h>

#include <cmath>

#include "atomic_file.hpp"
#include "contact_table_hdf5.hpp"
#include "disk_arrays.hpp"
#include "force_columns.hpp"
#include "hdf5_file.hpp"
#include "world_check.hpp"

namespace unjam {
namespace {

constexpr const char* kFormat = "unjam-snapshot";
constexpr std::int64_t kVersion = 1;

// The unit of every dataset, written as its attribute `unit` ("1" = dimensionless or an index).
constexpr std::pair<const char*, const char*> kUnits[] = {{"disks/x", "m"},
                                                          {"disks/y", "m"},
                                                          {"disks/phi", "rad"},
                                                          {"disks/vx", "m/s"},
                                                          {"disks/vy", "m/s"},
                                                          {"disks/w", "rad/s"},
                                                          {"disks/r", "m"},
                                                          {"disks/m", "kg/m"},
                                                          {"disks/inv_m", "m/kg"},
                                                          {"disks/inv_i", "1/(kg m)"},
                                                          {"contacts/a", "1"},
                                                          {"contacts/b", "1"},
                                                          {"contacts/nx", "1"},
                                                          {"contacts/ny", "1"},
                                                          {"contacts/ra", "m"},
                                                          {"contacts/rb", "m"},
                                                          {"contacts/ca", "1/(kg m)"},
                                                          {"contacts/cb", "1/(kg m)"},
                                                          {"contacts/gap", "m"},
                                                          {"contacts/mu", "1"},
                                                          {"contacts/inv_w_nn", "kg/m"},
                                                          {"contacts/inv_w_tt", "kg/m"},
                                                          {"contacts/rn", "N s/m"},
                                                          {"contacts/rt", "N s/m"},
                                                          {"contacts/status", "1"},
                                                          {"contacts/slip", "m"},
                                                          {"contacts/slip_total", "m"},
                                                          {"forces/N", "N/m"},
                                                          {"forces/T", "N/m"},
                                                          {"forces/mobilisation", "1"}};

void write_units(const Hdf5Location& file) {
  file.set_attribute("units", std::string("h: s, box_length: m, gravity: m/s^2, tilt_deg: deg, "
                                          "step: 1, time: s"));
  for (const auto& [dataset, unit] : kUnits) file.set_dataset_attribute(dataset, "unit", unit);
}

void write_world(const Hdf5Location& file, const World& world, double h,
                 std::span<const std::uint8_t> run_state) {
  file.set_attribute("format", std::string(kFormat));
  file.set_attribute("version", kVersion);
  file.set_attribute("h", h);
  file.set_attribute("box_length", world.box.length);
  file.set_attribute("gravity", world.gravity);
  file.set_attribute("tilt_deg", world.tilt_deg);
  file.set_attribute("step", static_cast<std::int64_t>(world.step));
  file.set_attribute("time", world.time);
  const Hdf5Location disks = file.create_group("disks");
  for (const auto& [name, array] : kDiskArrays)
    disks.write(name, std::span<const double>(world.disks.*array));
  write_contact_table(file.create_group("contacts"), world.contacts);
  const ForceColumns f = force_columns(world.contacts, h);
  const Hdf5Location forces = file.create_group("forces");
  forces.write("N", std::span<const double>(f.normal));
  forces.write("T", std::span<const double>(f.tangential));
  forces.write("mobilisation", std::span<const double>(f.mobilisation));
  write_units(file);
  if (!run_state.empty()) file.create_group("run").write("state", run_state);
}

Disks read_disks(const Hdf5Location& group) {
  Disks disks;
  for (const auto& [name, array] : kDiskArrays) {
    disks.*array = group.read_doubles(name);
    if ((disks.*array).size() != disks.x.size())
      throw IoError(fmt::format("hdf5 {}/{}: {} values for {} disks", group.where(), name,
                                (disks.*array).size(), disks.x.size()));
  }
  return disks;
}

}  // namespace

void write_snapshot(const std::filesystem::path& path, const World& world, double h,
                    std::span<const std::uint8_t> run_state) {
  if (!(h > 0)) throw std::invalid_argument("write_snapshot: the time step h must be > 0");
  const Hdf5Session session;
  // Built in memory, then written by the one checked atomic writer (a full disk is an IoError).
  Hdf5Location file = Hdf5Location::create_memory_file(path.string());
  write_world(file, world, h, run_state);
  write_file_atomically(path, file.take_image());
}

Snapshot read_snapshot(const std::filesystem::path& path, Hdf5Open mode) {
  const Hdf5Session session;
  const Hdf5Location file = Hdf5Location::open_file(path, mode);
  if (file.string_attribute("format") != kFormat || file.int_attribute("version") != kVersion)
    throw IoError(
        fmt::format("{} is not an unjam snapshot of version {}", path.string(), kVersion));
  Snapshot s;
  s.h = file.double_attribute("h");
  s.world.box.length = file.double_attribute("box_length");
  s.world.gravity = file.double_attribute("gravity");
  s.world.tilt_deg = file.double_attribute("tilt_deg");
  s.world.step = file.int_attribute("step");
  s.world.time = file.double_attribute("time");
  s.world.disks = read_disks(file.open_group("disks"));
  s.world.contacts = read_contact_table(file.open_group("contacts"));
  if (H5Lexists(file.id(), "run", H5P_DEFAULT) > 0)
    s.run_state = file.open_group("run").read_uint8s("state");
  if (!std::isfinite(s.h) || !(s.h > 0))
    throw IoError(fmt::format("{}: h: time step {} s is not > 0", path.string(), s.h));
  if (const auto fault = check_world(s.world))
    throw IoError(
        fmt::format("{}: {}[{}]: {}", path.string(), fault->dataset, fault->index, fault->reason));
  return s;
}

}  // namespace unjam
