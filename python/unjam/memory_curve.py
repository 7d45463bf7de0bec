"""Memory curve (issue 14, item 1): where the final reloading leaves the reversible branch.

A memory run cycles twice between ±θ_rev, the second cycle's reloading going on from −θ_rev
through θ_rev to the avalanche (presets/studies/memory_curve.toml). Its final segment and the
previous segment that also rotated from −θ_rev towards +θ_rev (segment 2, the first cycle's
reloading) follow the same θ_g(t) up to θ_rev, so sample j of both is at the same θ_g.

Departure rule, per observable y (ν, ε_V, r_c) and per θ_rev:
1. Reference branch of pile k: y_k on the previous reloading as a function of θ_g, continued
   beyond θ_rev by the straight line fitted to its last EXTEND_FIT degrees.
   ε_V is cumulative (the pile compacts from cycle to cycle), so for it both branches are
   taken as increments from their first OFFSET_WINDOW degrees; ν and r_c as they are.
2. d_k(θ_g) = y_k(final) − y_k(reference), smoothed over SMOOTH degrees; D = mean over
   piles.
3. Noise σ = sqrt(mean over the samples with θ_g ≤ θ_rev of var_k(d_k)) / sqrt(K): the
   standard error of D pooled over the reloading range where the branch is reversible by
   hypothesis (a departure before θ_rev inflates σ, which makes the rule conservative).
   Beyond θ_rev the straight continuation is uncertain: σ(θ)² = σ² + mean_k(e_k(θ)²)/K with
   e_k the prediction error of pile k's fitted line (reference_branch).
4. θ_d = the first θ_g of the final reloading from which |D| > K_NOISE σ(θ) holds for the next
   PERSIST degrees; NaN if that never happens before the first pile's avalanche (the end of
   the piles' aligned samples, aggregate.align).
5. Its spread over the ensemble: steps 2–4 repeated on BOOTSTRAP resamples of the K piles
   (drawn with replacement, seeded: the same numbers every time); the 16th and 84th
   percentiles of θ_d (a resample without a departure counts as beyond the avalanche, +∞) and
   the fraction of resamples that find one.
θ_d ≈ θ_rev is a sharp (Kaiser-like) memory of the largest previous inclination; θ_d < θ_rev
means the reloading already differs from the previous one (memory fading); θ_d > θ_rev that
the response continues the reversible branch past θ_rev.

Against the virgin loading: per pile, the mean of ν (r_c) on the final reloading minus ν (r_c)
of the same pile's `tilt` run at the same θ_g, below θ_rev (over VIRGIN_FROM ≤ θ_g ≤ θ_rev)
and above it (θ_rev ≤ θ_g ≤ min(θ_rev + VIRGIN_ABOVE, VIRGIN_TO)). Zero when the cycled
pile responds as the virgin one at the same inclination; a Kaiser-like memory is a response
below the virgin one up to θ_rev and equal to it past θ_rev. The fabric's loops
against θ_rev: memory_fabric.
"""

import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import memory_fabric, paper  # noqa: E402
from .aggregate import align, angle_statistics, describe  # noqa: E402
from .study import mean_std_text, rotation_segments, smooth_along, write_rows  # noqa: E402

OBSERVABLES = {"nu": r"$\nu$ [%]", "eps_v": r"$\varepsilon_V$ increment [$10^{-4}$]",
               "rc": r"$r_c$ [$\bar d$]"}
SCALE = {"nu": 100.0, "eps_v": 1e4, "rc": 1.0}
CUMULATIVE = ("eps_v",)
SMOOTH = 0.5  # smoothing window of d_k [°]
EXTEND_FIT = 2.0  # the reference's continuation is fitted to its last EXTEND_FIT degrees
OFFSET_WINDOW = 0.25  # increments of cumulative observables from their first 0.25° [°]
K_NOISE = 3.0  # departure: |D| > K_NOISE σ ...
PERSIST = 1.0  # ... over PERSIST degrees (longer than most bursts of ν, 0.2–1°)
VIRGIN_FROM = 3.0  # the comparison with the virgin loading starts past its transient [°]
VIRGIN_ABOVE = 4.0  # ... and extends this far above θ_rev [°] ...
VIRGIN_TO = 18.0  # ... but not into the pre-avalanche rise (θ_a ≈ 20–23°) [°]
BOOTSTRAP = 400  # resamples of the piles for θ_d's spread (its percentiles to ~0.1°)
MEMORY_NAME = re.compile(r"^memory")


