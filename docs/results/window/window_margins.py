"""a of σ_T/σ_N ≈ a tanθ from the whole pile and from the interior window, against the margin.

    PYTHONPATH=python UNJAM_BUILD_DIR=build /usr/bin/python3 \
        docs/results/window/window_margins.py ENSEMBLE_DIR OUT_DIR [MARGIN ...]

For every tilt run of the ensemble, the snapshots of its first loading (every
output.snapshot_every steps) are measured again by the program's own measure_sample
(unjam.measure) with measure.window_margin set to each MARGIN [d̄]: the window columns
(stress_ratio_win, volume_win) are the C++ ones, at margins the run did not use. a is then
fitted per pile as the report fits it (paper.stress_ratio_slope: least squares through 0 over
the first loading), here over the snapshots; the whole pile's a is fitted both over the same
snapshots and over the run's series.csv (every sample), which tells what the sparser sampling
costs. Writes OUT_DIR/a_vs_margin.csv, OUT_DIR/wall_loads.csv and OUT_DIR/a_vs_margin.png.
"""

import csv
import glob
import math
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import unjam  # noqa: E402
from unjam import paper  # noqa: E402
from unjam.io import load_ensemble  # noqa: E402

MARGINS = (0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 10.0)
WALLS = ("bottom", "left", "right")
WALL_ANGLES = (5.0, 10.0, 15.0, 20.0)  # θ_g [°] where the wall loads are tabulated


def config_for(margin):
    # Only the [measure] keys matter to unjam.measure; the pile's size comes from the snapshot.
    return unjam.Config.parse(f'preset = "quick"\n[measure]\nwindow_margin = {margin}\n')


def first_loading_snapshots(run):
    """The snapshot files of the run's first loading, with their series row."""
    series = run.series
    rows = {int(step): k for k, step in enumerate(series["step"])}
    loading = paper.first_loading(series)
    chosen = []
    for path in sorted(glob.glob(os.path.join(run.dir, "snapshots", "*.h5"))):
        world = unjam.load(path)
        k = rows.get(world.step_count)
        if k is not None and loading[k]:
            chosen.append((world, k))
    return chosen


def measure_pile(run, configs):
    """Per margin: {theta, stress_ratio, stress_ratio_win, volume_win, walls ...} over the
    snapshots of the first loading."""
    out = {m: {"theta": [], "stress_ratio": [], "stress_ratio_win": [], "volume": [],
               "volume_win": [], "theta_g": [], "weight": []} for m in configs}
    for world, _ in first_loading_snapshots(run):
        weight = float(np.sum(world.disks["m"])) * world.gravity
        for m, config in configs.items():
            obs = unjam.measure(world, config)
            o = out[m]
            for key in ("theta", "stress_ratio", "stress_ratio_win", "volume", "volume_win"):
                o[key].append(obs[key])
            o["theta_g"].append(world.tilt_deg)
            o["weight"].append(weight)
            for wall in WALLS:
                for axis in ("fx", "fy"):
                    o.setdefault(f"wall_{wall}_{axis}", []).append(obs[f"wall_{wall}_{axis}"])
    return {m: {k: np.asarray(v, dtype=float) for k, v in o.items()} for m, o in out.items()}


def fit(values, column):
    """a over the given samples (all on the first loading)."""
    return paper.slope_through_origin(np.tan(np.deg2rad(values["theta"])), values[column])


def mean_std(values):
    v = np.asarray([x for x in values if math.isfinite(x)])
    if v.size == 0:
        return math.nan, math.nan, 0
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else math.nan, int(v.size)


def wall_rows(per_pile, margin):
    """Wall loads / W at the snapshots nearest each of WALL_ANGLES, mean over piles."""
    rows = []
    for angle in WALL_ANGLES:
        picked = []
        for values in per_pile:
            v = values[margin]
            if v["theta_g"].size == 0:
                continue
            k = int(np.argmin(np.abs(v["theta_g"] - angle)))
            if abs(v["theta_g"][k] - angle) > 0.3:
                continue
            picked.append({key: v[key][k] / v["weight"][k] for key in v
                           if key.startswith("wall_")} | {"theta_g": v["theta_g"][k]})
        if not picked:
            continue
        row = {"theta_g": angle, "piles": len(picked)}
        for key in picked[0]:
            if key.startswith("wall_"):
                row[key + "_per_W"] = float(np.mean([p[key] for p in picked]))
        row["sin_theta_g"] = math.sin(math.radians(angle))
        rows.append(row)
    return rows


