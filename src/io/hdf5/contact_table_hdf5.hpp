// Contacts as a table of columns in an HDF5 group, one dataset per Contact field:
//   a, b [int32]; nx, ny, ra, rb, ca, cb, gap, mu, inv_w_nn, inv_w_tt, rn, rt [float64];
//   status [uint8: 0 open, 1 stick, 2 slide]; slip, slip_total [float64, m] (the accumulated
//   slips, contact_slip.hpp: absent from files written before them, then read as 0).
// Shared by snapshots and contact-problem dumps; the round trip is bit-exact.
#pragma once

#include <span>
#include <vector>

#include "contact.hpp"
#include "hdf5_file.hpp"

namespace unjam {

void write_contact_table(const Hdf5Location& group, std::span<const Contact> contacts);
// Throws IoError if a column is missing, the columns differ in length or a status is unknown.
std::vector<Contact> read_contact_table(const Hdf5Location& group);

}  // namespace unjam
