"""Ensemble aggregation (SPEC §6).

1. Alignment (align). All piles of a protocol follow the same θ_g path while they rotate, but
   each stops at its own events: a tilt stops rotating at the pile's avalanche, and an event too
   small to be the avalanche (a rearrangement, SPEC §4) holds the rotation until rest, then it
   resumes from the held angle. A rearrangement's hold is the pile's, not the protocol's: it is
   left out, so that it delays only its pile. The rest is aligned piece by piece (pieces of
   constant segment and branch, item 3): a hold of the protocol sample by sample, a rotation by
   θ_g (each pile's sample nearest to the reference pile's θ_g; the reference is the first pile
   without a rearrangement, and where no pile held, this is the same sample index). The aligned
   curves stop after the first piece whose end is not common to all piles (their θ_g or length
   differ): beyond it the piles no longer follow the same protocol, so an average would mix
   different states. (Rejected: averaging over the piles still present, which biases the tail
   towards the piles with the largest θ_a.)
2. Mean and standard deviation over piles at each sample index; the standard deviation is the
   sample one (ddof = 1), NaN for a single pile. Directions (AXIAL_COLUMNS) are axial data,
   defined modulo 180°: see axial_mean_std.
3. Slide average over windows of θ [1° wide] along each branch. The series is split into
   pieces of constant (segment, branch): a new segment starts at each reversal ±θ_rev, the
   branch flips where |θ_g| passes through 0, so every piece is monotonic in θ_g and is either
   loading or unloading; windows never mix a loading sample with an unloading one.
4. θ_a and θ_r statistics (mean, std, min, max) over the piles' summaries (tilt protocol).
"""

import csv
import dataclasses
import os
import warnings
from dataclasses import dataclass, field

import h5py
import numpy as np

from .columns import AXIAL_COLUMNS, HOLD, INDEX_COLUMNS, OBSERVABLE_COLUMNS, SOLVER_COLUMNS

THETA_G_TOLERANCE = 1e-6  # piles agree on θ_g within this [°]
SLIDE_WINDOW = 1.0  # full width of the slide-average window [°]


@dataclass
class Piece:
    """A maximal run of samples [start, stop) of constant segment and branch."""

    start: int
    stop: int
    segment: int
    branch: int  # +1 loading, −1 unloading, 0 hold


@dataclass
class Stats:
    """Summary statistics of one value over piles."""

    mean: float
    std: float  # sample standard deviation, NaN if n < 2
    min: float
    max: float
    n: int


@dataclass
class EnsembleCurve:
    """Ensemble curves of one protocol, all arrays of length `length`."""

    protocol: str
    piles: list  # pile indices averaged
    length: int
    index: dict  # INDEX_COLUMNS of the alignment's reference run (reference_run)
    mean: dict  # column -> mean over piles
    std: dict  # column -> standard deviation over piles
    slide: dict = field(default_factory=dict)  # column -> slide average of the mean
    slide_std: dict = field(default_factory=dict)  # column -> slide average of the std
    pieces: list = field(default_factory=list)  # [Piece]


def rotation_samples(series):
    """Indices of a run's samples without its rearrangements' holds: the hold pieces that lie
    between two rotation pieces of the same segment and branch."""
    pieces = split_branches(series["segment"], series["branch"])
    keep = np.ones(len(series["segment"]), dtype=bool)
    for before, hold, after in zip(pieces, pieces[1:], pieces[2:]):
        within = before.segment == hold.segment == after.segment
        if within and hold.branch == HOLD and before.branch == after.branch != HOLD:
            keep[hold.start:hold.stop] = False
    return np.nonzero(keep)[0]


def _nearest(sorted_values, targets):
    """Index in sorted_values of the value nearest to each target."""
    if len(sorted_values) == 1:
        return np.zeros(len(targets), dtype=int)
    right = np.clip(np.searchsorted(sorted_values, targets), 1, len(sorted_values) - 1)
    left = right - 1
    return np.where(targets - sorted_values[left] <= sorted_values[right] - targets, left, right)


