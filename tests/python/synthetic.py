"""A synthetic ensemble directory with known answers, laid out like the C++ program's output.

Every observable of pile k is f(θ_g, direction of rotation) + offset_k·scale, with offsets
k − (K − 1)/2: the ensemble mean is f exactly and the ensemble standard deviation is
scale·std(offsets) exactly. Cycles reverse at ±θ_rev; a tilt rotates until pile k's θ_a then
holds while θ relaxes to θ_r (both known); relaxations rotate to θ_stop then hold.
"""

import json
import os

import numpy as np

from unjam.columns import INDEX_COLUMNS, OBSERVABLE_COLUMNS, RELAX_PROTOCOLS, SOLVER_COLUMNS

RATE = 0.01  # tilt rate [°/step] (10× the paper's, to keep the series short)
SAMPLE_EVERY = 10  # steps per sample: 0.1° per sample
STEP = 2e-4  # time step h [s]
A = 0.8  # σ_T/σ_N = A tanθ on first loading
A_WINDOW = 0.9  # the same for the interior window's stress (stress_ratio_win)
RESIDUAL = 0.013  # residual stress ratio after the first loading
THICKNESS = 35.0  # pile thickness [d̄]
LENGTH = 120.0  # box length [d̄]
D_MIN, D_MAX = 2e-3, 3e-3  # diameters [m]
COMPACTION = {10.0: -2e-5, 18.0: -7e-5}  # dε_V/dt [1/s] per θ_rev
THETA_A, THETA_R = 21.0, 15.0  # mean avalanche and repose angles [°]
SPREAD = {"theta_a": 0.8, "theta_r": 0.5}  # per-offset spread of θ_a, θ_r [°]
HOLD_SAMPLES = 60  # samples of a hold (relaxation, rest after an avalanche)

# scale of the per-pile offset of each column (mean f, std scale·std(offsets))
SCALE = {"nu": 0.002, "z": 0.004, "stress_ratio": 0.01, "psi": 1.0, "lambda": 0.004,
         "eps_v": 1e-5, "theta": 0.02}


def offsets(piles):
    """Per-pile offsets k − (K − 1)/2, mean 0."""
    return np.arange(piles) - 0.5 * (piles - 1)


def _rotation(start, target):
    """θ_g samples of a rotation from start to target (start excluded) at RATE."""
    count = int(round(abs(target - start) / (RATE * SAMPLE_EVERY)))
    return start + (target - start) * np.arange(1, count + 1) / count