def reloading_pair(series):
    """(previous, final) sample slices and θ_rev [°]: the final segment and the last earlier
    one starting at the same reversal angle and rotating the same way; None if none."""
    segments = rotation_segments(series)
    theta_g = series["theta_g"]

    def start_angle(start):
        return theta_g[start - 1] if start > 0 else theta_g[0]

    last = segments[-1]
    final_start = start_angle(last[1])
    for seg in reversed(segments[:-1]):
        if seg[3] == last[3] and abs(start_angle(seg[1]) - final_start) < 1e-6:
            return slice(seg[1], seg[2]), slice(last[1], last[2]), abs(final_start)
    return None


def reference_branch(theta_prev, y_prev, theta):
    """(reference, its standard error) at θ: the previous branch y_prev(θ_prev), continued
    beyond its end by the straight line fitted to its last EXTEND_FIT degrees; the error is
    0 on the branch and the fit's prediction error beyond, s √(1/m + (θ − θ̄)²/Σ(θ_i − θ̄)²)
    with s the rms residual of the m fitted samples."""
    ref = np.interp(theta, theta_prev, y_prev)
    error = np.zeros_like(ref)
    beyond = theta > theta_prev[-1]
    if beyond.any():
        fit = (theta_prev >= theta_prev[-1] - EXTEND_FIT) & np.isfinite(y_prev)
        x, y = theta_prev[fit], y_prev[fit]
        slope, intercept = np.polyfit(x, y, 1)
        ref[beyond] = slope * theta[beyond] + intercept
        s = np.sqrt(np.sum((y - slope * x - intercept) ** 2) / max(x.size - 2, 1))
        spread = np.sum((x - x.mean()) ** 2)
        error[beyond] = s * np.sqrt(1.0 / x.size + (theta[beyond] - x.mean()) ** 2 / spread)
    return ref, error


def branch_difference(series, column, prev, final, length):
    """(θ_g, d, standard error of the reference) of the final reloading: final − reference
    branch, smoothed (module doc)."""
    theta_prev = series["theta_g"][prev]
    stop = min(final.stop, length)
    theta = series["theta_g"][final.start:stop]
    y_prev = np.asarray(series[column][prev], dtype=float)
    y_final = np.asarray(series[column][final.start:stop], dtype=float)
    if column in CUMULATIVE:
        y_prev = y_prev - np.nanmean(y_prev[theta_prev <= theta_prev[0] + OFFSET_WINDOW])
        y_final = y_final - np.nanmean(y_final[theta <= theta[0] + OFFSET_WINDOW])
    ref, error = reference_branch(theta_prev, y_prev, theta)
    return theta, smooth_along(theta, y_final - ref, SMOOTH), error


def departure_angle(theta, differences, errors, theta_rev, k_noise=K_NOISE, persist=PERSIST):
    """(θ_d, σ) from the piles' differences d_k(θ) and their references' standard errors
    (rows) on a common increasing θ grid; σ is the pooled noise of the reversible range, to
    which the mean of the references' squared errors over K is added beyond θ_rev."""
    d = np.asarray(differences, dtype=float)
    if d.shape[0] < 2:
        return math.nan, math.nan
    mean = np.nanmean(d, axis=0)
    reversible = theta <= theta_rev
    sigma = math.sqrt(np.nanmean(np.nanvar(d[:, reversible], axis=0, ddof=1)) / d.shape[0])
    noise = np.sqrt(sigma ** 2 + np.mean(np.asarray(errors) ** 2, axis=0) / d.shape[0])
    outside = np.abs(mean) > k_noise * noise
    for i in np.nonzero(outside)[0]:
        window = (theta >= theta[i]) & (theta <= theta[i] + persist)
        if theta[i] + persist <= theta[-1] and outside[window].all():
            return float(theta[i]), sigma
    return math.nan, sigma


