"""I_max by the paper's definition against the report's estimate (issue 9: is the paper's
I_max ≈ 1e-5 against our ≈ 5e-4 a matter of definition?).

The paper: I_max = γ̇_max d sqrt(ρ/P), γ̇_max "the maximal shear strain rate evaluated during
coherent shearing in the range of slopes [θ_r; θ_a]", P the gravity pressure. The report
(python/unjam/paper.py, inertial_number) takes γ̇ ≈ v_rms / H from the kinetic energy, so every
velocity fluctuation counts as shear. This script re-measures a tilt run written with dense
snapshots (output.snapshot_every) three ways, for each snapshot of the first loading with
θ_g in [θ_r, θ_a]:
  rms    γ̇ = v_rms / H, v_rms the mass-weighted rms grain velocity of the snapshot (the
         report's estimate, unaveraged);
  shear  the coherent shear rate: the disks' displacement u_x over LAG steps (to the snapshot
         LAG steps later), averaged over horizontal bands of 2 d̄ (disks at least 5 d̄ from the
         side walls); γ̇ = the largest |Δū_x / Δy| between neighbouring bands, / (LAG h);
  bulk   the same over the whole height: (ū_x of the top band − of the bottom band) / their
         distance / (LAG h).
  range  the bulk shear between the first snapshot at θ_r and the last at θ_a − 1°: the strain
         of the whole range and the I of its mean rate.
P = ρ C g H / 2 and H = the pile's area / (C L) (C = 0.8, the pile's), as in the report. Writes
inertial_number.csv (one row per run, snapshot and lag) and inertial_summary.csv (per run, lag
and estimate: the maximum and percentiles over [θ_r, θ_a − 1°], the report leaving out the last
degree, the avalanche's onset; the report's own I_max; the range's strain and I), and prints them.

    PYTHONPATH=python /usr/bin/python3 docs/results/inertial/inertial_number.py OUT_DIR RUN... [--lag STEPS]
"""
import argparse
import csv
import json
import math
import pathlib

import numpy as np

from unjam import io, paper
from unjam.io import load_snapshot, read_series

BAND = 2.0          # band height [d̄]
WALL_MARGIN = 5.0   # disks this close to a side wall are left out [d̄]
ONSET_MARGIN = paper.ONSET_MARGIN  # the report's: the last degree before θ_a is the onset [°]
C = 0.8             # solid fraction in P (the report uses the pile's, 0.80-0.81)


def snapshots(run):
    """{step: path} of the run's snapshots."""
    return {int(p.stem[4:]): p for p in sorted((run / "snapshots").glob("step*.h5"))}


def geometry(snap):
    d = snap.disks
    mean_d = 2 * float(np.mean(d["r"]))
    length = float(snap.attrs["box_length"])
    thickness = float(np.sum(math.pi * d["r"] ** 2)) / C / length  # H [m]
    return mean_d, length, thickness


def pressure_factor(thickness, gravity):
    """sqrt(ρ/P) with P = ρ C g H / 2 [s/m]."""
    return math.sqrt(2.0 / (C * gravity * thickness))


def rms_rate(snap, thickness):
    d = snap.disks
    v2 = np.sum(d["m"] * (d["vx"] ** 2 + d["vy"] ** 2)) / np.sum(d["m"])
    return math.sqrt(v2) / thickness


def band_rates(first, second, lag_seconds, mean_d, length):
    """(largest |Δū_x/Δy| between neighbouring bands, top-to-bottom mean shear) [1/s]."""
    a, b = first.disks, second.disks
    x, y = a["x"], a["y"]
    keep = (x > WALL_MARGIN * mean_d) & (x < length - WALL_MARGIN * mean_d)
    u = (b["x"] - a["x"])[keep]
    band = (y[keep] / (BAND * mean_d)).astype(int)
    counts = np.bincount(band)
    sums = np.bincount(band, weights=u)
    full = np.nonzero(counts >= 10)[0]  # bands with at least 10 disks (the top one is ragged)
    mean_u = sums[full] / counts[full]
    heights = (full + 0.5) * BAND * mean_d
    local = np.abs(np.diff(mean_u) / np.diff(heights)) / lag_seconds
    bulk = abs(mean_u[-1] - mean_u[0]) / (heights[-1] - heights[0]) / lag_seconds
    return float(np.max(local)), float(bulk)


