"""Compaction against the preparation (issue 9): does the densification of the θ_rev = 10°
cycles follow the pile's initial state?

For each ensemble directory given: over its complete `cycle10` runs, C and Z of the settled pile
(its deposition's summary.json), the interior window's C at the start, −ε_V at the end and the
compaction rate (paper.compaction_rate, the least-squares slope of ε_V(t)), mean ± std over the
piles, and the rate against the paper's −2e-5 1/s. Prints a Markdown table.

    PYTHONPATH=python /usr/bin/python3 docs/results/compaction/compaction_preparation.py \\
        LABEL=DIR [LABEL=DIR ...] [--piles N]
"""
import argparse
import pathlib

import numpy as np

from unjam import io, paper

PAPER_RATE_10 = -2e-5  # [1/s]


def runs_of(directory, piles):
    found = []
    for run_dir in sorted((pathlib.Path(directory) / "runs" / "cycle10").glob("pile*"))[:piles]:
        run = io.load_run(run_dir)
        if run.summary.get("status") == "complete":
            found.append(run)
    return found


def deposition(directory, run):
    """summary.json of the deposition of a run's pile."""
    return io.load_run(pathlib.Path(directory) / "piles" / pathlib.Path(run.dir).name).summary


def text(values, digits):
    v = np.asarray(values, dtype=float)
    return f"{v.mean():.{digits}f} ± {v.std(ddof=1):.{digits}f}" if len(v) > 1 else f"{v[0]:.{digits}f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sets", nargs="+", help="LABEL=ENSEMBLE_DIR")
    parser.add_argument("--piles", type=int, default=8, help="at most this many piles of each")
    args = parser.parse_args()
    print("| preparation | piles | C | Z | C window | −ε_V after the cycles | dε_V/dt [1/s] | "
          "rate / paper's |")
    print("|---|---|---|---|---|---|---|---|")
    for item in args.sets:
        label, directory = item.split("=", 1)
        runs = runs_of(directory, args.piles)
        s = [r.series for r in runs]
        settled = [deposition(directory, r) for r in runs]
        rates = [paper.compaction_rate(x) for x in s]
        print(f"| {label} | {len(runs)} | {text([d['solid_fraction'] for d in settled], 4)} | "
              f"{text([d['coordination'] for d in settled], 3)} | "
              f"{text([x['c_window'][0] for x in s], 4)} | "
              f"{text([-x['eps_v'][-1] for x in s], 4)} | {text(rates, 6)} | "
              f"{np.mean(rates) / PAPER_RATE_10:.1f} |")


if __name__ == "__main__":
    main()
