// Strong and weak contact networks (SPEC §5.5, after Radjai et al. 1998). Gravity makes forces
// grow with depth, so the split is local in depth: an active contact at depth y below the free
// surface (the fitted line, along n_S) is strong when its normal force exceeds the mean normal
// force of the active contacts in its depth bin [y/(depth_bin·d̄)], weak otherwise. Wall contacts
// take part like grain–grain ones (they enter the stress); the fabric and the strong fraction
// count grain–grain contacts only.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "fabric.hpp"
#include "measure_settings.hpp"
#include "stress.hpp"
#include "surface.hpp"
#include "world.hpp"

namespace unjam {

struct NetworkSplit {
  std::vector<std::uint8_t> strong;  // per contact of world.contacts: 1 if strong
  std::vector<std::uint8_t> weak;    // 1 if active and not strong
  double strong_fraction = 0;        // strong / active grain–grain contacts [-]
};

NetworkSplit split_networks(const World& world, const FreeSurface& surface,
                            const MeasureSettings& settings);

// Stress and fabric of one network (the contacts of `mask`, all when empty), with the pile
// area V of the whole pile so that σ = σ^s + σ^w.
struct NetworkObservables {
  Tensor2 stress;         // σ [Pa]
  SurfaceStress surface;  // σ_N, σ_T, σ_T/σ_N, Ψ
  Tensor2 fabric;         // t [-]
  double anisotropy = 0;  // Λ [-]
  double fabric_deg = 0;  // Φ [°]
};

NetworkObservables network_observables(const World& world, double h, double volume, Vec2 n_s,
                                       std::span<const std::uint8_t> mask = {});

// The whole pile's and its two networks' observables in one pass over the contacts (a sample
// row's). Each is network_observables of its mask bit for bit: every sum is accumulated in
// contact order, term by term as contact_moment and fabric_tensor add them.
struct PileNetworks {
  NetworkObservables all, strong, weak;
};
PileNetworks pile_networks(const World& world, double h, double volume, Vec2 n_s,
                           const NetworkSplit& split);

}  // namespace unjam