def _align_rotation(angles, tolerance):
    """(sample indices per pile, whether the piece ends together) of one rotation piece, given
    each pile's θ_g over the piece (angles[0] the reference). The piles' last θ_g agree within
    one sample spacing where the protocol ends the piece (a reversal, a zero crossing), since a
    pile that held is on a shifted grid; they differ by more where a pile's avalanche ends it."""
    direction = 1.0 if angles[0][-1] >= angles[0][0] else -1.0
    ordered = [direction * a for a in angles]
    end = min(a[-1] for a in ordered)
    reference = ordered[0][ordered[0] <= end + tolerance]
    spacing = float(np.median(np.diff(ordered[0]))) if len(ordered[0]) > 1 else 0.0
    together = all(a[-1] - end <= spacing + tolerance for a in ordered)
    return [_nearest(a, reference) for a in ordered], together


def _align_hold(angles, tolerance):
    """(sample indices per pile, whether the piece ends together) of one hold piece: sample by
    sample, none if the piles do not hold at the same θ_g (each at its own avalanche)."""
    if any(abs(a[0] - angles[0][0]) > tolerance for a in angles):
        return [np.zeros(0, dtype=int)] * len(angles), False
    n = min(len(a) for a in angles)
    return [np.arange(n)] * len(angles), all(len(a) == n for a in angles)


def aligned_indices(runs, tolerance=THETA_G_TOLERANCE):
    """Per run, the sample indices of its aligned samples (all of one length); runs[0] is the
    reference (see align)."""
    kept = [rotation_samples(run.series) for run in runs]
    pieces = [split_branches(run.series["segment"][k], run.series["branch"][k])
              for run, k in zip(runs, kept)]
    chosen = [[] for _ in runs]
    for number, piece in enumerate(pieces[0]):
        if any(len(p) <= number or (p[number].segment, p[number].branch)
               != (piece.segment, piece.branch) for p in pieces):
            break
        spans = [k[p[number].start:p[number].stop] for k, p in zip(kept, pieces)]
        angles = [run.series["theta_g"][span] for run, span in zip(runs, spans)]
        method = _align_hold if piece.branch == HOLD else _align_rotation
        picks, together = method(angles, tolerance)
        for out, span, pick in zip(chosen, spans, picks):
            out.append(span[pick])
        if not together:
            break
    return [np.concatenate(c) if c else np.zeros(0, dtype=int) for c in chosen]


def reference_run(runs):
    """Index of the alignment's reference: the first run with the fewest samples in
    rearrangements' holds."""
    held = [len(run) - len(rotation_samples(run.series)) for run in runs]
    return held.index(min(held))


def align(runs, tolerance=THETA_G_TOLERANCE):
    """The runs, in the order given, restricted to their aligned samples (item 1 of the
    module's text)."""
    if not runs or min(len(run) for run in runs) == 0:
        return [dataclasses.replace(run, series={c: v[:0] for c, v in run.series.items()})
                for run in runs]
    first = reference_run(runs)
    order = [first] + [k for k in range(len(runs)) if k != first]
    indices = dict(zip(order, aligned_indices([runs[k] for k in order], tolerance)))
    return [dataclasses.replace(run, series={c: v[indices[k]] for c, v in run.series.items()})
            for k, run in enumerate(runs)]


def stack(runs, column, length):
    """(piles × samples) array of one column over the first `length` samples; NaN if absent."""
    rows = [run.series.get(column, np.full(length, np.nan))[:length] for run in runs]
    return np.array(rows, dtype=float).reshape(len(runs), length)


def wrap_axial(angle):
    """Angles [°] wrapped to (−90°, 90°]."""
    wrapped = np.mod(np.asarray(angle, dtype=float) + 90.0, 180.0) - 90.0
    return np.where(wrapped == -90.0, 90.0, wrapped)


def _nan_mean_std(values):
    """NaN-aware mean and sample std along axis 0; std is NaN where fewer than 2 values."""
    finite = np.isfinite(values)
    count = finite.sum(axis=0)
    total = np.where(finite, values, 0.0).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(count > 0, total / np.maximum(count, 1), np.nan)
        deviation = np.where(finite, values - mean, 0.0)
        variance = (deviation ** 2).sum(axis=0) / (count - 1)
    std = np.where(count > 1, np.sqrt(np.where(count > 1, variance, 0.0)), np.nan)
    return mean, std


