"""Single piles (issue 14, item 2): the signatures of a reversal, pile by pile and on average.

For each reversal of each cycling run (the last sample of a segment followed by one rotating
the other way), with Δ = |θ_g − θ_rev| the angle unloaded since the reversal:
- ν_before, r_c,before: means over the last WINDOW degrees before the reversal;
- ν(Δ), r_c(Δ) at Δ = 1° and 2°: means over WINDOW degrees centred there;
- Δ_½(ν), Δ_½(r_c): the first Δ where the WINDOW-smoothed value falls to half its value
  before the reversal (NaN if it does not within the segment);
- the jump of Φ^w (fabric direction of the weak network, SPEC §5.5) on the branch that the
  reversal starts: Φ^w smoothed over PHI_SMOOTH degrees as an axial angle (the mean of the
  doubled-angle vectors), the largest rotation over JUMP_SPAN degrees of θ_g,
  J = max |Φ^w(θ + JUMP_SPAN) − Φ^w(θ)| in [0°, 90°], and where it starts, Δ_J.
The same numbers of the ensemble mean curve (aggregate.aggregate_protocol; Φ^w averaged as
axial data) tell which signature survives averaging: a per-pile J well above the mean
curve's J with a wide spread of Δ_J is a sharp jump in every pile smeared by the average; a
mean-curve J equal to the per-pile one is a jump at the same place in every pile. The mean of
axes can also jump where no pile does: where the piles' axes spread so that their mean
doubled-angle vector is short (its length R, axial_resultant, near 0), the mean direction
turns fast; R at the middle of the mean curve's jump is reported with it.
"""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .aggregate import aggregate_protocol, align, describe, wrap_axial  # noqa: E402
from .figures import break_wraps  # noqa: E402
from .study import mean_std_text, reversals, rotation_segments, smooth_along  # noqa: E402
from .study import write_rows  # noqa: E402

WINDOW = 0.25  # averaging window [°]
AFTER = (1.0, 2.0)  # unloading angles Δ at which ν and r_c are read [°]
PHI_SMOOTH = 0.5  # smoothing of Φ^w before the jump is sought [°]
JUMP_SPAN = 1.0  # the jump of Φ^w is its largest change over this span of θ_g [°]
NU_DROP = 0.25  # "ν drops to zero": ν(2°) below this fraction of ν_before
RC_FEW = 5.0  # "r_c collapses to a few d̄": r_c(2°) below this [d̄]


def segments_around(series, index):
    """Slices of the segments that end at sample `index` and start after it."""
    segments = rotation_segments(series)
    before = next(slice(a, b) for _, a, b, _ in segments if b == index + 1)
    after = next((slice(a, b) for _, a, b, _ in segments if a == index + 1),
                 slice(index + 1, index + 1))
    return before, after


def smooth_axial(theta, angle, width):
    """(cos 2α, sin 2α) of axial angles α [°] (period 180°) smoothed over windows of θ of
    full width `width` (study.smooth_along): the doubled-angle vectors average without the
    ±90° wrap."""
    doubled = np.deg2rad(2.0 * np.asarray(angle, dtype=float))
    return (smooth_along(theta, np.cos(doubled), width),
            smooth_along(theta, np.sin(doubled), width))


def axial_angle(cos2, sin2):
    """The axial angle [°] in (−90°, 90°] of a doubled-angle vector."""
    return wrap_axial(0.5 * np.rad2deg(np.arctan2(sin2, cos2)))


def half_angle(delta, values, before):
    """First Δ where the smoothed values are ≤ before/2; NaN if never."""
    smoothed = smooth_along(delta, values, WINDOW)
    below = np.nonzero(smoothed <= 0.5 * before)[0]
    return float(delta[below[0]]) if below.size else math.nan


def largest_axial_change(theta, cos2, sin2, span=JUMP_SPAN):
    """(max over θ of the rotation |α(θ + span) − α(θ)| [°] in [0°, 90°], θ where it starts)
    of an axial angle α given as doubled-angle vectors along a monotonic θ."""
    theta = np.asarray(theta, dtype=float)
    order = np.argsort(theta)
    t, c, s = theta[order], cos2[order], sin2[order]
    c_ahead = np.interp(t + span, t, c, right=np.nan)
    s_ahead = np.interp(t + span, t, s, right=np.nan)
    change = np.abs(0.5 * np.rad2deg(np.arctan2(c * s_ahead - s * c_ahead,
                                                c * c_ahead + s * s_ahead)))
    if not np.isfinite(change).any():
        return math.nan, math.nan
    k = int(np.nanargmax(change))
    return float(change[k]), float(t[k])


