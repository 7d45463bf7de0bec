#include "problem_dump.hpp"

#include <fmt/format.h>

#include <array>
#include <utility>

#include "atomic_file.hpp"
#include "contact_table_hdf5.hpp"
#include "hdf5_file.hpp"

namespace unjam {
namespace {

constexpr const char* kFormat = "unjam-contact-problem";
constexpr std::int64_t kVersion = 1;

constexpr std::array<std::pair<const char*, double BodyVelocity::*>, 4> kBodyColumns{{
    {"vx", &BodyVelocity::vx},
    {"vy", &BodyVelocity::vy},
    {"w", &BodyVelocity::w},
    {"inv_m", &BodyVelocity::inv_m},
}};

void write_problem(const Hdf5Location& file, const ContactProblem& p) {
  file.set_attribute("format", std::string(kFormat));
  file.set_attribute("version", kVersion);
  file.set_attribute("h", p.h);
  file.set_attribute("overlap_recovery", p.overlap_recovery);
  const Hdf5Location bodies = file.create_group("bodies");
  for (const auto& [name, field] : kBodyColumns) {
    std::vector<double> column;
    column.reserve(p.bodies.size());
    for (const BodyVelocity& b : p.bodies) column.push_back(b.*field);
    bodies.write(name, std::span<const double>(column));
  }
  write_contact_table(file.create_group("contacts"), p.contacts);
}

std::vector<BodyVelocity> read_bodies(const Hdf5Location& group) {
  std::vector<BodyVelocity> bodies(group.read_doubles(kBodyColumns[0].first).size());
  for (const auto& [name, field] : kBodyColumns) {
    const std::vector<double> column = group.read_doubles(name);
    if (column.size() != bodies.size())
      throw IoError(fmt::format("hdf5 {}/{}: {} values for {} bodies", group.where(), name,
                                column.size(), bodies.size()));
    for (std::size_t k = 0; k < column.size(); ++k) bodies[k].*field = column[k];
  }
  return bodies;
}

}  // namespace

void write_contact_problem(const std::filesystem::path& path, const ContactProblem& problem) {
  const Hdf5Session session;
  write_file_atomically_with(path, [&](const std::filesystem::path& temp) {
    Hdf5Location file = Hdf5Location::create_file(temp);
    write_problem(file, problem);
    file.close();
  });
}

ContactProblem read_contact_problem(const std::filesystem::path& path) {
  const Hdf5Session session;
  const Hdf5Location file = Hdf5Location::open_file(path);
  if (file.string_attribute("format") != kFormat || file.int_attribute("version") != kVersion)
    throw IoError(
        fmt::format("{} is not an unjam contact problem of version {}", path.string(), kVersion));
  ContactProblem p;
  p.h = file.double_attribute("h");
  // Dumps written before overlap recovery have none: β = 0, the law they were solved with.
  if (file.has_attribute("overlap_recovery"))
    p.overlap_recovery = file.double_attribute("overlap_recovery");
  p.bodies = read_bodies(file.open_group("bodies"));
  p.contacts = read_contact_table(file.open_group("contacts"));
  return p;
}

}  // namespace unjam