def axial_mean_std(values):
    """Mean and sample std along axis 0 of directions [°] defined modulo 180°.

    The reference direction is the half angle of the mean of the doubled-angle unit vectors
    (cos 2α, sin 2α); the deviations from it are wrapped to (−90°, 90°] and averaged
    arithmetically. Without wrapping this is the plain mean and std; with it, +89° and −89°
    average to 90°, not 0°.
    """
    doubled = np.deg2rad(2.0 * values)
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a column of NaN (no contacts): NaN
        reference = 0.5 * np.rad2deg(np.arctan2(np.nanmean(np.sin(doubled), axis=0),
                                                np.nanmean(np.cos(doubled), axis=0)))
    mean_deviation, std = _nan_mean_std(wrap_axial(values - reference))
    return wrap_axial(reference + mean_deviation), std


def mean_std(values, axial=False):
    """Mean and sample std over piles (axis 0), axial for directions."""
    return axial_mean_std(values) if axial else _nan_mean_std(values)


def split_branches(segment, branch):
    """Pieces of constant (segment, branch): monotonic branches split at the reversals and at
    the sign changes of θ_g."""
    segment = np.asarray(segment)
    branch = np.asarray(branch)
    if len(segment) == 0:
        return []
    change = (np.diff(segment) != 0) | (np.diff(branch) != 0)
    bounds = np.concatenate([[0], np.nonzero(change)[0] + 1, [len(segment)]])
    return [Piece(int(a), int(b), int(segment[a]), int(branch[a]))
            for a, b in zip(bounds[:-1], bounds[1:])]


