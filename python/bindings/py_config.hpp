// A run configuration as Python sees it (unjam.Config), and the rules that turn a `config`
// argument (None, a preset name, a path, a Config) into one.
#pragma once

#include <pybind11/pybind11.h>

#include "run_config.hpp"

namespace unjam::python {

// None: the paper preset; str or os.PathLike: a preset name if it is one, else a TOML file;
// a Config: itself. The result lives as long as the argument (or is cached).
const RunConfig& config_of(const pybind11::object& config);

void bind_config(pybind11::module_& m);

}  // namespace unjam::python
