// unjam._unjam: the compiled half of the Python package (python/unjam/_native.py loads it).
// Python crosses into C++ once per call: `World.step(n)` runs its n steps in C++ with the GIL
// released, `run` a whole run as the CLI does.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <csignal>
#include <optional>

#include "atomic_file.hpp"
#include "interrupt.hpp"
#include "pile_exchange.hpp"
#include "py_config.hpp"
#include "py_world.hpp"
#include "run.hpp"
#include "sample.hpp"
#include "series_columns.hpp"
#include "snapshot_hdf5.hpp"

namespace py = pybind11;

namespace unjam::python {
namespace {

std::unique_ptr<PyWorld> wrap(World world, double h) {
  auto w = std::make_unique<PyWorld>();
  w->world = std::move(world);
  w->h = h;
  return w;
}

// A World from a file, by extension: .h5 snapshot or pile (bit for bit, contacts included),
// .csv pile, LAMMPS .data/.lmp.
std::unique_ptr<PyWorld> load(const std::filesystem::path& path, std::optional<double> box_length,
                              double density) {
  const std::string ext = path.extension().string();
  if (ext == ".csv") return wrap(read_pile_csv(path, box_length, density), 2e-4);
  if (ext == ".data" || ext == ".lmp" || ext == ".lammps")
    return wrap(read_lammps_data(path), 2e-4);
  Snapshot s = read_snapshot(path);
  return wrap(std::move(s.world), s.h);
}

py::dict measure(const PyWorld& w, const py::object& config, const PyWorld* reference) {
  const MeasureSettings settings = config_of(config).measure;
  const SampleReference ref =
      reference ? sample_reference(reference->world, settings) : SampleReference{};
  const std::vector<std::string> names = column_names(ColumnKind::observable);
  const std::vector<double> values = measure_sample(w.world, w.h, settings, ref);
  py::dict d;
  for (std::size_t k = 0; k < names.size(); ++k) d[py::str(names[k])] = values[k];
  return d;
}

// A whole run in `out_dir`, as `unjam run`: SIGINT/SIGTERM/SIGHUP/SIGQUIT checkpoint and stop it
// (status "interrupted", resumable with `unjam resume` or resume=True), Python's handlers restored
// after.
py::dict run(const py::object& config, const std::filesystem::path& out_dir, bool force, bool quiet,
             bool resume) {
  RunOutcome outcome;
  if (!resume) {
    RunConfig c = config_of(config);
    if (!c.pile_file.empty()) c.pile_file = std::filesystem::absolute(c.pile_file).string();
    create_run(c, out_dir, RunOptions{force, quiet});
  }
  {
    py::gil_scoped_release release;
    const InterruptScope interrupts;  // SIGINT, SIGTERM, SIGHUP, SIGQUIT; Python's restored after
    outcome = execute_run(out_dir, RunOptions{false, quiet});
  }
  const char* status = outcome.status == RunStatus::complete      ? "complete"
                       : outcome.status == RunStatus::interrupted ? "interrupted"
                                                                  : "already_complete";
  py::dict d;
  d["status"] = status, d["steps"] = outcome.steps, d["hash"] = outcome.hash;
  d["theta_a"] = outcome.theta_a, d["theta_r"] = outcome.theta_r;
  d["unconverged_steps"] = outcome.unconverged_steps;
  return d;
}

}  // namespace
}  // namespace unjam::python

PYBIND11_MODULE(_unjam, m) {
  using namespace unjam;
  using namespace unjam::python;
  m.doc() = "unjam's C++ engine: World, Config, load, measure, run (see docs/python.md)";
  py::register_exception<PileError>(m, "PileError", PyExc_ValueError);
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<IoError>(m, "IoError", PyExc_OSError);
  bind_config(m);
  bind_world(m);
  m.def("load", &load, py::arg("path"), py::arg("box_length") = py::none(),
        py::arg("density") = 2600.0,
        "A World from a file: .h5 snapshot or pile (exactly as saved: tilt, step, time, "
        "velocities, contacts and impulses), .csv pile (box_length and density if the file lacks "
        "them), LAMMPS .data/.lmp.");
  m.def("measure", &measure, py::arg("world"), py::arg("config") = py::none(),
        py::arg("reference") = nullptr,
        "Every observable of `world` keyed by its series.csv column name, with the [measure] "
        "settings of `config`; `reference` (a World) gives V0 of eps_v and the C window "
        "(else eps_v = 0 and the window of this state).");
  m.def(
      "column_names",
      []() -> std::vector<std::string> { return column_names(ColumnKind::observable); },
      "The observable columns of series.csv, in order.");
  m.def("run", &run, py::arg("config"), py::arg("out_dir"), py::arg("force") = false,
        py::arg("quiet") = true, py::arg("resume") = false,
        "A whole run in out_dir, as `unjam run CONFIG -o OUT_DIR`; resume=True continues an "
        "interrupted one (config unused). Returns status, steps, hash, theta_a, theta_r, "
        "unconverged_steps.");
  m.def(
      "state_hash", [](const PyWorld& w) { return state_hash(w.world); }, py::arg("world"));
}
