// Contacts as a table of columns in an HDF5 group, one dataset per Contact field:
//   a, b [int32]; nx, ny, ra, rb, ca, cb, gap, mu, inv_w_nn, inv_w_tt, rn, rt [float64];
//   status [uint8: 0 open, 1 stick, 2 slide]; slip, slip_total [float64, m] (the accumulated
//   slips, contact_slip.hpp: absent from files written before them, then read as 0).
// Shared by snapshots and contact-problem dumps; the round trip is bit-exact.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "contact.hpp"
#include "hdf5_file.hpp"

namespace unjam {

// The columns and the Contact fields they hold (the one list: the writer, the reader and the
// fuzzing seeds use it); status is written apart (an enum).
inline constexpr std::array<std::pair<const char*, double Contact::*>, 12> kDoubleColumns{{
    {"nx", &Contact::nx},
    {"ny", &Contact::ny},
    {"ra", &Contact::ra},
    {"rb", &Contact::rb},
    {"ca", &Contact::ca},
    {"cb", &Contact::cb},
    {"gap", &Contact::gap},
    {"mu", &Contact::mu},
    {"inv_w_nn", &Contact::inv_w_nn},
    {"inv_w_tt", &Contact::inv_w_tt},
    {"rn", &Contact::rn},
    {"rt", &Contact::rt},
}};
// History, not state (contact_slip.hpp): files written before it lack these, read as 0.
inline constexpr std::array<std::pair<const char*, double Contact::*>, 2> kSlipColumns{{
    {"slip", &Contact::slip},
    {"slip_total", &Contact::slip_total},
}};
inline constexpr std::array<std::pair<const char*, std::int32_t Contact::*>, 2> kBodyColumns{{
    {"a", &Contact::a},
    {"b", &Contact::b},
}};

void write_contact_table(const Hdf5Location& group, std::span<const Contact> contacts);
// Throws IoError if a column is missing, the columns differ in length or a status is unknown.
std::vector<Contact> read_contact_table(const Hdf5Location& group);

}  // namespace unjam
