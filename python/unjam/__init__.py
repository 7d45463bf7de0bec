"""unjam analysis: load run and ensemble directories written by the C++ program, aggregate
them over piles (SPEC §6), draw the paper's Figs. 2–15 (SPEC §7) and compare with the numbers
the paper states.

Modules: columns (series column names), io (load runs and ensembles), aggregate (ensemble
statistics, branch split, slide averages, writers), paper (the paper's numbers and ours),
figures (Figs. 2–15), report (`python3 -m unjam.report ENSEMBLE_DIR`).
"""

# The engine (python/bindings, a compiled module) is loaded on first use, so the analysis
# modules work without a build: unjam.load, unjam.World, unjam.Config, unjam.measure, unjam.run,
# unjam.column_names, unjam.state_hash, and the errors PileError, ConfigError, IoError.
_ENGINE = ("load", "World", "Config", "measure", "run", "column_names", "state_hash",
           "PileError", "ConfigError", "IoError")


def __getattr__(name):
    if name in _ENGINE:
        from ._native import native
        return getattr(native, name)
    raise AttributeError(f"module 'unjam' has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + list(_ENGINE))