def reversal_signature(series, index):
    """The numbers of the module docstring for the reversal at sample `index`."""
    theta_g = series["theta_g"]
    rev = theta_g[index]
    before, part = segments_around(series, index)
    near = np.abs(theta_g[before] - rev) <= WINDOW
    delta = np.abs(theta_g[part] - rev)
    row = {"theta_rev": float(rev)}
    for column, name in (("nu", "nu"), ("rc", "rc")):
        values = series[column][part]
        row[f"{name}_before"] = float(np.nanmean(series[column][before][near]))
        for d in AFTER:
            window = np.abs(delta - d) <= 0.5 * WINDOW
            row[f"{name}_{d:g}deg"] = float(np.nanmean(values[window])) if window.any() \
                else math.nan
        row[f"{name}_half_angle"] = half_angle(delta, values, row[f"{name}_before"])
    cos2, sin2 = smooth_axial(delta, series["phi_w"][part], PHI_SMOOTH)
    row["phi_w_jump"], start = largest_axial_change(delta, cos2, sin2)
    row["phi_w_jump_at"] = start
    return row


def run_rows(series, source, protocol, pile):
    rows = []
    for n, index in enumerate(reversals(series)):
        rows.append({"source": source, "protocol": protocol, "pile": pile, "reversal": n,
                     **reversal_signature(series, index)})
    return rows


def cycling_protocols(ensemble):
    """Protocols whose runs reverse at least once, with their runs."""
    return {p: runs for p, runs in sorted(ensemble.by_protocol.items())
            if runs and reversals(runs[0].series)}


def axial_resultant(runs):
    """Per sample of aligned runs (aggregate.align), the length R in [0, 1] of the mean over
    piles of the doubled-angle unit vectors of Φ^w: 1 when all piles agree, near 0 when their
    axes spread over all directions (then the mean direction is ill-defined and can turn fast
    without any pile turning)."""
    doubled = np.deg2rad(2.0 * np.array([r.series["phi_w"] for r in runs]))
    return np.hypot(np.nanmean(np.cos(doubled), axis=0), np.nanmean(np.sin(doubled), axis=0))


def add_resultant(mean_rows, curve, runs):
    """Each mean-curve row gets R (axial_resultant) at the middle of its Φ^w jump."""
    resultant = axial_resultant(align(runs))
    theta_g = curve.index["theta_g"]
    for row, index in zip(mean_rows, reversals(curve.index)):
        _, part = segments_around(curve.index, index)
        delta = np.abs(theta_g[part] - theta_g[index])
        middle = row["phi_w_jump_at"] + 0.5 * JUMP_SPAN
        row["phi_w_resultant"] = (float(resultant[part][np.argmin(np.abs(delta - middle))])
                                  if np.isfinite(middle) else math.nan)
    return mean_rows


METRICS = ("nu_before", "nu_1deg", "nu_2deg", "nu_half_angle", "rc_before", "rc_1deg",
           "rc_2deg", "rc_half_angle", "phi_w_jump", "phi_w_jump_at")


def summary_rows(pile_rows, mean_rows):
    """Per (source, protocol, reversal): mean, std over piles of each metric, the mean
    curve's value, and the fractions of piles with the paper's signatures."""
    out = []
    for mean_row in mean_rows:
        key = (mean_row["source"], mean_row["protocol"], mean_row["reversal"])
        rows = [r for r in pile_rows if (r["source"], r["protocol"], r["reversal"]) == key]
        row = {"source": key[0], "protocol": key[1], "reversal": key[2],
               "theta_rev": mean_row["theta_rev"], "piles": len(rows)}
        for m in METRICS:
            stats = describe([r[m] for r in rows])
            row[f"{m}_mean"], row[f"{m}_std"], row[f"{m}_of_mean_curve"] = \
                stats.mean, stats.std, mean_row[m]
        ratios = [r["nu_2deg"] / r["nu_before"] for r in rows]
        row["phi_w_resultant_of_mean_curve"] = mean_row.get("phi_w_resultant", math.nan)
        row["fraction_nu_drop"] = float(np.mean([x < NU_DROP for x in ratios]))
        row["fraction_rc_few"] = float(np.mean([r["rc_2deg"] < RC_FEW for r in rows]))
        out.append(row)
    return out


