#include "bench_pile.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>

#include "deposition.hpp"
#include "energy.hpp"
#include "snapshot_hdf5.hpp"

namespace unjam::bench {

StepSettings paper_step_settings(double d_min) {
  StepSettings s;
  s.detection.alert = 0.1 * 0.5 * d_min;
  s.law.mu_grain = 0.5;
  s.law.mu_wall = 0.5;
  s.law.overlap_slop = 1e-4 * 0.5 * (d_min + 1.5 * d_min);  // 1e-4 d̄, d_max = 1.5 d_min
  return s;
}

namespace {

World deposit(int disks, std::uint64_t seed) {
  DepositionSettings d;
  d.disks = disks;
  d.seed = seed;
  World w = place_disks(d);
  // Deposited with a check every 10 sweeps, as the first cached piles were: the same pile, bit
  // for bit, whatever the engine's default cadence.
  StepSettings s = paper_step_settings(d.d_min);
  s.solver.cadence = CheckCadence::fixed;
  MoreauJean mj;
  const auto t0 = std::chrono::steady_clock::now();
  long long sweeps = 0;
  for (int calm = 0; calm < 1000;) {
    const StepStats st = mj.step(w, s);
    sweeps += st.solve.sweeps;
    const double ek = kinetic_energy_per_grain(w.disks, w.gravity);
    calm = ek < 1e-8 ? calm + 1 : 0;
    if (w.step % 1000 == 0) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fmt::print(
          "  deposition step {:6d}  E_k {:.2e}  contacts {:5d}  sweeps/step {:6.1f}  {:.0f} s\n",
          w.step, ek, st.contacts, sweeps / 1000.0, t);
      std::fflush(stdout);
      sweeps = 0;
    }
  }
  return w;
}

}  // namespace

std::string host_name() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

World cached_pile(const std::filesystem::path& cache, int disks, std::uint64_t seed) {
  if (std::filesystem::exists(cache)) return read_snapshot(cache).world;
  fmt::print("no cached pile at {}: depositing {} disks (once)\n", cache.string(), disks);
  World w = deposit(disks, seed);
  w.step = 0;
  w.time = 0.0;
  write_snapshot(cache, w, paper_step_settings(2e-3).h);
  fmt::print("pile cached after settling\n");
  return w;
}

}  // namespace unjam::bench
