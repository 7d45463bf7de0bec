"""Memory curve, the fabric's loops (issue 14, item 1): where the fabric's direction switches
in each half cycle, against θ_rev.

The paper finds the weak network's fabric direction Φ^w without hysteresis in 10° cycles and
switching early after each reversal in 18° cycles (a loop), the strong network's Φ^s alike at
both amplitudes. A memory run (memory_curve) cycles twice between ±θ_rev; its half cycles after
the first loading are the unloadings (segments 1, 3: +θ_rev → −θ_rev) and the loadings
(segment 2 and the final reloading up to +θ_rev). Per pile and half cycle, for Φ^w, Φ^s, Φ
(SPEC §5.4–5.5, axial angles in (−90°, 90°]):
- the axis is smoothed over SMOOTH degrees as doubled-angle vectors (single_piles.smooth_axial);
- its switch angle θ_s is the last θ_g of the half cycle where the axis is halfway between its
  directions at the start and at the end of the half cycle (the means over their first and
  last SMOOTH degrees, u₀ and u₁, as doubled-angle vectors): where (u − (u₀ + u₁)/2)·(u₁ − u₀)
  changes sign, linearly interpolated. It does not matter which way the axis turns (through
  0° or through ±90°). NaN if the axis turns by less than MIN_TURN between start and end.
The loop width of a pile is W = mean θ_s of its unloadings − mean θ_s of its loadings: W ≈ 0
when the axis switches at the same inclination both ways (no hysteresis), W > 0 when it
switches before the pile has come back to the inclination where it switched the other way
(the premature switch of the paper's 18° cycles; W = 2θ_rev − 2Δ for a switch Δ after each
reversal, mirror-symmetric). Also W of the ensemble's mean axis (the mean of the piles'
doubled-angle vectors), which the paper's average curves show.
"""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .aggregate import describe  # noqa: E402
from .figures import break_wraps  # noqa: E402
from .single_piles import axial_angle, smooth_axial  # noqa: E402
from .study import rotation_segments  # noqa: E402

COLUMNS = {"phi_w": r"$\Phi^w$", "phi_s": r"$\Phi^s$", "phi": r"$\Phi$"}
SMOOTH = 0.5  # smoothing of the axis before its switch is sought [°]
MIN_TURN = 15.0  # a half cycle's axis turning less than this has no switch [°]


def switch_angle(theta, cos2, sin2):
    """θ where the axis (cos 2α, sin 2α) along θ is last halfway between its start and end
    directions (module doc); NaN if it turns by less than MIN_TURN."""
    theta = np.asarray(theta, dtype=float)
    u = np.stack([np.asarray(cos2, dtype=float), np.asarray(sin2, dtype=float)])
    u0 = u[:, np.abs(theta - theta[0]) <= SMOOTH].mean(axis=1)
    u1 = u[:, np.abs(theta - theta[-1]) <= SMOOTH].mean(axis=1)
    turn = 0.5 * math.degrees(math.atan2(u0[0] * u1[1] - u0[1] * u1[0], u0 @ u1))
    if abs(turn) < MIN_TURN:
        return math.nan
    p = (u - 0.5 * (u0 + u1)[:, None]).T @ (u1 - u0)
    found = np.nonzero(p[:-1] * p[1:] < 0)[0]
    if not found.size:
        return math.nan
    i = found[-1]
    return float(theta[i] + (theta[i + 1] - theta[i]) * p[i] / (p[i] - p[i + 1]))


def axis_switch(theta, angle):
    """(θ_s, the smoothed axis [°]) of axial angles `angle` [°] along one half cycle θ."""
    cos2, sin2 = smooth_axial(theta, angle, SMOOTH)
    return switch_angle(theta, cos2, sin2), axial_angle(cos2, sin2)


def half_cycles(series, final, theta_rev):
    """[(slice, direction)] of the half cycles after the first loading: segments 1–3 and the
    final reloading up to +θ_rev (final: its slice, cut at the aligned length)."""
    out = [(slice(a, b), d) for k, (_, a, b, d) in enumerate(rotation_segments(series))
           if 1 <= k and a < final.start]
    theta = series["theta_g"][final]
    return out + [(slice(final.start, final.start + int(np.sum(theta <= theta_rev))), +1)]


def mean_axis(runs, column, part):
    """The axis [°] of the mean of the piles' doubled-angle vectors over the samples `part`."""
    doubled = np.deg2rad(2.0 * np.array([r.series[column][part] for r in runs], dtype=float))
    return axial_angle(np.cos(doubled).mean(axis=0), np.sin(doubled).mean(axis=0))


def finite_mean(values, axis=None):
    """Mean of the finite values (along `axis`); NaN where there is none (no warning)."""
    values = np.asarray(values, dtype=float)
    finite = np.isfinite(values)
    count = finite.sum(axis=axis)
    return np.where(count > 0, np.where(finite, values, 0.0).sum(axis=axis)
                    / np.maximum(count, 1), math.nan)


