"""Names of the series.csv columns written by a run (SPEC §4, §5), grouped by kind.

Angles are in degrees; θ (theta) is the pile slope relative to the horizontal, θ_g (theta_g)
the gravity tilt; ek is E_k per grain / (m̄ g d̄); rc is in units of d̄; eps_v = (V − V0)/V0.
"""

# The protocol state of a sample: identical across the piles of one protocol while they follow
# the same θ_g(t).
INDEX_COLUMNS = ("step", "time", "theta_g", "segment", "branch", "cycle")

# Measured observables, averaged over piles.
OBSERVABLE_COLUMNS = (
    "theta", "surface_slope", "nu", "nu_wall", "rc",
    "sigma_xx", "sigma_yy", "sigma_xy", "sigma_n", "sigma_t", "stress_ratio", "psi",
    "fabric_xx", "fabric_yy", "fabric_xy", "lambda", "phi", "strong_fraction",
    "stress_ratio_s", "psi_s", "phi_s", "lambda_s",
    "stress_ratio_w", "psi_w", "phi_w", "lambda_w",
    "volume", "eps_v", "c_window", "ek", "z", "z_norattlers",
    "wall_bottom_fx", "wall_bottom_fy", "wall_left_fx", "wall_left_fy",
    "wall_right_fx", "wall_right_fy",
)

# Solver diagnostics, averaged over piles like the observables.
SOLVER_COLUMNS = ("sweeps", "converged", "max_overlap", "open", "stick", "slide")

# Directions of axes (principal stress, fabric): defined modulo 180° in (−90°, 90°], so they
# are averaged as axial data (see aggregate.axial_mean).
AXIAL_COLUMNS = ("psi", "phi", "psi_s", "phi_s", "psi_w", "phi_w")

# Branch codes of a sample (SPEC §4): loading = |θ_g| increasing, unloading = decreasing.
LOADING, UNLOADING, HOLD = 1, -1, 0

# Protocol names of an ensemble and their angle parameter [°] (θ_rev or θ_stop).
CYCLE_PROTOCOLS = {"cycle10": 10.0, "cycle18": 18.0}
RELAX_PROTOCOLS = {"relax03": 3.0, "relax11": 11.0, "relax16": 16.0, "relax18": 18.0,
                   "relax20": 20.0}
PROTOCOLS = ("tilt", "cycle10", "cycle18", "large_cycle") + tuple(RELAX_PROTOCOLS)
# The deposition runs of an ensemble (one per pile): their summaries hold the pile's C, Z and
# thickness (SPEC §3).
DEPOSIT = "deposit"
