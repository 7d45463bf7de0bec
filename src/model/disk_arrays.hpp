// Every per-disk array of Disks with its name, in one list: the formats that store a World
// (snapshot, checkpoint) iterate over it, so a new array cannot be forgotten in one of them.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "disks.hpp"

namespace unjam {

inline constexpr std::array<std::pair<const char*, std::vector<double> Disks::*>, 10> kDiskArrays{{
    {"x", &Disks::x},
    {"y", &Disks::y},
    {"phi", &Disks::phi},
    {"vx", &Disks::vx},
    {"vy", &Disks::vy},
    {"w", &Disks::w},
    {"r", &Disks::r},
    {"m", &Disks::m},
    {"inv_m", &Disks::inv_m},
    {"inv_i", &Disks::inv_i},
}};

}  // namespace unjam