def main(argv):
    ensemble_dir, out_dir = argv[1], argv[2]
    margins = tuple(float(m) for m in argv[3:]) or MARGINS
    os.makedirs(out_dir, exist_ok=True)
    runs = load_ensemble(ensemble_dir).runs("tilt")
    configs = {m: config_for(m) for m in margins}
    per_pile = [measure_pile(run, configs) for run in runs]
    series_a = [paper.stress_ratio_slope(run.series) for run in runs]
    series_a_win = [paper.stress_ratio_slope(run.series, "stress_ratio_win")
                    if "stress_ratio_win" in run.series else math.nan for run in runs]
    whole = mean_std([fit(p[margins[0]], "stress_ratio") for p in per_pile])
    rows = []
    for m in margins:
        a = mean_std([fit(p[m], "stress_ratio_win") for p in per_pile])
        share = mean_std([float(np.nanmean(p[m]["volume_win"] / p[m]["volume"]))
                          for p in per_pile])
        rows.append({"margin_d": m, "a_window": a[0], "a_window_std": a[1], "piles": a[2],
                     "window_area_fraction": share[0], "a_whole_snapshots": whole[0],
                     "a_whole_snapshots_std": whole[1]})
    s, sw = mean_std(series_a), mean_std(series_a_win)
    with open(os.path.join(out_dir, "a_vs_margin.csv"), "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        for row in rows:
            writer.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v)
                             for k, v in row.items()})
        handle.write(f"# whole pile, series.csv (every sample): a = {s[0]:.4f} ± {s[1]:.4f} "
                     f"over {s[2]} piles\n")
        handle.write(f"# window of the run (its measure.window_margin), series.csv: "
                     f"a = {sw[0]:.4f} ± {sw[1]:.4f} over {sw[2]} piles\n")
        handle.write(f"# snapshots per pile on the first loading: "
                     f"{[int(p[margins[0]]['theta'].size) for p in per_pile]}\n")
    walls = wall_rows(per_pile, margins[0])
    if walls:
        with open(os.path.join(out_dir, "wall_loads.csv"), "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(walls[0]))
            writer.writeheader()
            for row in walls:
                writer.writerow({k: (f"{v:.5g}" if isinstance(v, float) else v)
                                 for k, v in row.items()})
    disks = runs[0].config.get("pile", {}).get("disks", "?")
    draw(rows, s, os.path.join(out_dir, "a_vs_margin.png"), f"{disks} disks")
    for row in rows:
        print(row)
    print("series: whole", s, "window", sw)


def draw(rows, series_whole, path, piles):
    fig, ax = plt.subplots(figsize=(6, 4))
    m = np.array([r["margin_d"] for r in rows])
    a = np.array([r["a_window"] for r in rows])
    e = np.array([r["a_window_std"] for r in rows])
    ok = np.isfinite(a)
    ax.errorbar(m[ok], a[ok], yerr=e[ok], fmt="o-", capsize=3,
                label="interior window (mean ± std over piles)")
    ax.axhline(series_whole[0], color="k", ls="--",
               label=f"whole pile, series.csv: {series_whole[0]:.3f}")
    ax.axhline(paper.PAPER_A, color="r", ls=":", label=f"paper: {paper.PAPER_A}")
    for mi, ai, ri in zip(m[ok], a[ok], [r for r, o in zip(rows, ok) if o]):
        ax.annotate(f"{100 * ri['window_area_fraction']:.0f}%", (mi, ai),
                    textcoords="offset points", xytext=(4, -12), fontsize=7)
    ax.set_xlabel("window margin from walls, floor and surface [d̄]")
    ax.set_ylabel("a in σ_T/σ_N ≈ a tan θ (first loading)")
    ax.set_title(f"tilt, {piles}: % = window area / pile area", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main(sys.argv)
