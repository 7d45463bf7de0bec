"""Where the θ_rev = 18° cycles compact the pile (issue 9: −ε_V after them is ten times the
paper's ≈ 1e-3, and Z varies by more than its 1 %).

For every pile whose `cycle18` run is complete: −ε_V at the end, the relative rise of the
interior window's C over the run (is the compaction the bulk's or the surface's?), the change of ε_V summed over
the samples where |θ_g| ≤ SPLIT and where |θ_g| > SPLIT, the largest E_k of the run (per grain,
m̄ g d̄), and the range of Z per pile as the report measures it ((max − min)/mean of the 1°
slide average); then the correlations over the piles. Then the two amplitudes side by side, over
the piles whose `cycle10` run is complete too: −ε_V and the compaction rate (paper.compaction_rate)
at 10° and 18°, their ratios per pile, and both against what the paper's own rates imply over
our runs' durations (−2e-5 and −7e-5 1/s, its text: "of the order of 1e-3" for both). Prints a
table and the summary lines.

    PYTHONPATH=python /usr/bin/python3 docs/results/paper/cycle18_compaction.py ENSEMBLE [SPLIT]
"""
import pathlib
import sys

import numpy as np

from unjam import io, paper

SPLIT = 15.0  # [°]: the angle below which the paper sees the pile contract (θ ≲ θ_r)
PAPER_RATE = {"cycle10": -2e-5, "cycle18": -7e-5}  # the paper's dε_V/dt [1/s]


def pile_row(run):
    s = run.series
    step_change = np.diff(s["eps_v"])
    beyond = np.abs(s["theta_g"][1:]) > SPLIT
    z = paper.run_slide(run, "z")
    return {"eps_v": -s["eps_v"][-1], "below": step_change[~beyond].sum(),
            "beyond": step_change[beyond].sum(), "ek_max": float(np.max(s["ek"])),
            "z_range": float((np.nanmax(z) - np.nanmin(z)) / np.nanmean(z)),
            "c_rise": s["c_window"][-1] / s["c_window"][0] - 1.0}


def complete_runs(ensemble, protocol):
    """{pile directory name: Run} of the complete runs of a protocol."""
    runs = {}
    for directory in sorted((pathlib.Path(ensemble) / "runs" / protocol).glob("pile*")):
        run = io.load_run(directory)
        if run.summary.get("status") == "complete":
            runs[directory.name] = run
    return runs


def amplitudes(ensemble):
    """−ε_V and dε_V/dt at θ_rev = 10° and 18° on the same piles, against the paper's rates."""
    by = {p: complete_runs(ensemble, p) for p in PAPER_RATE}
    piles = sorted(set(by["cycle10"]) & set(by["cycle18"]))
    if not piles:
        return
    value = {}
    for protocol, runs in by.items():
        value[protocol] = {
            "eps_v": np.array([-runs[k].series["eps_v"][-1] for k in piles]),
            "rate": np.array([paper.compaction_rate(runs[k].series) for k in piles]),
            "duration": np.array([runs[k].series["time"][-1] for k in piles])}
    for name, label in (("eps_v", "−ε_V"), ("rate", "dε_V/dt")):
        ratio = value["cycle18"][name] / value["cycle10"][name]
        print(f"{len(piles)} piles: {label} 18° / 10° per pile {ratio.mean():.2f} ± "
              f"{ratio.std(ddof=1):.2f} (median {np.median(ratio):.2f}); ratio of the means "
              f"{value['cycle18'][name].mean() / value['cycle10'][name].mean():.2f}; "
              f"the paper's rates: {PAPER_RATE['cycle18'] / PAPER_RATE['cycle10']:.2f}")
    for protocol, v in value.items():
        implied = -PAPER_RATE[protocol] * v["duration"].mean()
        print(f"{protocol}: −ε_V {v['eps_v'].mean():.4f}, rate {v['rate'].mean():.3g} 1/s over "
              f"{v['duration'].mean():.1f} s; the paper's rate over that time gives −ε_V "
              f"{implied:.2g}: ours is {v['eps_v'].mean() / implied:.1f} times it, and our rate "
              f"{v['rate'].mean() / PAPER_RATE[protocol]:.1f} times the paper's")


def main(ensemble):
    rows = []
    for directory in sorted((pathlib.Path(ensemble) / "runs" / "cycle18").glob("pile*")):
        run = io.load_run(directory)
        if run.summary.get("status") == "complete":
            rows.append(pile_row(run))
            r = rows[-1]
            print(f"{directory.name}  −ε_V {r['eps_v']:.4f}  Δε_V |θ| ≤ {SPLIT:g}° {r['below']:+.4f}"
                  f"  > {SPLIT:g}° {r['beyond']:+.4f}  E_k max {r['ek_max']:.1e}"
                  f"  Z range {r['z_range']:.3f}  C window rise {r['c_rise']:+.4f}")
    column = {k: np.array([r[k] for r in rows]) for k in rows[0]}
    share = column["below"].sum() / (column["below"] + column["beyond"]).sum()
    print(f"{len(rows)} piles: −ε_V {column['eps_v'].mean():.4f} ± {column['eps_v'].std(ddof=1):.4f};"
          f" the share of it made while |θ| ≤ {SPLIT:g}°: {share:.0%};"
          f" Δε_V beyond {SPLIT:g}° {column['beyond'].mean():+.4f} per pile")
    r_ek = np.corrcoef(column["eps_v"], np.log(column["ek_max"]))[0, 1]
    r_z = np.corrcoef(column["eps_v"], column["z_range"])[0, 1]
    excess = column["c_rise"] - column["eps_v"]
    print(f"the interior window's C rises by −ε_V {excess.mean():+.4f} ± {excess.std(ddof=1):.4f}"
          f" (largest |difference| {np.abs(excess).max():.4f})")
    print(f"correlation over the piles of −ε_V with log(E_k max) {r_ek:.2f},"
          f" with the range of Z {r_z:.2f}; Z range per pile {column['z_range'].mean():.3f}")
    amplitudes(ensemble)


if __name__ == "__main__":
    SPLIT = float(sys.argv[2]) if len(sys.argv) > 2 else SPLIT
    main(sys.argv[1])
