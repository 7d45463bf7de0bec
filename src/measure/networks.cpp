#include "networks.hpp"

#include <algorithm>
#include <cmath>

#include "contact_geometry.hpp"

namespace unjam {
namespace {

// Depth bin of each active contact (−1 for an inactive one); depths above the line go to bin 0.
std::vector<int> depth_bins(const World& w, const FreeSurface& surface, double bin) {
  std::vector<int> k(w.contacts.size(), -1);
  for (std::size_t i = 0; i < w.contacts.size(); ++i) {
    const Contact& c = w.contacts[i];
    if (!is_active(c)) continue;
    const double depth = surface_depth(surface, contact_point(w, c));
    k[i] = std::max(0, static_cast<int>(std::floor(depth / bin)));
  }
  return k;
}

}  // namespace

NetworkSplit split_networks(const World& w, const FreeSurface& surface, const MeasureSettings& s) {
  const std::vector<int> bin = depth_bins(w, surface, s.depth_bin * w.disks.mean_diameter());
  const int bins = bin.empty() ? 0 : 1 + *std::max_element(bin.begin(), bin.end());
  // Mean normal impulse per bin: h is common to all contacts, so impulses compare like forces.
  std::vector<double> sum(bins, 0.0);
  std::vector<int> count(bins, 0);
  for (std::size_t i = 0; i < bin.size(); ++i) {
    if (bin[i] < 0) continue;
    sum[bin[i]] += w.contacts[i].rn;
    ++count[bin[i]];
  }
  NetworkSplit split;
  split.strong.assign(bin.size(), 0);
  split.weak.assign(bin.size(), 0);
  int grain_active = 0, grain_strong = 0;
  for (std::size_t i = 0; i < bin.size(); ++i) {
    if (bin[i] < 0) continue;
    const bool strong = w.contacts[i].rn * count[bin[i]] > sum[bin[i]];
    split.strong[i] = strong;
    split.weak[i] = !strong;
    if (is_wall_contact(w, w.contacts[i])) continue;
    ++grain_active;
    grain_strong += strong;
  }
  split.strong_fraction =
      grain_active == 0 ? 0.0 : static_cast<double>(grain_strong) / grain_active;
  return split;
}

NetworkObservables network_observables(const World& w, double h, double volume, Vec2 n_s,
                                       std::span<const std::uint8_t> mask) {
  NetworkObservables o;
  o.stress = love_weber_stress(w, h, volume, mask);
  o.surface = surface_stress(o.stress, n_s);
  o.fabric = fabric_tensor(w, mask);
  o.anisotropy = fabric_anisotropy(o.fabric);
  o.fabric_deg = fabric_direction(o.fabric, n_s);
  return o;
}

}  // namespace unjam
