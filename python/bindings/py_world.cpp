#include "py_world.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <string>
#include <vector>

#include "disk_arrays.hpp"
#include "force_columns.hpp"
#include "pile_exchange.hpp"
#include "py_config.hpp"
#include "snapshot_hdf5.hpp"

namespace py = pybind11;

namespace unjam::python {
namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

template <typename T>
py::array_t<T> to_numpy(const std::vector<T>& v) {
  return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

// A 1-D float64 copy of an array-like; "name must be a 1-D array" otherwise.
std::vector<double> vector_of(const py::object& obj, const char* name) {
  if (obj.is_none()) return {};
  const Doubles a = Doubles::ensure(obj);
  if (!a) throw PileError(std::string(name) + " is not an array of numbers");
  if (a.ndim() != 1)
    throw PileError(std::string(name) + " must be a 1-D array, not " + std::to_string(a.ndim()) +
                    "-D");
  return std::vector<double>(a.data(), a.data() + a.size());
}

py::dict disks_of(const World& w) {
  py::dict d;
  for (const auto& [name, array] : kDiskArrays) d[name] = to_numpy(w.disks.*array);
  return d;
}

py::dict contacts_of(const World& w, double h) {
  std::vector<std::int32_t> a, b;
  std::vector<std::uint8_t> status;
  std::vector<double> nx, ny, ra, rb, gap, mu, rn, rt;
  for (const Contact& c : w.contacts) {
    a.push_back(c.a), b.push_back(c.b), status.push_back(static_cast<std::uint8_t>(c.status));
    nx.push_back(c.nx), ny.push_back(c.ny), ra.push_back(c.ra), rb.push_back(c.rb);
    gap.push_back(c.gap), mu.push_back(c.mu), rn.push_back(c.rn), rt.push_back(c.rt);
  }
  const ForceColumns f = force_columns(w.contacts, h);
  py::dict d;
  d["a"] = to_numpy(a), d["b"] = to_numpy(b), d["nx"] = to_numpy(nx), d["ny"] = to_numpy(ny);
  d["ra"] = to_numpy(ra), d["rb"] = to_numpy(rb), d["gap"] = to_numpy(gap), d["mu"] = to_numpy(mu);
  d["rn"] = to_numpy(rn), d["rt"] = to_numpy(rt), d["status"] = to_numpy(status);
  d["N"] = to_numpy(f.normal), d["T"] = to_numpy(f.tangential);
  d["mobilisation"] = to_numpy(f.mobilisation);
  return d;
}

// Per-step statistics, one entry per step taken.
struct StepLog {
  std::vector<std::int64_t> step, sweeps, contacts, warm_started, open, stick, slide;
  std::vector<std::uint8_t> converged;
  std::vector<double> max_overlap, seconds;

  void add(const World& w, const StepStats& s, double wall) {
    step.push_back(w.step), sweeps.push_back(s.solve.sweeps);
    contacts.push_back(static_cast<std::int64_t>(s.contacts));
    warm_started.push_back(static_cast<std::int64_t>(s.warm_started));
    open.push_back(s.solve.open), stick.push_back(s.solve.stick), slide.push_back(s.solve.slide);
    converged.push_back(s.solve.converged ? 1 : 0), max_overlap.push_back(s.max_overlap);
    seconds.push_back(wall);
  }
  py::dict dict() const {
    py::dict d;
    d["step"] = to_numpy(step), d["sweeps"] = to_numpy(sweeps);
    d["converged"] = to_numpy(converged).attr("astype")("bool");
    d["contacts"] = to_numpy(contacts), d["warm_started"] = to_numpy(warm_started);
    d["max_overlap"] = to_numpy(max_overlap), d["open"] = to_numpy(open);
    d["stick"] = to_numpy(stick), d["slide"] = to_numpy(slide), d["seconds"] = to_numpy(seconds);
    return d;
  }
};

// n steps with the GIL released; between two steps the GIL is taken back for a moment to let
// Python see a pending Ctrl-C (PyErr_CheckSignals), which ends the loop with KeyboardInterrupt.
py::dict step(PyWorld& self, std::int64_t n, const py::object& config) {
  if (n < 0) throw PileError("step: n = " + std::to_string(n) + " is negative");
  const RunConfig& c = config_of(config);
  // The alert distance and the overlap slop from the world's radii, as a run from a pile file.
  const StepSettings settings =
      step_settings(c, self.world.disks.min_radius(), self.world.disks.mean_diameter());
  self.h = settings.h;
  StepLog log;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    for (std::int64_t k = 0; k < n; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const StepStats st = self.stepper.step(self.world, settings);
      log.add(self.world, st,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        break;
      }
    }
  }
  if (interrupted) throw py::error_already_set();
  return log.dict();
}

void set_disks(PyWorld& self, const py::kwargs& arrays) {
  PileArrays p = pile_arrays(self.world);
  for (const auto& [key, value] : arrays) {
    const std::string name = py::str(key);
    std::vector<double>* target = name == "x"     ? &p.x
                                  : name == "y"   ? &p.y
                                  : name == "r"   ? &p.r
                                  : name == "vx"  ? &p.vx
                                  : name == "vy"  ? &p.vy
                                  : name == "w"   ? &p.w
                                  : name == "phi" ? &p.phi
                                  : name == "m"   ? &p.m
                                                  : nullptr;
    if (!target) throw PileError("set_disks: unknown array '" + name + "' (x y r vx vy w phi m)");
    *target = vector_of(py::reinterpret_borrow<py::object>(value), name.c_str());
  }
  World w = world_from_arrays(p);
  w.contacts = std::move(self.world.contacts);  // kept: their impulses warm-start the next step
  w.tilt_deg = self.world.tilt_deg, w.step = self.world.step, w.time = self.world.time;
  self.world = std::move(w);
}

std::unique_ptr<PyWorld> from_arrays(const py::object& x, const py::object& y, const py::object& r,
                                     double box_length, double density, const py::object& vx,
                                     const py::object& vy, const py::object& w,
                                     const py::object& phi, const py::object& m, double gravity,
                                     double tilt_deg) {
  PileArrays p{vector_of(x, "x"),
               vector_of(y, "y"),
               vector_of(r, "r"),
               vector_of(vx, "vx"),
               vector_of(vy, "vy"),
               vector_of(w, "w"),
               vector_of(phi, "phi"),
               vector_of(m, "m"),
               box_length,
               density,
               gravity};
  auto out = std::make_unique<PyWorld>();
  out->world = world_from_arrays(p);
  out->world.tilt_deg = tilt_deg;
  return out;
}

}  // namespace

