#include "snapshot_hdf5.hpp"

#include <fmt/format.h>

#include "atomic_file.hpp"
#include "contact_table_hdf5.hpp"
#include "disk_arrays.hpp"
#include "force_columns.hpp"
#include "hdf5_file.hpp"

namespace unjam {
namespace {

constexpr const char* kFormat = "unjam-snapshot";
constexpr std::int64_t kVersion = 1;

void write_world(const Hdf5Location& file, const World& world, double h) {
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

void write_snapshot(const std::filesystem::path& path, const World& world, double h) {
  if (!(h > 0)) throw std::invalid_argument("write_snapshot: the time step h must be > 0");
  const Hdf5Session session;
  write_file_atomically_with(path, [&](const std::filesystem::path& temp) {
    Hdf5Location file = Hdf5Location::create_file(temp);
    write_world(file, world, h);
    file.close();
  });
}

Snapshot read_snapshot(const std::filesystem::path& path) {
  const Hdf5Session session;
  const Hdf5Location file = Hdf5Location::open_file(path);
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
  return s;
}

}  // namespace unjam