def _pile_figure(path, title, runs, curve):
    """ν, r_c and Φ^w against time: a thin line per pile, the mean thick."""
    fig, axes = plt.subplots(3, 1, figsize=(10, 8.5), sharex=True)
    panels = (("nu", r"$\nu$ [%]", 100.0), ("rc", r"$r_c$ [$\bar d$]", 1.0),
              ("phi_w", r"$\Phi^w$ [°]", 1.0))
    t0 = curve.index["time"][0]
    for ax, (column, label, scale) in zip(axes, panels):
        series = [run.series for run in runs] + [{**curve.index, **curve.mean}]
        for k, s in enumerate(series):
            if column == "phi_w":
                y = break_wraps(axial_angle(*smooth_axial(s["theta_g"], s[column],
                                                           PHI_SMOOTH)), True)
            else:
                y = smooth_along(s["theta_g"], s[column], WINDOW)
            mean = k == len(runs)
            ax.plot(s["time"] - s["time"][0], y * scale, color="black" if mean else None,
                    linewidth=1.8 if mean else 0.6, alpha=1.0 if mean else 0.7,
                    label="mean over piles" if mean else None)
        for index in reversals(curve.index):
            ax.axvline(curve.index["time"][index] - t0, color="0.5", linestyle=":")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time since the start [s] (dotted: reversals)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def run_study(ensembles, out):
    pile_rows, mean_rows, lines = [], [], []
    for ensemble in ensembles:
        source = os.path.basename(os.path.normpath(ensemble.dir))
        for protocol, runs in cycling_protocols(ensemble).items():
            for run in runs:
                pile_rows += run_rows(run.series, source, protocol, run.pile)
            curve = aggregate_protocol(protocol, runs)
            mean_rows += add_resultant(run_rows({**curve.index, **curve.mean}, source,
                                                protocol, "mean"), curve, runs)
            _pile_figure(os.path.join(out, f"piles_{source}_{protocol}.png"),
                         f"{source} {protocol}: {len(runs)} piles", runs, curve)
    write_rows(os.path.join(out, "reversals.csv"), pile_rows + mean_rows)
    summary = summary_rows(pile_rows, mean_rows)
    write_rows(os.path.join(out, "reversals_summary.csv"), summary)
    for r in summary:
        lines.append(
            f"{r['source']} {r['protocol']} reversal {r['reversal']} at {r['theta_rev']:+g}°, "
            f"{r['piles']} piles: ν {100 * r['nu_before_mean']:.1f} → "
            f"{100 * r['nu_2deg_mean']:.1f} % at 2° (drop < {NU_DROP:g}× in "
            f"{100 * r['fraction_nu_drop']:.0f} %), Δ½ν {r['nu_half_angle_mean']:.2f} ± "
            f"{r['nu_half_angle_std']:.2f}°; r_c {r['rc_before_mean']:.1f} → "
            f"{r['rc_2deg_mean']:.2f} ± {r['rc_2deg_std']:.2f} d (< {RC_FEW:g} d in "
            f"{100 * r['fraction_rc_few']:.0f} %); Φ^w jump {r['phi_w_jump_mean']:.1f} ± "
            f"{r['phi_w_jump_std']:.1f}° at Δ {r['phi_w_jump_at_mean']:.1f} ± "
            f"{r['phi_w_jump_at_std']:.1f}° (mean curve {r['phi_w_jump_of_mean_curve']:.1f}° "
            f"at Δ {r['phi_w_jump_at_of_mean_curve']:.1f}°, R "
            f"{r['phi_w_resultant_of_mean_curve']:.2f})")
    lines.append("ν_before over all reversals: " + mean_std_text(
        [r["nu_before"] for r in pile_rows]))
    lines.append(os.path.join(out, "reversals_summary.csv"))
    return lines