def window_mean(x, y, width=SLIDE_WINDOW):
    """Mean of y over the samples j with |x_j − x_i| ≤ width/2, for each i (NaNs skipped).

    O(n log n): sort by x, then window sums from cumulative sums.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    order = np.argsort(x, kind="stable")
    xs, ys = x[order], y[order]
    ok = np.isfinite(ys) & np.isfinite(xs)
    sums = np.concatenate([[0.0], np.cumsum(np.where(ok, ys, 0.0))])
    counts = np.concatenate([[0], np.cumsum(ok)])
    finite_x = np.isfinite(xs)
    lo = np.searchsorted(xs[finite_x], x - 0.5 * width, "left")
    hi = np.searchsorted(xs[finite_x], x + 0.5 * width, "right")
    n = counts[hi] - counts[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = (sums[hi] - sums[lo]) / n
    return np.where((n > 0) & np.isfinite(x), mean, np.nan)


def slide_average(theta, values, pieces, width=SLIDE_WINDOW, axial=False):
    """Slide average of values over windows of θ [°] within each loading/unloading piece.

    Hold pieces (θ_g fixed, e.g. relaxations) are left as they are: a window in θ would
    average their whole time evolution. Directions are unwrapped along the piece (period 180°)
    before averaging and wrapped back after.
    """
    values = np.asarray(values, dtype=float)
    result = values.copy()
    for piece in pieces:
        if piece.branch == HOLD:
            continue
        part = slice(piece.start, piece.stop)
        y = values[part]
        if axial:
            ok = np.isfinite(y)
            y = y.copy()
            y[ok] = np.rad2deg(np.unwrap(np.deg2rad(2.0 * y[ok]))) / 2.0
        smoothed = window_mean(theta[part], y, width)
        result[part] = wrap_axial(smoothed) if axial else smoothed
    return result


def aggregate_protocol(protocol, runs, width=SLIDE_WINDOW):
    """EnsembleCurve of the runs of one protocol."""
    reference = reference_run(runs)
    runs = align(runs)
    length = len(runs[0])
    first = runs[reference].series
    index = {c: first[c][:length].copy() for c in INDEX_COLUMNS if c in first}
    present = [c for c in OBSERVABLE_COLUMNS + SOLVER_COLUMNS if c in first]
    curve = EnsembleCurve(protocol=protocol, piles=[r.pile for r in runs], length=length,
                          index=index, mean={}, std={})
    for column in present:
        curve.mean[column], curve.std[column] = mean_std(stack(runs, column, length),
                                                         axial=column in AXIAL_COLUMNS)
    curve.pieces = split_branches(index["segment"], index["branch"])
    theta = curve.mean.get("theta", index["theta_g"])
    for column in present:
        axial = column in AXIAL_COLUMNS
        curve.slide[column] = slide_average(theta, curve.mean[column], curve.pieces, width,
                                            axial)
        curve.slide_std[column] = slide_average(theta, curve.std[column], curve.pieces, width)
    return curve


def describe(values):
    """Stats of a list of numbers, NaN and None ignored."""
    data = np.array([v for v in values if v is not None], dtype=float)
    data = data[np.isfinite(data)]
    if data.size == 0:
        return Stats(np.nan, np.nan, np.nan, np.nan, 0)
    std = float(np.std(data, ddof=1)) if data.size > 1 else np.nan
    return Stats(float(data.mean()), std, float(data.min()), float(data.max()), int(data.size))


def angle_statistics(runs):
    """{"theta_a": Stats, "theta_r": Stats} [°] over the summaries of the (tilt) runs."""
    return {key: describe([run.summary.get(key) for run in runs])
            for key in ("theta_a", "theta_r")}


def aggregate_ensemble(ensemble, width=SLIDE_WINDOW):
    """({protocol: EnsembleCurve}, angle Stats of the tilt runs) of a loaded Ensemble."""
    curves = {protocol: aggregate_protocol(protocol, runs, width)
              for protocol, runs in sorted(ensemble.by_protocol.items()) if runs}
    angles = angle_statistics(ensemble.runs("tilt"))
    return curves, angles


def _piece_ids(curve):
    ids = np.zeros(curve.length, dtype=int)
    for k, piece in enumerate(curve.pieces):
        ids[piece.start:piece.stop] = k
    return ids


def write_curve_csv(curve, path):
    """One row per sample: index columns, piece, n_piles, then <col>_mean, _std, _slide."""
    columns = list(curve.mean)
    header = list(curve.index) + ["piece", "n_piles"]
    header += [f"{c}_{kind}" for c in columns for kind in ("mean", "std", "slide")]
    data = [curve.index[c] for c in curve.index]
    data += [_piece_ids(curve), np.full(curve.length, len(curve.piles))]
    for c in columns:
        data += [curve.mean[c], curve.std[c], curve.slide[c]]
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        for row in zip(*data):
            writer.writerow([f"{v:.10g}" for v in row])


def write_hdf5(curves, angles, path):
    """ensemble.h5: /<protocol>/{index,mean,std,slide,slide_std}/<column>, /<protocol>/pieces
    (start, stop, segment, branch), attributes piles and length; /angles/<θ_a|θ_r> attributes
    mean, std, min, max, n."""
    with h5py.File(path, "w") as h5:
        for protocol, curve in curves.items():
            group = h5.create_group(protocol)
            group.attrs["piles"] = np.array(curve.piles, dtype=int)
            group.attrs["length"] = curve.length
            for kind in ("index", "mean", "std", "slide", "slide_std"):
                sub = group.create_group(kind)
                for column, values in getattr(curve, kind).items():
                    sub.create_dataset(column, data=values)
            pieces = [(p.start, p.stop, p.segment, p.branch) for p in curve.pieces]
            group.create_dataset("pieces", data=np.array(pieces, dtype=int).reshape(-1, 4))
        group = h5.create_group("angles")
        for key, stats in angles.items():
            sub = group.create_group(key)
            for name in ("mean", "std", "min", "max", "n"):
                sub.attrs[name] = getattr(stats, name)


def write_aggregates(directory, curves, angles):
    """aggregate/<protocol>.csv and aggregate/ensemble.h5 under the ensemble directory."""
    out = os.path.join(directory, "aggregate")
    os.makedirs(out, exist_ok=True)
    for protocol, curve in curves.items():
        write_curve_csv(curve, os.path.join(out, f"{protocol}.csv"))
    write_hdf5(curves, angles, os.path.join(out, "ensemble.h5"))
    return out


def main(argv=None):
    """`python3 -m unjam.aggregate DIR`: the aggregates of an ensemble into DIR/aggregate/."""
    import argparse

    from . import io

    parser = argparse.ArgumentParser(prog="python3 -m unjam.aggregate", description=main.__doc__)
    parser.add_argument("ensemble_dir", help="directory holding ensemble.json and the runs")
    args = parser.parse_args(argv)
    curves, angles = aggregate_ensemble(io.load_ensemble(args.ensemble_dir))
    write_aggregates(args.ensemble_dir, curves, angles)
    print(os.path.join(args.ensemble_dir, "aggregate"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