def _path(targets, hold_at_end=0):
    """(θ_g, segment, branch, cycle) of rotations through targets from 0, then a hold."""
    theta_g, segment, branch, cycle = [np.zeros(1)], [np.zeros(1)], [np.zeros(1)], [np.zeros(1)]
    start = 0.0
    for k, target in enumerate(targets):
        leg = _rotation(start, target)
        previous = np.concatenate([[start], leg[:-1]])
        theta_g.append(leg)
        segment.append(np.full(leg.size, k))
        branch.append(np.where(np.abs(leg) > np.abs(previous), 1, -1))
        cycle.append(np.full(leg.size, (k + 1) // 2))
        start = target
    if hold_at_end:
        theta_g.append(np.full(hold_at_end, start))
        segment.append(np.full(hold_at_end, max(len(targets) - 1, 0)))
        branch.append(np.zeros(hold_at_end))
        cycle.append(np.full(hold_at_end, cycle[-1][-1]))
    return [np.concatenate(x).astype(float) for x in (theta_g, segment, branch, cycle)]


def _direction(theta_g):
    """Sign of dθ_g/dt; 0 while θ_g is held."""
    d = np.sign(np.diff(theta_g, prepend=theta_g[0]))
    d[0] = d[1] if d.size > 1 else 0
    return d


def _observables(theta, direction, first_loading, offset):
    """Columns of one pile as functions of θ [°] and the direction of rotation (the same
    functions for every pile: only the offsets differ)."""
    t = np.tan(np.deg2rad(theta))
    after = ~first_loading
    loading = direction * np.sign(theta) > 0
    value = {"theta": theta + offset * SCALE["theta"]}
    value["stress_ratio"] = A * t - RESIDUAL * direction * after
    value["stress_ratio_win"] = A_WINDOW * t - RESIDUAL * direction * after
    value["nu"] = np.where(loading, 0.08 * np.clip(np.abs(theta) / THETA_A, 0, 1) ** 3, 0.01)
    value["rc"] = np.where(loading, 2 + 30 * np.clip(np.abs(theta) - THETA_R, 0, None) / 6, 2)
    value["psi"] = -45 * np.tanh(theta / 8) + 2 * direction
    value["psi_s"] = value["psi"] - 1
    value["psi_w"] = -30 * np.tanh(theta / 8) - 6 * direction
    value["phi"] = -30 * np.tanh(theta / 12) + 4 * direction
    value["phi_s"] = value["phi"] - 2
    value["phi_w"] = 90 - 40 * np.tanh(theta / 10) + 10 * direction  # crosses ±90°
    value["lambda"] = 0.05 + 0.04 * (theta / 18) ** 2 + 0.005 * direction
    value["lambda_s"] = 2 * value["lambda"]
    value["lambda_w"] = 0.5 * value["lambda"]
    value["ek"] = 1e-7 * (1 + 10 * (np.abs(theta) / THETA_A) ** 6)
    value["z"] = 3.46 - 0.01 * np.abs(theta) / 18 + 0.003 * direction * after
    value["z_norattlers"] = value["z"] + 0.2
    value["strong_fraction"] = np.full(theta.size, 0.4)
    for suffix in ("_s", "_w"):
        value["stress_ratio" + suffix] = value["stress_ratio"]
    return value


def _stress(value, eps_v):
    """Stress, volume and solid-fraction columns consistent with the ratios."""
    d = 0.5 * (D_MIN + D_MAX)
    sigma_n = 2600 * 9.81 * 0.785 * THICKNESS * d / 2  # mean pressure ρ C g H/2 [Pa]
    value["sigma_n"] = np.full(eps_v.size, sigma_n)
    value["sigma_t"] = value["stress_ratio"] * sigma_n
    value["sigma_xx"] = value["sigma_yy"] = value["sigma_n"]
    value["sigma_xy"] = value["sigma_t"]
    value["eps_v"] = eps_v
    value["volume"] = LENGTH * THICKNESS * d * d * (1 + eps_v)
    value["c_window"] = 0.785 / (1 + eps_v)


def _series(theta_g, segment, branch, cycle, theta_override, pile_offset, rate):
    """All series.csv columns of one pile."""
    steps = np.arange(theta_g.size) * SAMPLE_EVERY
    time = steps * STEP
    direction = _direction(theta_g)
    first_loading = segment == 0
    theta = theta_g * 0.98 if theta_override is None else theta_override
    value = _observables(theta, direction, first_loading, pile_offset)
    bump = 2e-4 * np.clip((np.abs(theta) - THETA_R) / 3, 0, None) ** 2
    _stress(value, rate * time + bump + SCALE["eps_v"] * pile_offset)
    for column in ("nu", "z", "stress_ratio", "psi", "lambda"):
        value[column] = value[column] + SCALE[column] * pile_offset
    series = {"step": steps, "time": time, "theta_g": theta_g, "segment": segment,
              "branch": branch, "cycle": cycle}
    series.update(value)
    solver = {"sweeps": 100.0, "converged": 1.0, "max_overlap": 1e-5, "open": 10.0,
              "stick": 5000.0, "slide": 200.0}
    for column in OBSERVABLE_COLUMNS + SOLVER_COLUMNS:
        if column not in series:
            series[column] = np.full(theta_g.size, solver.get(column, 0.0))
    return series


def _tilt_theta(theta_g, theta_a, theta_r):
    """Surface slope of a tilt: 0.98 θ_g while rotating, relaxing to θ_r during the hold."""
    theta = theta_g * 0.98
    held = np.arange(theta_g.size) >= np.argmax(theta_g)
    k = np.cumsum(held) - 1
    theta[held] = theta_r + (theta[held][0] - theta_r) * np.exp(-k[held] / 5.0)
    return theta


def _write_run(directory, name, protocol, pile, series, theta_a=None, theta_r=None,
               figures=None):
    os.makedirs(directory, exist_ok=True)
    columns = INDEX_COLUMNS + OBSERVABLE_COLUMNS + SOLVER_COLUMNS
    with open(os.path.join(directory, "series.csv"), "w") as handle:
        handle.write(",".join(columns) + "\n")
        rows = np.column_stack([series[c] for c in columns])
        for row in rows:
            handle.write(",".join(f"{v:.12g}" for v in row) + "\n")
    summary = {"name": name, "protocol": protocol, "pile": pile, "status": "complete",
               "steps": int(series["step"][-1]), "theta_a": theta_a, "theta_r": theta_r,
               "hash": "0" * 16, **(figures or {})}
    with open(os.path.join(directory, "summary.json"), "w") as handle:
        json.dump(summary, handle)
    with open(os.path.join(directory, "config.toml"), "w") as handle:
        handle.write(f"[deposition]\nbox_length = {LENGTH}\nd_min = {D_MIN}\nd_max = {D_MAX}\n"
                     f"[run]\ntime_step = {STEP}\n")
    for extra in ("provenance.json", "log.txt"):
        with open(os.path.join(directory, extra), "w") as handle:
            handle.write("{}\n" if extra.endswith(".json") else "synthetic\n")


def pile_angles(piles):
    """(θ_a, θ_r) [°] of each pile."""
    o = offsets(piles)
    return THETA_A + SPREAD["theta_a"] * o, THETA_R + SPREAD["theta_r"] * o


def _protocol_series(protocol, offset, theta_a, theta_r):
    if protocol == "tilt":
        path = _path([theta_a], hold_at_end=HOLD_SAMPLES)
        return _series(*path, _tilt_theta(path[0], theta_a, theta_r), offset, 0.0)
    if protocol in ("cycle10", "cycle18"):
        rev = 10.0 if protocol == "cycle10" else 18.0
        return _series(*_path([rev, -rev, rev, -rev]), None, offset, COMPACTION[rev])
    if protocol == "large_cycle":
        path = _path([18.0, -18.0, theta_a], hold_at_end=HOLD_SAMPLES)
        return _series(*path, None, offset, COMPACTION[18.0])
    stop = RELAX_PROTOCOLS[protocol]
    path = _path([stop], hold_at_end=HOLD_SAMPLES)
    series = _series(*path, None, offset, 0.0)
    held = path[2] == 0
    held[0] = False
    tau = 2.0 + 10.0 * stop / THETA_A  # relaxation time [samples], longer near θ_a
    k = np.cumsum(held)[held]
    series["nu"][held] = series["nu"][np.argmax(held) - 1] * np.exp(-k / tau)
    return series


def pile_figures(piles):
    """Deposition summaries' solid_fraction, coordination, thickness [d̄] of each pile."""
    o = offsets(piles)
    return [{"solid_fraction": 0.785 + 0.002 * k, "coordination": 3.46 + 0.01 * k,
             "thickness": THICKNESS + 0.2 * k} for k in o]


def _write_deposits(directory, piles):
    """piles/pileKKK: deposition runs, a short hold at θ_g = 0 with the pile figures."""
    entries = []
    for k, figures in enumerate(pile_figures(piles)):
        name, rel = f"deposit_pile{k:03d}", os.path.join("piles", f"pile{k:03d}")
        series = _series(*_path([], hold_at_end=20), None, offsets(piles)[k], 0.0)
        _write_run(os.path.join(directory, rel), name, "deposit", k, series, figures=figures)
        entries.append({"name": name, "pile": k, "protocol": "deposit", "dir": rel})
    return entries


def make_ensemble(directory, piles=4, protocols=None, deposit=True):
    """Write the synthetic ensemble (with deposition runs if `deposit`); returns the per-pile
    (θ_a, θ_r) arrays."""
    from unjam.columns import PROTOCOLS
    protocols = PROTOCOLS if protocols is None else protocols
    theta_a, theta_r = pile_angles(piles)
    entries = _write_deposits(directory, piles) if deposit else []
    for protocol in protocols:
        for k in range(piles):
            name = f"{protocol}_p{k:03d}"
            series = _protocol_series(protocol, offsets(piles)[k], theta_a[k], theta_r[k])
            tilt = protocol == "tilt"
            _write_run(os.path.join(directory, name), name, protocol, k, series,
                       theta_a[k] if tilt else None, theta_r[k] if tilt else None)
            entries.append({"name": name, "pile": k, "protocol": protocol, "dir": name})
    with open(os.path.join(directory, "ensemble.json"), "w") as handle:
        json.dump({"runs": entries}, handle, indent=1)
    return theta_a, theta_r


if __name__ == "__main__":
    import sys  # python3 synthetic.py DIR [PILES]: write an ensemble to look at
    make_ensemble(sys.argv[1], piles=int(sys.argv[2]) if len(sys.argv) > 2 else 4)
