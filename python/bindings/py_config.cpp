#include "py_config.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <map>
#include <string>

#include "config_presets.hpp"
#include "config_schema.hpp"

namespace py = pybind11;

namespace unjam::python {
namespace {

RunConfig preset(const std::string& name) {
  if (name == "paper") return default_config();
  return parse_config("preset = \"" + name + "\"\n", "<preset " + name + ">");
}

bool is_preset(const std::string& name) {
  const auto names = preset_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

const RunConfig& config_of(const py::object& config) {
  static const RunConfig paper = default_config();
  static std::map<std::string, RunConfig> by_name;  // presets and files read once per process
  if (config.is_none()) return paper;
  if (py::isinstance<RunConfig>(config)) return config.cast<const RunConfig&>();
  const py::object os = py::module_::import("os");
  const std::string text = py::str(os.attr("fspath")(config));
  auto it = by_name.find(text);
  if (it == by_name.end())
    it = by_name.emplace(text, is_preset(text) ? preset(text) : load_config(text)).first;
  return it->second;
}

void bind_config(py::module_& m) {
  py::class_<RunConfig>(m, "Config",
                        "A run configuration (the TOML file of `unjam run`), checked on creation.")
      .def(py::init([] { return default_config(); }), "The defaults: the paper preset.")
      .def_static("preset", &preset, py::arg("name"), "A named preset: \"paper\" or \"quick\".")
      .def_static(
          "load", [](const std::filesystem::path& p) { return load_config(p); }, py::arg("path"),
          "Reads and checks a TOML configuration file.")
      .def_static(
          "parse",
          [](const std::string& text, const std::string& name) { return parse_config(text, name); },
          py::arg("text"), py::arg("name") = "<string>", "Parses TOML text.")
      .def_property_readonly(
          "toml", [](const RunConfig& c) { return resolved_config_toml(c); },
          "Every value written out, as `unjam run` writes config.toml.")
      .def(
          "validate", [](const RunConfig& c) { validate(c); }, "Checks the rules of a file.")
      .def("copy", [](const RunConfig& c) { return RunConfig(c); })
      .def_readwrite("name", &RunConfig::name, "name of the run")
      .def_readwrite("pile_file", &RunConfig::pile_file, "pile.file: start from this pile")
      .def_readwrite("pile_start", &RunConfig::pile_start, "pile.start: new | continue | auto")
      .def_readwrite("gravity", &RunConfig::gravity, "|g| [m/s^2] (runs; a World has its own)")
      .def_property(
          "h", [](const RunConfig& c) { return c.h; }, [](RunConfig& c, double v) { c.h = v; },
          "time step h [s]")
      .def_property(
          "theta", [](const RunConfig& c) { return c.theta; },
          [](RunConfig& c, double v) { c.theta = v; }, "theta of the theta-method")
      .def_property(
          "mu_grain", [](const RunConfig& c) { return c.contact.mu_grain; },
          [](RunConfig& c, double v) { c.contact.mu_grain = v; }, "Coulomb coefficient grain-grain")
      .def_property(
          "mu_wall", [](const RunConfig& c) { return c.contact.mu_wall; },
          [](RunConfig& c, double v) { c.contact.mu_wall = v; }, "Coulomb coefficient grain-wall")
      .def_property(
          "tol", [](const RunConfig& c) { return c.solver.tol; },
          [](RunConfig& c, double v) { c.solver.tol = v; }, "solver tolerance")
      .def_property(
          "max_sweeps", [](const RunConfig& c) { return c.solver.max_sweeps; },
          [](RunConfig& c, int v) { c.solver.max_sweeps = v; }, "sweep cap")
      .def_readwrite("alert_factor", &RunConfig::alert_factor, "alert = factor x r_min [-]")
      .def_property(
          "protocol",
          [](const RunConfig& c) { return std::string(preset_name(c.protocol.preset)); },
          [](RunConfig& c, const std::string& v) {
            for (const auto& named : protocol_names)
              if (named.name == v) return void(c.protocol.preset = named.value);
            throw ConfigError(
                "", 0, "protocol.preset",
                "unknown preset '" + v + "' (tilt | cycle | relax | custom | deposit)");
          },
          "protocol preset: tilt | cycle | relax | custom | deposit")
      .def_property(
          "rate", [](const RunConfig& c) { return c.protocol.rate_deg_per_step; },
          [](RunConfig& c, double v) { c.protocol.rate_deg_per_step = v; }, "tilt rate [deg/step]")
      .def_property(
          "sample_every", [](const RunConfig& c) { return c.output.sample_every; },
          [](RunConfig& c, int v) { c.output.sample_every = v; }, "[steps]")
      .def("__repr__", [](const RunConfig& c) { return "<unjam.Config " + c.name + ">"; });
}

}  // namespace unjam::python
