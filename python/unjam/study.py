"""Studies beyond the paper (issue 14), one subcommand each:

    python3 -m unjam.study memory DIR [-o OUT]   # memory curve: cycles at θ_rev, reloading
    python3 -m unjam.study piles DIR... [-o OUT] # reversal signatures pile by pile
    python3 -m unjam.study long DIR [-o OUT]     # long cycling: compaction against cycles
    python3 -m unjam.study rates DIR... [-o OUT] # rate, time step, tolerance (issue 9)

DIR is an ensemble directory (presets/studies/*.toml run with `unjam ensemble`); OUT (default
DIR/study-<name>) receives the study's CSV files and PNG figures. The analyses are in
memory_curve.py, single_piles.py, long_cycling.py and rate_study.py; this module holds what
they share.
"""

import argparse
import csv
import os
import sys

import numpy as np

from . import io
from .aggregate import split_branches, window_mean
from .columns import HOLD


def rotation_segments(series):
    """[(segment, start, stop, direction)] of the samples of each protocol segment, with
    direction the sign of θ_g's change over the segment (+1 towards +θ, −1, 0 held)."""
    segment = np.asarray(series["segment"])
    theta_g = np.asarray(series["theta_g"])
    out = []
    for piece in split_branches(segment, np.zeros_like(segment)):
        before = theta_g[piece.start - 1] if piece.start > 0 else theta_g[piece.start]
        change = theta_g[piece.stop - 1] - before
        out.append((piece.segment, piece.start, piece.stop, int(np.sign(round(change, 9)))))
    return out


def reversals(series):
    """Sample indices where the rotation reverses: the last sample of a segment followed by
    one rotating the other way."""
    segments = rotation_segments(series)
    return [a[2] - 1 for a, b in zip(segments, segments[1:])
            if a[3] != 0 and b[3] == -a[3]]


def smooth_along(theta, values, width):
    """Mean of values over windows of θ [°] of full width `width` within each monotonic piece
    of a rotation (θ_g changes direction only at reversals)."""
    values = np.asarray(values, dtype=float)
    out = values.copy()
    theta = np.asarray(theta, dtype=float)
    direction = np.sign(np.diff(theta, prepend=theta[0]))
    direction[0] = direction[1] if len(direction) > 1 else 0
    for piece in split_branches(direction, np.zeros_like(direction)):
        if piece.segment == HOLD:
            continue
        part = slice(piece.start, piece.stop)
        out[part] = window_mean(theta[part], values[part], width)
    return out


def mean_std_text(values, digits=3):
    """'mean ± std (n)' of the finite values."""
    data = np.asarray([v for v in values if v is not None], dtype=float)
    data = data[np.isfinite(data)]
    if data.size == 0:
        return "n/a"
    std = np.std(data, ddof=1) if data.size > 1 else float("nan")
    return f"{data.mean():.{digits}g} ± {std:.{digits}g} (n = {data.size})"


def write_rows(path, rows):
    """A list of dicts as CSV, the header every key in order of appearance (empty cells where
    a row lacks one); floats with 6 digits."""
    header = list(dict.fromkeys(k for row in rows for k in row))
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        for row in rows:
            writer.writerow([f"{v:.6g}" if isinstance(v, float) else v
                             for v in (row.get(k, "") for k in header)])


def output_dir(args, name):
    out = args.output or os.path.join(args.dirs[0], f"study-{name}")
    os.makedirs(out, exist_ok=True)
    return out


def main(argv=None):
    from . import long_cycling, memory_curve, rate_study, single_piles

    studies = {"memory": memory_curve.run_study, "piles": single_piles.run_study,
               "long": long_cycling.run_study, "rates": rate_study.run_study}
    parser = argparse.ArgumentParser(prog="python3 -m unjam.study", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", choices=sorted(studies))
    parser.add_argument("dirs", nargs="+",
                        help="ensemble directories (piles, rates: one or more)")
    parser.add_argument("-o", "--output", help="output directory (default DIR/study-NAME)")
    parser.add_argument("--include-running", action="store_true",
                        help="also use unfinished runs, their samples so far (they truncate "
                             "the curves; long: their last, partial cycle is left out)")
    args = parser.parse_args(argv)
    for d in args.dirs:
        if not os.path.isdir(d):
            parser.error(f"{d} is not a directory")
    if args.study not in ("piles", "rates") and len(args.dirs) != 1:
        parser.error(f"{args.study} takes one ensemble directory")
    ensembles = [io.load_ensemble(d, include_running=args.include_running) for d in args.dirs]
    out = output_dir(args, args.study)
    for line in studies[args.study](ensembles, out):
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
