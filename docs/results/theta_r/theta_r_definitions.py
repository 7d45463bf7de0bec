"""θ_r by other definitions of the slope after the avalanche (issue 9: is the paper's ≈ 15°
against our 16–19° a matter of definition or of the closed box?). For every tilt run of the
ensembles given, the last snapshot (the pile at rest after the avalanche) is re-measured: the
height profile h(x) on 1 d̄ bins (top of the highest disk whose centre is in the bin, as
src/measure/surface.cpp), then θ_r = θ_g − atan(slope of a least-squares line) over several
x-ranges, and the excess of h over the fitted line within 5 d̄ of each wall (the
downhill wall is x = L). Writes theta_r_definitions.csv and prints the table of means ± std.

    PYTHONPATH=python /usr/bin/python3 docs/results/theta_r/theta_r_definitions.py OUT_DIR ENSEMBLE...
"""
import csv
import json
import pathlib
import sys

import numpy as np

from unjam.io import load_snapshot

# name: the fitted range as fractions of the box length (walls at 0 and 1) or d̄ margins.
RANGES = {
    "margin5": ("margin", 5.0),        # the program's (surface_wall_margin = 5 d̄)
    "margin10": ("margin", 10.0),
    "central_half": ("fraction", 0.25, 0.75),
    "uphill_half": ("fraction", 0.05, 0.5),
    "downhill_half": ("fraction", 0.5, 0.95),
    "full_width": ("fraction", 0.0, 1.0),
}


def profile(snapshot):
    d = snapshot.disks
    x, y, r = d["x"], d["y"], d["r"]
    length = float(snapshot.attrs["box_length"])
    mean_d = 2 * float(np.mean(r))
    bins = max(1, int(round(length / mean_d)))
    width = length / bins
    k = np.clip((x / width).astype(int), 0, bins - 1)
    h = np.zeros(bins)
    np.maximum.at(h, k, y + r)
    centres = (np.arange(bins) + 0.5) * width
    return centres, h, length, mean_d


def fit_angle(centres, h, lo, hi):
    keep = (centres >= lo) & (centres <= hi) & (h > 0)
    slope, intercept = np.polyfit(centres[keep], h[keep], 1)
    return slope, intercept


def measure(path):
    snap = load_snapshot(path)
    theta_g = float(snap.attrs["tilt_deg"])
    centres, h, length, mean_d = profile(snap)
    row = {"theta_g": theta_g}
    for name, spec in RANGES.items():
        if spec[0] == "margin":
            lo, hi = spec[1] * mean_d, length - spec[1] * mean_d
        else:
            lo, hi = spec[1] * length, spec[2] * length
        slope, intercept = fit_angle(centres, h, lo, hi)
        row[name] = theta_g - np.degrees(np.arctan(slope))
        if name == "margin5":
            # The downhill wall is x = L for θ_g > 0 (SPEC §1: g = |g| (sin θ_g, −cos θ_g));
            # the excess of h over the fitted line within 5 d̄ of each wall, in d̄.
            line = intercept + slope * centres
            downhill = centres > length - 5 * mean_d
            uphill = centres < 5 * mean_d
            row["excess_downhill_d"] = float(np.mean(h[downhill] - line[downhill]) / mean_d)
            row["excess_uphill_d"] = float(np.mean(h[uphill] - line[uphill]) / mean_d)
    return row


def main(out, ensembles):
    rows = []
    for ensemble in ensembles:
        for run in sorted(pathlib.Path(ensemble).glob("runs/tilt/pile*")):
            summary = run / "summary.json"
            if not summary.is_file():
                continue
            s = json.loads(summary.read_text())
            if s.get("status") != "complete":  # a running tilt: its last snapshot is not at rest
                continue
            last = sorted(run.glob("snapshots/step*.h5"))[-1]
            row = {"ensemble": pathlib.Path(ensemble).name, "pile": run.name,
                   "disks": s["disks"], "theta_a": s["theta_a"], "theta_r_program": s["theta_r"]}
            row.update(measure(last))
            rows.append(row)
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "theta_r_definitions.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    names = ["theta_r_program", *RANGES, "excess_downhill_d", "excess_uphill_d"]
    for ensemble in sorted({r["ensemble"] for r in rows}):
        sub = [r for r in rows if r["ensemble"] == ensemble]
        print(f"{ensemble} ({len(sub)} piles, {sub[0]['disks']} disks)")
        for n in names:
            v = np.array([r[n] for r in sub], dtype=float)
            print(f"  {n:16s} {v.mean():7.2f} ± {v.std(ddof=1) if len(v) > 1 else 0:5.2f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
