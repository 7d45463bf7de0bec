#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "moreau_jean.hpp"
#include "rng.hpp"

int main(int argc, char** argv) {
  CLI::App app{"unjam"};
  int n = 500;
  app.add_option("-n", n);
  CLI11_PARSE(app, argc, argv);
  using namespace unjam;
  World w;
  const double d = 2.5e-3;
  w.box.length = 40 * d;
  Rng rng(1);
  // column
  int placed = 0;
  double y = 0.6 * 3e-3;
  while (placed < n) {
    for (double x = 1.6e-3; x < w.box.length - 1.6e-3 && placed < n; x += 3.2e-3) {
      w.disks.add({x + rng.uniform(-1e-4, 1e-4), y}, rng.uniform(1e-3, 1.5e-3), 2600);
      ++placed;
    }
    y += 3.2e-3;
  }
  StepSettings s;
  s.detection.alert = 0.1e-3;
  MoreauJean mj;
  for (int k = 0; k < 3000; ++k) {
    StepStats st = mj.step(w, s);
    if (k % 250 == 0)
      fmt::print("step {} contacts {} sweeps {} conv {} slide {} ovl {:.3e} ek {:.3e} t_solve {:.3f}ms\n", k, st.contacts,
                 st.solve.sweeps, st.solve.converged, st.solve.slide, st.max_overlap,
                 kinetic_energy(w.disks), 1e3 * st.stage_seconds[3]);
  }
}
