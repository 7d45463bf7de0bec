"""Names of the series.csv columns written by a run (SPEC §4, §5), grouped by kind, and the
paper's protocols of an ensemble.

Both come from the C++ tables (src/measure/series_columns.cpp, src/protocols/
protocol_catalogue.cpp) through columns.json, the output of `unjam columns --json`; the test
tests/cli/test_columns.py checks that the two agree.

Angles are in degrees; θ (theta) is the pile slope relative to the horizontal, θ_g (theta_g)
the gravity tilt; ek is E_k per grain / (m̄ g d̄); rc is in units of d̄; eps_v = (V − V0)/V0.
"""

import json
from pathlib import Path

_TABLES = json.loads((Path(__file__).with_name("columns.json")).read_text())

# Every column: name -> unit ("deg", "s", "Pa", "m^2", "N/m", "d" mean diameters, "-").
UNITS = {c["name"]: c["unit"] for c in _TABLES["columns"]}


def _names(kind):
    return tuple(c["name"] for c in _TABLES["columns"] if c["kind"] == kind)


# The protocol state of a sample: identical across the piles of one protocol while they follow
# the same θ_g(t).
INDEX_COLUMNS = _names("index")
# Measured observables, averaged over piles.
OBSERVABLE_COLUMNS = _names("observable")
# Solver diagnostics, averaged over piles like the observables.
SOLVER_COLUMNS = _names("solver")
# Directions of axes (principal stress, fabric): defined modulo 180° in (−90°, 90°], so they
# are averaged as axial data (see aggregate.axial_mean).
AXIAL_COLUMNS = tuple(c["name"] for c in _TABLES["columns"] if c["axial"])

# Branch codes of a sample (SPEC §4): loading = |θ_g| increasing, unloading = decreasing.
LOADING, UNLOADING, HOLD = 1, -1, 0

# Protocol names of an ensemble, in order, and their angle parameter [°] (θ_rev or θ_stop).
PROTOCOLS = tuple(p["name"] for p in _TABLES["protocols"])
CYCLE_PROTOCOLS = {p["name"]: float(p["angle"]) for p in _TABLES["protocols"] if p["preset"] == "cycle"}
RELAX_PROTOCOLS = {p["name"]: float(p["angle"]) for p in _TABLES["protocols"] if p["preset"] == "relax"}
# The deposition runs of an ensemble (one per pile): their summaries hold the pile's C, Z and
# thickness (SPEC §3).
DEPOSIT = "deposit"