def departure_spread(theta, differences, errors, theta_rev, resamples=BOOTSTRAP):
    """(16th, 84th percentile of θ_d, fraction of resamples with a departure) over bootstrap
    resamples of the piles (rows); a resample without a departure counts as +∞, one with
    fewer than 2 distinct piles (no spread to estimate σ from) is drawn again."""
    d = np.asarray(differences, dtype=float)
    e = np.asarray(errors, dtype=float)
    k = d.shape[0]
    if k < 2:
        return math.nan, math.nan, math.nan
    rng = np.random.default_rng(0)
    found = []
    while len(found) < resamples:
        pick = rng.integers(0, k, size=k)
        if np.unique(pick).size < 2:
            continue
        found.append(departure_angle(theta, d[pick], e[pick], theta_rev)[0])
    found = np.nan_to_num(np.array(found), nan=math.inf)
    lo, hi = np.quantile(found, [0.16, 0.84], method="inverted_cdf")
    return float(lo), float(hi), float(np.mean(np.isfinite(found)))


def memory_runs(ensemble):
    """{θ_rev: (aligned runs, previous slice, final slice)} of the memory protocols."""
    found = {}
    for protocol, runs in ensemble.by_protocol.items():
        if not MEMORY_NAME.match(protocol) or not runs:
            continue
        runs = align(runs)
        pair = reloading_pair(runs[0].series)
        if pair is not None:
            found[round(pair[2], 6)] = (protocol, runs, pair[0], pair[1])
    return dict(sorted(found.items()))


def cycles_mask(series, final):
    """Samples after the first loading and before the final reloading: the cycles proper."""
    mask = paper.after_first_loading(series)
    mask[final.start:] = False
    return mask


def cycle_residual(series, mask):
    """Residual stress ratio of the cycles (paper.residual_stress with the pile's own a) over
    the typical max |σ_T/σ_N| of the same samples [-]."""
    res = paper.residual_stress(series, paper.stress_ratio_slope(series), mask)
    return res / np.nanmax(np.abs(series["stress_ratio"][mask]))


def virgin_offset(run, tilt, column, final, lo, hi):
    """Mean over lo ≤ θ_g ≤ hi of `column` on the final reloading (slice `final`) minus the
    virgin loading's (the first segment of the pile's tilt run) at the same θ_g; NaN if
    the range is empty."""
    theta = run.series["theta_g"][final]
    inside = (theta >= lo) & (theta <= hi)
    if not inside.any():
        return math.nan
    _, start, stop, _ = rotation_segments(tilt.series)[0]
    virgin = np.interp(theta[inside], tilt.series["theta_g"][start:stop],
                       tilt.series[column][start:stop])
    return float(np.nanmean(run.series[column][final][inside] - virgin))


def amplitude_row(theta_rev, protocol, runs, prev, final, tilts):
    """The CSV row of one θ_rev; tilts: the piles' tilt runs by pile number."""
    length = len(runs[0])
    row = {"theta_rev": theta_rev, "protocol": protocol, "piles": len(runs)}
    for column in OBSERVABLES:
        pairs = [branch_difference(r.series, column, prev, final, length) for r in runs]
        theta = pairs[0][0]
        differences = np.array([p[1] for p in pairs])
        errors = [p[2] for p in pairs]
        theta_d, sigma = departure_angle(theta, differences, errors, theta_rev)
        lo, hi, fraction = departure_spread(theta, differences, errors, theta_rev)
        row[f"theta_d_{column}"] = theta_d
        row[f"theta_d_{column}_p16"], row[f"theta_d_{column}_p84"] = lo, hi
        row[f"theta_d_{column}_found"] = fraction
        row[f"noise_{column}"] = sigma
    masks = [cycles_mask(r.series, final) for r in runs]
    residual = [cycle_residual(r.series, m) for r, m in zip(runs, masks)]
    lam_mean = [float(np.nanmean(r.series["lambda"][m])) for r, m in zip(runs, masks)]
    lam_max = [float(np.nanmax(r.series["lambda"][m])) for r, m in zip(runs, masks)]
    reloading = slice(final.start, min(final.stop, length))
    ranges = {"below": (VIRGIN_FROM, theta_rev),
              "above": (theta_rev, min(theta_rev + VIRGIN_ABOVE, VIRGIN_TO))}
    virgin = {f"virgin_{column}_{side}": [virgin_offset(r, tilts[r.pile], column, reloading,
                                                        *span)
                                          for r in runs if r.pile in tilts]
              for column in ("nu", "rc") for side, span in ranges.items()}
    for name, values in (("residual", residual), ("lambda_mean", lam_mean),
                         ("lambda_max", lam_max), *virgin.items(),
                         ("theta_a", [r.summary.get("theta_a") for r in runs])):
        stats = describe(values)
        row[f"{name}_mean"], row[f"{name}_std"] = stats.mean, stats.std
    return row


