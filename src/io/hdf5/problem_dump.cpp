#include "problem_dump.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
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
  file.set_attribute("overlap_slop", p.overlap_slop);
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
  // Built in memory, then written by the one checked atomic writer (a full disk is an IoError).
  Hdf5Location file = Hdf5Location::create_memory_file(path.string());
  write_problem(file, problem);
  write_file_atomically(path, file.take_image());
}

// A problem the solver can take: h > 0, finite velocities, 1/m >= 0, every contact between two
// distinct bodies of the table with finite fields and 1/W > 0.
void check_problem(const std::filesystem::path& path, const ContactProblem& p) {
  const auto bad = [&](const char* dataset, std::size_t k, const std::string& reason) {
    throw IoError(fmt::format("{}: {}[{}]: {}", path.string(), dataset, k, reason));
  };
  if (!std::isfinite(p.h) || !(p.h > 0)) bad("h", 0, fmt::format("time step {} s is not > 0", p.h));
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const BodyVelocity& b = p.bodies[i];
    if (!std::isfinite(b.vx) || !std::isfinite(b.vy) || !std::isfinite(b.w))
      bad("bodies/vx", i, "a velocity is not finite");
    if (!std::isfinite(b.inv_m) || b.inv_m < 0)
      bad("bodies/inv_m", i, "1/m is not finite and >= 0");
  }
  const auto n = static_cast<std::int64_t>(p.bodies.size());
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    const Contact& c = p.contacts[k];
    if (c.a < 0 || c.b < 0 || c.a >= n || c.b >= n || c.a == c.b)
      bad("contacts/a", k,
          fmt::format("bodies ({}, {}) are not two of the {} bodies", c.a, c.b, n));
    for (double v :
         {c.nx, c.ny, c.ra, c.rb, c.ca, c.cb, c.gap, c.mu, c.inv_w_nn, c.inv_w_tt, c.rn, c.rt})
      if (!std::isfinite(v)) bad("contacts/nx", k, "a field is not finite");
    if (!(c.inv_w_nn > 0) || !(c.inv_w_tt > 0)) bad("contacts/inv_w_nn", k, "1/W is not > 0");
    if (c.mu < 0) bad("contacts/mu", k, "mu < 0");
  }
}

ContactProblem read_contact_problem(const std::filesystem::path& path, Hdf5Open mode) {
  const Hdf5Session session;
  const Hdf5Location file = Hdf5Location::open_file(path, mode);
  if (file.string_attribute("format") != kFormat || file.int_attribute("version") != kVersion)
    throw IoError(
        fmt::format("{} is not an unjam contact problem of version {}", path.string(), kVersion));
  ContactProblem p;
  p.h = file.double_attribute("h");
  // Dumps written before overlap recovery (or its slop) have none: β = 0 (s = 0), the law they
  // were solved with.
  if (file.has_attribute("overlap_recovery"))
    p.overlap_recovery = file.double_attribute("overlap_recovery");
  if (file.has_attribute("overlap_slop")) p.overlap_slop = file.double_attribute("overlap_slop");
  p.bodies = read_bodies(file.open_group("bodies"));
  p.contacts = read_contact_table(file.open_group("contacts"));
  check_problem(path, p);
  return p;
}

}  // namespace unjam
