#include "contact_table_hdf5.hpp"

#include <fmt/format.h>

#include <utility>

#include "atomic_file.hpp"

namespace unjam {
namespace {

template <typename T, typename F>
std::vector<T> column(std::span<const Contact> contacts, F field) {
  std::vector<T> out;
  out.reserve(contacts.size());
  for (const Contact& c : contacts) out.push_back(static_cast<T>(c.*field));
  return out;
}

void check_length(const Hdf5Location& group, const char* name, std::size_t n, std::size_t want) {
  if (n != want)
    throw IoError(fmt::format("hdf5 {}/{}: {} rows, expected {}", group.where(), name, n, want));
}

void read_column(const Hdf5Location& group, const char* name, double Contact::*field,
                 std::vector<Contact>& contacts) {
  const std::vector<double> v = group.read_doubles(name);
  check_length(group, name, v.size(), contacts.size());
  for (std::size_t k = 0; k < v.size(); ++k) contacts[k].*field = v[k];
}

}  // namespace

void write_contact_table(const Hdf5Location& group, std::span<const Contact> contacts) {
  for (const auto& [name, field] : kBodyColumns)
    group.write(name, std::span<const std::int32_t>(column<std::int32_t>(contacts, field)));
  for (const auto& [name, field] : kDoubleColumns)
    group.write(name, std::span<const double>(column<double>(contacts, field)));
  for (const auto& [name, field] : kSlipColumns)
    group.write(name, std::span<const double>(column<double>(contacts, field)));
  const std::vector<std::uint8_t> status = column<std::uint8_t>(contacts, &Contact::status);
  group.write("status", std::span<const std::uint8_t>(status));
}

std::vector<Contact> read_contact_table(const Hdf5Location& group) {
  const std::vector<std::uint8_t> status = group.read_uint8s("status");
  std::vector<Contact> contacts(status.size());
  for (std::size_t k = 0; k < status.size(); ++k) {
    if (status[k] > static_cast<std::uint8_t>(ContactStatus::slide))
      throw IoError(fmt::format("hdf5 {}/status: unknown status {}", group.where(), status[k]));
    contacts[k].status = static_cast<ContactStatus>(status[k]);
  }
  for (const auto& [name, field] : kBodyColumns) {
    const std::vector<std::int32_t> v = group.read_int32s(name);
    check_length(group, name, v.size(), contacts.size());
    for (std::size_t k = 0; k < v.size(); ++k) contacts[k].*field = v[k];
  }
  for (const auto& [name, field] : kDoubleColumns) read_column(group, name, field, contacts);
  for (const auto& [name, field] : kSlipColumns)
    if (H5Lexists(group.id(), name, H5P_DEFAULT) > 0) read_column(group, name, field, contacts);
  return contacts;
}

}  // namespace unjam