void bind_world(py::module_& m) {
  py::class_<PyWorld>(m, "World", R"(The state of a pile: disks, box, gravity, tilt, contacts.

Arrays (`disks`, `contacts`) are copies, SI units; change disks with `set_disks`.)")
      .def_static("from_arrays", &from_arrays, py::arg("x"), py::arg("y"), py::arg("r"),
                  py::arg("box_length"), py::arg("density") = 2600.0, py::kw_only(),
                  py::arg("vx") = py::none(), py::arg("vy") = py::none(), py::arg("w") = py::none(),
                  py::arg("phi") = py::none(), py::arg("m") = py::none(), py::arg("gravity") = 9.81,
                  py::arg("tilt_deg") = 0.0,
                  "A world from arrays: centres x, y [m] (floor y = 0, walls x = 0 and L), radii "
                  "r [m], box length L [m], density [kg/m^3] (m = rho pi r^2 unless m [kg/m] is "
                  "given). Raises ValueError (one line) on NaN, r <= 0, mismatched lengths or a "
                  "disk outside the box.")
      .def("step", &step, py::arg("n") = 1, py::arg("config") = py::none(),
           "n time steps with the settings (h, theta, friction, solver, alert) of `config` "
           "(None: the paper preset; a preset name, a TOML path or a Config). Returns per-step "
           "statistics as numpy arrays: step, sweeps, converged, contacts, warm_started, "
           "max_overlap [m], open, stick, slide, seconds [s]. Ctrl-C stops between two steps "
           "(KeyboardInterrupt; step_count tells how far it got).")
      .def_property(
          "tilt_deg", [](const PyWorld& s) { return s.world.tilt_deg; },
          [](PyWorld& s, double v) { s.world.tilt_deg = v; },
          "theta_g [deg]: g = |g| (sin theta_g, -cos theta_g)")
      .def_property(
          "gravity", [](const PyWorld& s) { return s.world.gravity; },
          [](PyWorld& s, double v) { s.world.gravity = v; }, "|g| [m/s^2]")
      .def_property_readonly(
          "time", [](const PyWorld& s) { return s.world.time; }, "[s]")
      .def_property_readonly("step_count", [](const PyWorld& s) { return s.world.step; })
      .def_property_readonly(
          "box_length", [](const PyWorld& s) { return s.world.box.length; }, "L [m]")
      .def_readwrite("h", &PyWorld::h, "time step [s] of the last step (forces = impulse / h)")
      .def_property_readonly("n_disks", [](const PyWorld& s) { return s.world.disks.size(); })
      .def("__len__", [](const PyWorld& s) { return s.world.disks.size(); })
      .def_property_readonly(
          "disks", [](const PyWorld& s) { return disks_of(s.world); },
          "dict of copies: x, y [m], phi [rad], vx, vy [m/s], w [rad/s], "
          "r [m], m [kg/m], inv_m, inv_i")
      .def_property_readonly(
          "contacts", [](const PyWorld& s) { return contacts_of(s.world, s.h); },
          "dict of copies: a, b (disks 0..N-1, walls N+0 bottom, N+1 left, N+2 right), nx, ny, "
          "ra, rb, gap [m], mu, rn, rt [N s/m], status (0 open 1 stick 2 slide), N, T [N/m] = "
          "impulse / h, mobilisation")
      .def("set_disks", &set_disks,
           "Replaces disk arrays by name (x, y, r, vx, vy, w, phi, m), checked as from_arrays.")
      .def(
          "start_new_protocol",
          [](PyWorld& s) { s.world.step = 0, s.world.time = 0.0, s.world.tilt_deg = 0.0; },
          "step 0, time 0, tilt 0, the rest kept: what a run does with pile.start = \"new\"")
      .def(
          "hash", [](const PyWorld& s) { return state_hash(s.world); },
          "FNV-1a hash of the exact state (unjam's state_hash)")
      .def("copy",
           [](const PyWorld& s) {
             auto c = std::make_unique<PyWorld>();
             c->world = s.world, c->h = s.h;
             return c;
           })
      .def(
          "save",
          [](const PyWorld& s, const std::filesystem::path& p, py::object h) {
            write_snapshot(p, s.world, h.is_none() ? s.h : h.cast<double>());
          },
          py::arg("path"), py::arg("h") = py::none(), "Writes an HDF5 snapshot (docs/hdf5.md).")
      .def(
          "export_csv",
          [](const PyWorld& s, const std::filesystem::path& p) { write_pile_csv(p, s.world); },
          py::arg("path"), "CSV pile: x, y, r, vx, vy, w, phi, m (SI), # box_length = L.")
      .def(
          "export_lammps",
          [](const PyWorld& s, const std::filesystem::path& p) { write_lammps_data(p, s.world); },
          py::arg("path"), "LAMMPS data file, units si, atom_style sphere, 2D.")
      .def(
          "export_contacts",
          [](const PyWorld& s, const std::filesystem::path& p) {
            write_contacts_csv(p, s.world, s.h);
          },
          py::arg("path"), "The contact network as CSV (docs/exchange.md).")
      .def("__repr__", [](const PyWorld& s) {
        return "<unjam.World " + std::to_string(s.world.disks.size()) + " disks, step " +
               std::to_string(s.world.step) + ", tilt " + std::to_string(s.world.tilt_deg) +
               " deg>";
      });
}

}  // namespace unjam::python