def loop_width(theta_s, directions):
    """Mean switch angle of the unloadings (direction −1) minus that of the loadings (+1)."""
    theta_s, directions = np.asarray(theta_s), np.asarray(directions)
    return float(finite_mean(theta_s[directions < 0]) - finite_mean(theta_s[directions > 0]))


def loop_row(theta_rev, runs, final):
    """Per column: the piles' mean ± std of the unloading and loading switch angles and of W,
    and W of the mean axis; and {column: [(θ, mean axis α, θ_s of the mean)] per half cycle}
    for the figure."""
    series = runs[0].series
    parts = half_cycles(series, slice(final.start, min(final.stop, len(runs[0]))), theta_rev)
    directions = [d for _, d in parts]
    row, curves = {}, {}
    for column in COLUMNS:
        per_pile = np.full((len(runs), len(parts)), math.nan)
        of_mean, curves[column] = [], []
        for j, (part, _) in enumerate(parts):
            theta = series["theta_g"][part]
            for k, run in enumerate(runs):
                per_pile[k, j] = axis_switch(theta, run.series[column][part])[0]
            theta_s, axis = axis_switch(theta, mean_axis(runs, column, part))
            of_mean.append(theta_s)
            curves[column].append((theta, axis, theta_s))
        unloading = per_pile[:, np.array(directions) < 0]
        loading = per_pile[:, np.array(directions) > 0]
        for name, values in (("switch_unloading", finite_mean(unloading, axis=1)),
                             ("switch_loading", finite_mean(loading, axis=1)),
                             ("width", [loop_width(p, directions) for p in per_pile])):
            stats = describe(values)
            row[f"{column}_{name}_mean"], row[f"{column}_{name}_std"] = stats.mean, stats.std
        row[f"{column}_width_of_mean"] = loop_width(of_mean, directions)
    return row, curves


def amplitude_panels(count, ncols=5):
    """(figure, axes grid) of `count` panels sharing y, ncols to a row, the rest hidden."""
    nrows = math.ceil(count / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols, 2.6 * nrows), sharey=True,
                             squeeze=False)
    for ax in axes.flat[count:]:
        ax.set_visible(False)
    return fig, axes


def loops_figure(path, column, rows, curves_by_rev):
    """The mean axis of `column` against θ_g per θ_rev (a panel each), unloadings dashed,
    loadings solid, switch angles marked."""
    revs = list(curves_by_rev)
    fig, axes = amplitude_panels(len(revs))
    for ax, rev, row in zip(axes.flat, revs, rows):
        for n, (theta, angle, theta_s) in enumerate(curves_by_rev[rev][column]):
            style = "--" if theta[-1] < theta[0] else "-"
            color = f"C{n}"
            ax.plot(theta, break_wraps(angle, True), style, color=color, linewidth=0.9)
            if math.isfinite(theta_s):
                ax.axvline(theta_s, color=color, linewidth=0.5, linestyle=":")
        ax.set_title(f"θ_rev = {rev:g}°: W = {row[f'{column}_width_mean']:.1f} ± "
                     f"{row[f'{column}_width_std']:.1f}°", fontsize=8)
        ax.set_ylim(-90, 90)
        ax.grid(alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel(f"{COLUMNS[column]} [°]")
    for ax in axes[-1]:
        ax.set_xlabel(r"$\theta_g$ [°]")
    fig.suptitle(f"{COLUMNS[column]} over the half cycles (mean axis of the piles, "
                 f"{SMOOTH:g}° windows): unloadings dashed, loadings and the final reloading "
                 "to +θ_rev solid; dotted: switch angles", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def width_figure(path, revs, rows):
    """W against θ_rev for Φ^w, Φ^s, Φ: the piles' mean ± std and W of the mean axis."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for n, column in enumerate(COLUMNS):
        x = np.asarray(revs) + 0.12 * (n - 1)
        ax.errorbar(x, [r[f"{column}_width_mean"] for r in rows],
                    [r[f"{column}_width_std"] for r in rows], fmt="o", color=f"C{n}",
                    capsize=2, markersize=4, label=f"{COLUMNS[column]}: piles, mean ± std")
        ax.plot(x, [r[f"{column}_width_of_mean"] for r in rows], "x", color=f"C{n}",
                label=f"{COLUMNS[column]}: the mean axis")
    ax.plot(revs, 2 * np.asarray(revs), "k:", linewidth=0.8, label=r"$2\theta_{rev}$")
    ax.set_xlabel(r"$\theta_{rev}$ [°]")
    ax.set_ylabel("loop width W [°]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def write_figures(out, rows, curves_by_rev):
    """memory_loops_<column>.png for Φ^w and Φ^s, memory_loop_width.png."""
    for column in ("phi_w", "phi_s"):
        loops_figure(os.path.join(out, f"memory_loops_{column}.png"), column, rows,
                     curves_by_rev)
    width_figure(os.path.join(out, "memory_loop_width.png"), list(curves_by_rev), rows)