def loading_rows(run, lags):
    """The rows of one run's first loading, θ_g in [θ_r, θ_a], and (θ_r, θ_a, the whole
    range's shear strain between its first snapshot and the last at θ_a − ONSET_MARGIN or
    below, the same as I_bulk)."""
    summary = json.loads((run / "summary.json").read_text())
    theta_a, theta_r = summary["theta_a"], summary["theta_r"]
    series = read_series(run / "series.csv")
    onset_step = int(series["step"][np.argmax(series["theta_g"] >= theta_a)])  # the first at θ_a
    steps = snapshots(run)
    loading = {}
    for step, path in steps.items():
        snap = load_snapshot(path)
        if float(snap.attrs["tilt_deg"]) >= theta_r and step <= onset_step:
            loading[step] = snap
    rows = []
    for step, snap in loading.items():
        mean_d, length, thickness = geometry(snap)
        h, g = float(snap.attrs["h"]), float(snap.attrs["gravity"])
        scale = mean_d * pressure_factor(thickness, g)
        for lag in lags:
            later = loading.get(step + lag)
            if later is None:
                continue
            local, bulk = band_rates(snap, later, lag * h, mean_d, length)
            rows.append({"run": run.name, "step": step, "theta_g": float(snap.attrs["tilt_deg"]),
                         "lag_steps": lag, "I_rms": rms_rate(snap, thickness) * scale,
                         "I_shear": local * scale, "I_bulk": bulk * scale})
    inside = [k for k, snap in loading.items()
              if float(snap.attrs["tilt_deg"]) <= theta_a - ONSET_MARGIN]
    first, last = loading[min(inside)], loading[max(inside)]
    mean_d, length, thickness = geometry(first)
    seconds = (max(inside) - min(inside)) * float(first.attrs["h"])
    _, bulk = band_rates(first, last, seconds, mean_d, length)
    whole = {"strain": bulk * seconds,
             "I": bulk * mean_d * pressure_factor(thickness, float(first.attrs["gravity"]))}
    return rows, theta_r, theta_a, whole


def main(runs, out, lags):
    out = pathlib.Path(out)
    every, summary = [], []
    for run in map(pathlib.Path, runs):
        rows, theta_r, theta_a, whole = loading_rows(run, lags)
        every += rows
        report = paper.inertial_number(io.load_run(run), theta_r, theta_a)
        print(f"{run.name}: θ_r {theta_r:.2f}°, θ_a {theta_a:.2f}°, the report's I_max "
              f"{report:.2e}; shear strain from θ_r to θ_a − 1° {whole['strain']:.3f}, "
              f"I of its mean rate {whole['I']:.2e}")
        for lag in lags:
            mine = [r for r in rows if r["lag_steps"] == lag and r["theta_g"] <= theta_a - ONSET_MARGIN]
            for key in ("I_rms", "I_shear", "I_bulk"):
                values = np.array([r[key] for r in mine])
                q = np.percentile(values, [10, 50, 90])
                summary.append({"run": run.name, "lag_steps": lag, "estimate": key,
                                "max": values.max(), "p10": q[0], "median": q[1], "p90": q[2],
                                "below_2e-5": np.mean(values < 2e-5), "report_I_max": report,
                                "range_strain": whole["strain"], "range_I": whole["I"]})
                print(f"  lag {lag:5d}  {key:8s} max {values.max():.2e}  percentiles 10/50/90 "
                      f"{q[0]:.2e} {q[1]:.2e} {q[2]:.2e}  below 2e-5: {np.mean(values < 2e-5):.0%}")
    out.mkdir(parents=True, exist_ok=True)
    for name, table in (("inertial_number.csv", every), ("inertial_summary.csv", summary)):
        with open(out / name, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(table[0]))
            writer.writeheader()
            writer.writerows(table)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="directory of the CSV files")
    parser.add_argument("runs", nargs="+", help="tilt run directories with dense snapshots")
    parser.add_argument("--lag", type=int, action="append", help="steps (default 100, 1000)")
    args = parser.parse_args()
    main(args.runs, args.out, args.lag or [100, 1000])
