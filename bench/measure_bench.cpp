// measure_bench: Google Benchmark of the sample row (SPEC §5) on the paper's 4000-disk pile.
//   rest:   the deposited pile (cached by bench_pile, shared with engine_bench), no critical
//           contact, so r_c costs only its set-up;
//   tilted: the same pile after 1000 steps of rotation at 0.01°/step (to θ_g = 10°), where
//           ν ≈ 0.14 > ν_crit and most critical contacts search r_c up to the pile thickness:
//           the most expensive state of the disks definition.
// The measuring budget is 10 % of the steps between two samples (every 10 steps): compare the
// times with engine_bench's ms/step.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "bench_pile.hpp"
#include "correlation_length.hpp"
#include "sample.hpp"

namespace unjam::bench {
namespace {

const World& pile(bool tilted) {
  static std::map<bool, World> piles;
  auto it = piles.find(tilted);
  if (it != piles.end()) return it->second;
  const auto cache =
      std::filesystem::canonical("/proc/self/exe").parent_path() / "engine_bench_pile_4000_1.h5";
  World w = cached_pile(cache, 4000, 1);
  if (tilted) {
    const StepSettings s = paper_step_settings(2e-3);
    MoreauJean engine;
    for (int k = 0; k < 1000; ++k) {
      w.tilt_deg = 0.01 * (k + 1);
      engine.step(w, s);
    }
  }
  return piles.emplace(tilted, std::move(w)).first->second;
}

void BM_MeasureSample(benchmark::State& state) {
  const World& w = pile(state.range(0) != 0);
  const MeasureSettings s;
  const double h = paper_step_settings(2e-3).h;
  for (auto _ : state) benchmark::DoNotOptimize(measure_sample(w, h, s, {}));
  state.counters["contacts"] = static_cast<double>(w.contacts.size());
}
BENCHMARK(BM_MeasureSample)->ArgName("tilted")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_CorrelationLength(benchmark::State& state) {
  const World& w = pile(true);
  MeasureSettings s;
  s.correlation = static_cast<CorrelationMethod>(state.range(0));
  const FreeSurface surface = free_surface(w.disks, w.box, s);
  for (auto _ : state) benchmark::DoNotOptimize(correlation_length(w, surface, s));
}
BENCHMARK(BM_CorrelationLength)
    ->ArgName("method")  // 0 disks, 1 cells, 2 clusters
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace unjam::bench

BENCHMARK_MAIN();