def _reloading_figure(path, column, runs_by_rev, rows, tilts):
    """`column` on the previous (dashed) and final (solid) reloadings and on the virgin
    loading (dotted; not for cumulative columns), mean over piles, a panel per θ_rev."""
    fig, axes = memory_fabric.amplitude_panels(len(runs_by_rev))
    virgin = []
    if column not in CUMULATIVE and tilts:
        aligned = align(list(tilts.values()))
        virgin = [(aligned, slice(*rotation_segments(aligned[0].series)[0][1:3]), ":")]
    for ax, (rev, (_, runs, prev, final)), row in zip(axes.flat, runs_by_rev.items(), rows):
        length = len(runs[0])
        parts = [(runs, prev, "--"), (runs, slice(final.start, min(final.stop, length)), "-")]
        for source, part, style in parts + virgin:
            theta = source[0].series["theta_g"][part]
            y = np.nanmean([r.series[column][part] for r in source], axis=0)
            if column in CUMULATIVE:
                y = y - np.nanmean(y[theta <= theta[0] + OFFSET_WINDOW])
            ax.plot(theta, smooth_along(theta, y, SMOOTH) * SCALE[column], style,
                    color="k" if style == ":" else None, linewidth=0.9)
        ax.axvline(rev, color="0.5", linewidth=0.6)
        theta_d = row[f"theta_d_{column}"]
        if math.isfinite(theta_d):
            ax.axvline(theta_d, color="r", linewidth=0.6, linestyle="--")
        ax.set_title(f"θ_rev = {rev:g}°: θ_d = {theta_d:.1f}°", fontsize=8)
        ax.grid(alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel(OBSERVABLES[column])
    for ax in axes[-1]:
        ax.set_xlabel(r"$\theta_g$ [°]")
    fig.suptitle("Reloading from −θ_rev (mean over piles, 0.5° windows): the first cycle's "
                 "dashed, the final one to the avalanche solid, the virgin loading (tilt) "
                 "dotted; gray: θ_rev, red: θ_d", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _summary_figure(path, rows, tilt):
    """θ_d against θ_rev per observable; θ_a, residual stress ratio and Λ against θ_rev."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    revs = np.array([r["theta_rev"] for r in rows])
    ax = axes[0]
    top = max(r["theta_a_mean"] for r in rows)
    for n, (column, marker, size) in enumerate(zip(OBSERVABLES, "osD", (10, 7, 4))):
        x = revs + 0.15 * (n - 1)
        line, = ax.plot(x, [r[f"theta_d_{column}"] for r in rows], marker, label=column,
                        fillstyle="none", markersize=size)
        # the bootstrap 16–84 % interval; "no departure" (+∞) drawn up to the avalanche
        ax.vlines(x, [min(r[f"theta_d_{column}_p16"], top) for r in rows],
                  [min(r[f"theta_d_{column}_p84"], top) for r in rows], color=line.get_color(),
                  linewidth=0.8)
    ax.plot(revs, revs, "k:", label=r"$\theta_d = \theta_{rev}$")
    ax.set_xlabel(r"$\theta_{rev}$ [°]")
    ax.set_ylabel(r"departure angle $\theta_d$ [°]")
    ax.legend(fontsize=8)
    ax = axes[1]
    ax.errorbar(revs, [r["theta_a_mean"] for r in rows], [r["theta_a_std"] for r in rows],
                fmt="o", capsize=3, label=r"$\theta_a$ of the final loading")
    if tilt.n:
        ax.axhspan(tilt.mean - (tilt.std if tilt.n > 1 else 0),
                   tilt.mean + (tilt.std if tilt.n > 1 else 0), color="0.85",
                   label=r"$\theta_a$ of tilt (mean ± std)")
        ax.axhline(tilt.mean, color="0.5")
    ax.set_xlabel(r"$\theta_{rev}$ [°]")
    ax.set_ylabel(r"$\theta_a$ [°]")
    ax.legend(fontsize=8)
    ax = axes[2]
    ax.errorbar(revs, [100 * r["residual_mean"] for r in rows],
                [100 * r["residual_std"] for r in rows], fmt="o", capsize=3,
                label=r"$(\sigma_T/\sigma_N)_{res}$ / typical [%]")
    ax.errorbar(revs, [100 * r["lambda_mean_mean"] for r in rows],
                [100 * r["lambda_mean_std"] for r in rows], fmt="s", capsize=3,
                label=r"$\Lambda$ mean over the cycles [%]")
    ax.errorbar(revs, [100 * r["lambda_max_mean"] for r in rows],
                [100 * r["lambda_max_std"] for r in rows], fmt="^", capsize=3,
                label=r"$\Lambda$ max over the cycles [%]")
    ax.set_xlabel(r"$\theta_{rev}$ [°]")
    ax.legend(fontsize=8)
    for a in axes:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def run_study(ensembles, out):
    """memory_curve.csv and two figures in `out`; returns the lines to print."""
    ensemble = ensembles[0]
    runs_by_rev = memory_runs(ensemble)
    if not runs_by_rev:
        raise SystemExit(f"{ensemble.dir}: no complete memory* runs")
    tilts = {r.pile: r for r in ensemble.runs("tilt")}
    rows, loops = [], {}
    for rev, entry in runs_by_rev.items():
        row = amplitude_row(rev, *entry, tilts)
        loop, loops[rev] = memory_fabric.loop_row(rev, entry[1], entry[3])
        rows.append({**row, **loop})
    write_rows(os.path.join(out, "memory_curve.csv"), rows)
    memory_fabric.write_figures(out, rows, loops)
    tilt = angle_statistics(ensemble.runs("tilt"))["theta_a"]
    _summary_figure(os.path.join(out, "memory_summary.png"), rows, tilt)
    for column in OBSERVABLES:
        _reloading_figure(os.path.join(out, f"memory_reloading_{column}.png"), column,
                          runs_by_rev, rows, tilts)
    lines = [f"tilt θ_a: {tilt.mean:.2f} ± {tilt.std:.2f}° (n = {tilt.n})"]
    for r in rows:
        spans = ", ".join(f"{c} {r[f'theta_d_{c}']:6.2f} [{r[f'theta_d_{c}_p16']:.1f}, "
                          f"{r[f'theta_d_{c}_p84']:.1f}]" for c in OBSERVABLES)
        lines.append(f"θ_rev {r['theta_rev']:4g}°: θ_d {spans}°; θ_a "
                     f"{r['theta_a_mean']:.2f} ± {r['theta_a_std']:.2f}°; res "
                     f"{100 * r['residual_mean']:.2f} %; Λ {r['lambda_mean_mean']:.4f} "
                     f"(max {r['lambda_max_mean']:.4f}); ν − virgin below/above θ_rev "
                     f"{100 * r['virgin_nu_below_mean']:.2f}, "
                     f"{100 * r['virgin_nu_above_mean']:.2f} %; "
                     f"W(Φ^w) {r['phi_w_width_mean']:.1f} ± {r['phi_w_width_std']:.1f}°, "
                     f"W(Φ^s) {r['phi_s_width_mean']:.1f} ± {r['phi_s_width_std']:.1f}°; "
                     f"piles {r['piles']}")
    lines.append("residual over all amplitudes: " + mean_std_text([r["residual_mean"]
                                                                  for r in rows]))
    lines.append(os.path.join(out, "memory_curve.csv"))
    return lines
