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

namespace {

NetworkObservables describe_network(const Tensor2& stress, const Tensor2& fabric, Vec2 n_s) {
  NetworkObservables o;
  o.stress = stress;
  o.surface = surface_stress(stress, n_s);
  o.fabric = fabric;
  o.anisotropy = fabric_anisotropy(fabric);
  o.fabric_deg = fabric_direction(fabric, n_s);
  return o;
}

// One network's sums of contact_moment and fabric_tensor.
struct NetworkSums {
  Tensor2 moment, fabric;
  int fabric_contacts = 0;

  void add(const Tensor2& moment_term, const Tensor2* fabric_term) {
    moment += moment_term;
    if (fabric_term == nullptr) return;
    fabric += *fabric_term;
    ++fabric_contacts;
  }
  NetworkObservables observables(double volume, Vec2 n_s) const {
    return describe_network(stress_from_moment(moment, volume),
                            fabric_from_sum(fabric, fabric_contacts), n_s);
  }
};

}  // namespace

NetworkObservables network_observables(const World& w, double h, double volume, Vec2 n_s,
                                       std::span<const std::uint8_t> mask) {
  return describe_network(love_weber_stress(w, h, volume, mask), fabric_tensor(w, mask), n_s);
}

PileNetworks pile_networks(const World& w, double h, double volume, Vec2 n_s,
                           const NetworkSplit& split) {
  NetworkSums all, strong, weak;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts[k];
    if (!carries_impulse(c)) continue;  // then it is not active either: in no sum
    const Tensor2 moment = contact_moment_term(w, c, h);
    const Tensor2 fabric = fabric_term(c);
    const Tensor2* in_fabric = enters_fabric(w, c) ? &fabric : nullptr;
    all.add(moment, in_fabric);
    if (split.strong[k]) strong.add(moment, in_fabric);
    if (split.weak[k]) weak.add(moment, in_fabric);
  }
  return {all.observables(volume, n_s), strong.observables(volume, n_s),
          weak.observables(volume, n_s)};
}

}  // namespace unjam
