"""Long cycling (issue 14, item 4): compaction against the number of cycles.

Cycle n ≥ 1 of a run is the samples of its `cycle` column equal to n (from +θ_rev back to
+θ_rev; cycle 0 is the first loading). Per pile and cycle: C (interior window) and ε_V at the
cycle's last sample (at +θ_rev, the same state of the protocol every cycle), the means of Z
and Λ over the cycle, and its residual stress ratio (paper.residual_stress over the cycle,
with the pile's first-loading a, over the cycle's max |σ_T/σ_N|), and the loop widths W of
Φ^w and Φ^s over the cycle (memory_fabric: the switch angle of its unloading minus that of
its loading), the largest E_k of the cycle and its number of rearrangements (holds of the
rotation, SPEC §4). The ensemble means of C(n) and ε_V(n), and each pile's, are fitted by two
laws of slow compaction (the piles' fits give the laws' spread):
- logarithmic: y(n) = y_1 + b ln n (linear least squares, exact);
- stretched exponential: y(n) = y_∞ + A exp(−(n/τ)^β), linear in (y_∞, A) for fixed (τ, β):
  least squares on a (τ, β) grid (τ from TAU_RANGE cycles on a log scale, β in BETA_RANGE),
  refined REFINE times on a grid of ±SPAN cells around the best point (a cell shrinks 4× a
  round; ±SPAN cells follow the minimum along the curved τ–β valley where ±1 lost it).
The log law's b over each half of ln n (early: n ≤ √n_max, late: n ≥ √n_max) says whether
the compaction slows faster than logarithmically (late < early) without any fitted law.
The law with the smaller rms residual describes the approach to saturation better; y_∞ is
the saturated value if the stretched exponential wins. A (τ, β) on the edge of the ranges
(`se_at_bound`) means the data do not determine the law (too few cycles, a decay within the
first cycle, a step); a τ beyond the cycles run means saturation is not reached and y_∞ is
an extrapolation.
"""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import paper  # noqa: E402
from .aggregate import describe  # noqa: E402
from .columns import HOLD  # noqa: E402
from .memory_fabric import axis_switch, loop_width  # noqa: E402
from .study import rotation_segments, write_rows  # noqa: E402

MIN_CYCLES = 3  # a protocol is "long cycling" with at least this many cycles
TAU_RANGE = (0.1, 1e4)  # τ grid [cycles]
BETA_RANGE = (0.05, 2.0)  # β grid [-]
GRID = 81  # points per axis of the (τ, β) grid
REFINE = 14  # refinements of the grid around the best point ...
SPAN = 3  # ... over ±SPAN cells of the grid before (25 points: each cell a quarter of the last)
PER_CYCLE = ("c_window", "eps_v", "z", "lambda", "residual", "phi_w_width", "phi_s_width",
             "ek_max", "holds")
FITTED = ("c_window", "eps_v")


def per_cycle(series, finished=True):
    """{column: array over cycles 1..M} and the cycle numbers (module docstring); the last
    cycle of an unfinished run (not `finished`) is left out: it may be partial."""
    cycle = np.asarray(series["cycle"])
    numbers = np.arange(1, int(np.nanmax(cycle)) + (1 if finished else 0))
    a = paper.stress_ratio_slope(series)
    segments = rotation_segments(series)
    out = {name: np.full(numbers.size, np.nan) for name in PER_CYCLE}
    for k, n in enumerate(numbers):
        mask = cycle == n
        if not mask.any():
            continue
        last = np.nonzero(mask)[0][-1]
        out["c_window"][k] = series["c_window"][last]
        out["eps_v"][k] = series["eps_v"][last]
        out["z"][k] = np.nanmean(series["z"][mask])
        out["lambda"][k] = np.nanmean(series["lambda"][mask])
        out["residual"][k] = paper.residual_stress(series, a, mask) / np.nanmax(
            np.abs(series["stress_ratio"][mask]))
        out["ek_max"][k] = np.nanmax(series["ek"][mask])
        out["holds"][k] = hold_count(series["branch"][mask])
        halves = [(slice(start, stop), d) for _, start, stop, d in segments if mask[start]]
        for column in ("phi_w", "phi_s"):
            out[f"{column}_width"][k] = cycle_loop_width(series, column, halves)
    return numbers, out


def hold_count(branch):
    """The number of holds (runs of HOLD samples) in a cycle's branch column."""
    held = np.asarray(branch) == HOLD
    return int(np.count_nonzero(held[1:] & ~held[:-1]) + held[0]) if held.size else 0


def cycle_loop_width(series, column, halves):
    """W of `column` over one cycle's half cycles [(slice, direction)] (memory_fabric)."""
    angles = [axis_switch(series["theta_g"][part], series[column][part])[0]
              for part, _ in halves]
    return loop_width(angles, [d for _, d in halves])


def fit_log(n, y):
    """(y_1, b, rms) of y = y_1 + b ln n."""
    n, y = np.asarray(n, dtype=float), np.asarray(y, dtype=float)
    b, y1 = np.polyfit(np.log(n), y, 1)
    rms = float(np.sqrt(np.mean((y1 + b * np.log(n) - y) ** 2)))
    return float(y1), float(b), rms


def _linear_fits(n, y, tau, beta):
    """Least squares of y = y_∞ + A e for every (τ, β) (arrays of one shape): (SSR, y_∞, A)."""
    e = np.exp(-(n[:, None] / tau.ravel()[None, :]) ** beta.ravel()[None, :])
    e_mean, y_mean = e.mean(axis=0), y.mean()
    var_e = ((e - e_mean) ** 2).sum(axis=0)
    cov = ((e - e_mean) * (y - y_mean)[:, None]).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        amp = np.where(var_e > 0, cov / var_e, 0.0)
    y_inf = y_mean - amp * e_mean
    ssr = ((y[:, None] - y_inf - amp * e) ** 2).sum(axis=0)
    return ssr.reshape(tau.shape), y_inf.reshape(tau.shape), amp.reshape(tau.shape)


def fit_stretched(n, y):
    """(y_∞, A, τ, β, rms) of y = y_∞ + A exp(−(n/τ)^β) (module docstring)."""
    n, y = np.asarray(n, dtype=float), np.asarray(y, dtype=float)
    log_tau = np.linspace(*np.log(TAU_RANGE), GRID)
    beta = np.linspace(*BETA_RANGE, GRID)
    for _ in range(REFINE + 1):
        lt, bb = np.meshgrid(log_tau, beta, indexing="ij")
        ssr, y_inf, amp = _linear_fits(n, y, np.exp(lt), bb)
        i, j = np.unravel_index(np.nanargmin(ssr), ssr.shape)
        dl, db = log_tau[1] - log_tau[0], beta[1] - beta[0]
        log_tau = np.linspace(*_within(log_tau[i], SPAN * dl, np.log(TAU_RANGE)), 25)
        beta = np.linspace(*_within(beta[j], SPAN * db, BETA_RANGE), 25)
    return (float(y_inf[i, j]), float(amp[i, j]), float(math.exp(lt[i, j])), float(bb[i, j]),
            float(math.sqrt(ssr[i, j] / n.size)))


def _within(centre, half, bounds):
    """[centre − half, centre + half] clipped to bounds."""
    return max(centre - half, bounds[0]), min(centre + half, bounds[1])


def at_bound(tau, beta, relative=1e-6):
    """Whether a fitted (τ, β) lies on the edge of the grid's ranges: the law is then not
    determined by the data (e.g. a decay within the first cycle, or no curvature)."""
    def near(x, bounds):
        return any(abs(x - b) <= relative * abs(b) for b in bounds)
    return near(tau, TAU_RANGE) or near(beta, BETA_RANGE)


def half_slopes(n, y):
    """b of the log law over each half of ln n (n ≤ √n_max and n ≥ √n_max): a pure log law
    has equal halves; a late half smaller than the early one is compaction slowing towards
    saturation faster than logarithmically. NaN below 2 cycles a half."""
    n, y = np.asarray(n, dtype=float), np.asarray(y, dtype=float)
    split = math.sqrt(n[-1])
    halves = (n <= split, n >= split)
    return tuple(fit_log(n[h], y[h])[1] if np.count_nonzero(h) >= 2 else math.nan
                 for h in halves)


def fit_row(name, n, y):
    y1, b, rms_log = fit_log(n, y)
    b_early, b_late = half_slopes(n, y)
    y_inf, amp, tau, beta, rms_se = fit_stretched(n, y)
    return {"quantity": name, "cycles": int(n.size), "log_y1": y1, "log_b": b,
            "log_rms": rms_log, "log_b_early": b_early, "log_b_late": b_late,
            "se_y_inf": y_inf, "se_A": amp, "se_tau": tau, "se_beta": beta,
            "se_rms": rms_se, "se_at_bound": at_bound(tau, beta),
            "better": "stretched" if rms_se < rms_log else "log"}


def long_protocols(ensemble):
    return {p: runs for p, runs in sorted(ensemble.by_protocol.items())
            if runs and "cycle" in runs[0].series
            and np.nanmax(runs[0].series["cycle"]) >= MIN_CYCLES}


def _figure(path, protocol, n, means, stds, fits):
    fig, axes = plt.subplots(2, 3, figsize=(16, 7.5))
    fine = np.geomspace(1, n[-1], 200)
    for ax, name, label, scale in ((axes[0, 0], "c_window", "C", 1.0),
                                   (axes[0, 1], "eps_v", r"$\varepsilon_V$ [$10^{-3}$]", 1e3)):
        ax.errorbar(n, means[name] * scale, np.nan_to_num(stds[name]) * scale, fmt="o",
                    markersize=3, capsize=2, label="mean over piles")
        f = fits[name]
        ax.plot(fine, (f["log_y1"] + f["log_b"] * np.log(fine)) * scale, "-",
                label=f"log: b = {f['log_b']:.3g}, rms {f['log_rms']:.2g}")
        law = f["se_y_inf"] + f["se_A"] * np.exp(-(fine / f["se_tau"]) ** f["se_beta"])
        ax.plot(fine, law * scale, "--", label=f"stretched: τ = {f['se_tau']:.3g}, "
                f"β = {f['se_beta']:.2f}, rms {f['se_rms']:.2g}")
        ax.set_xscale("log")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    axes[1, 0].errorbar(n, means["z"], np.nan_to_num(stds["z"]), fmt="o", markersize=3,
                        capsize=2)
    axes[1, 0].set_ylabel("Z (mean over the cycle)")
    ax = axes[1, 1]
    ax.errorbar(n, 100 * means["lambda"], 100 * np.nan_to_num(stds["lambda"]), fmt="s",
                markersize=3, capsize=2, label=r"$\Lambda$ mean over the cycle [%]")
    ax.errorbar(n, 100 * means["residual"], 100 * np.nan_to_num(stds["residual"]), fmt="o",
                markersize=3, capsize=2, label=r"$(\sigma_T/\sigma_N)_{res}$ / typical [%]")
    ax.legend(fontsize=7)
    ax = axes[1, 2]
    for column, label in (("phi_w_width", r"$\Phi^w$"), ("phi_s_width", r"$\Phi^s$")):
        ax.errorbar(n, means[column], np.nan_to_num(stds[column]), fmt="o", markersize=3,
                    capsize=2, label=label)
    ax.set_ylabel("loop width W over the cycle [°]")
    ax.legend(fontsize=7)
    ax = axes[0, 2]
    ax.errorbar(n, means["ek_max"], np.nan_to_num(stds["ek_max"]), fmt="o", markersize=3,
                capsize=2)
    ax.set_yscale("log")
    ax.set_ylabel(r"largest $E_k$ of the cycle [$\bar m g \bar d$ per grain]")
    ax.set_title(f"rearrangements (holds) over the cycles: {np.nansum(means['holds']):.3g} "
                 "a pile", fontsize=8)
    for ax in axes.ravel():
        ax.set_xlabel("cycle n")
        ax.grid(alpha=0.3)
    fig.suptitle(f"{protocol}: per-cycle values at +θ_rev (C, ε_V) and over each cycle",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def protocol_tables(runs):
    """(cycle numbers, {column: (piles × cycles) array}) over the cycles all piles have."""
    tables = [per_cycle(run.series, run.status == "complete") for run in runs]
    count = min(len(t[0]) for t in tables)
    return tables[0][0][:count], {name: np.array([t[1][name][:count] for t in tables])
                                  for name in PER_CYCLE}


def protocol_fits(protocol, runs, n, stacked, means):
    """The fit rows of one protocol: the ensemble mean's (pile "mean"), then each pile's."""
    rows = []
    for name in FITTED:
        rows.append({"protocol": protocol, "pile": "mean", **fit_row(name, n, means[name])})
        rows += [{"protocol": protocol, "pile": run.pile, **fit_row(name, n, values)}
                 for run, values in zip(runs, stacked[name])]
    return rows


def fit_lines(protocol, rows):
    """Text lines: the mean's fit of each quantity and the spread of the piles' fits."""
    lines = []
    for name in FITTED:
        mean = next(r for r in rows if r["quantity"] == name and r["pile"] == "mean")
        piles = [r for r in rows if r["quantity"] == name and r["pile"] != "mean"]
        lines.append(f"{protocol} {name}: log y1 {mean['log_y1']:.6g} b {mean['log_b']:.4g} "
                     f"(rms {mean['log_rms']:.2g}); stretched y_inf {mean['se_y_inf']:.6g} "
                     f"A {mean['se_A']:.4g} tau {mean['se_tau']:.4g} beta "
                     f"{mean['se_beta']:.3g} (rms {mean['se_rms']:.2g}"
                     f"{', at the grid bound' if mean['se_at_bound'] else ''}); better: "
                     f"{mean['better']}; b early {mean['log_b_early']:.4g} late "
                     f"{mean['log_b_late']:.4g}")
        spread = {key: describe([r[key] for r in piles])
                  for key in ("log_b", "log_b_early", "log_b_late", "se_tau", "se_beta",
                              "se_y_inf")}
        lines.append(f"  {len(piles)} piles: b {spread['log_b'].mean:.4g} ± "
                     f"{spread['log_b'].std:.2g} (early {spread['log_b_early'].mean:.4g} ± "
                     f"{spread['log_b_early'].std:.2g}, late {spread['log_b_late'].mean:.4g} ± "
                     f"{spread['log_b_late'].std:.2g}); tau {spread['se_tau'].min:.3g}"
                     f"..{spread['se_tau'].max:.3g}; beta {spread['se_beta'].mean:.3g} ± "
                     f"{spread['se_beta'].std:.2g}; y_inf {spread['se_y_inf'].mean:.5g} ± "
                     f"{spread['se_y_inf'].std:.2g}; stretched better in "
                     f"{sum(r['better'] == 'stretched' for r in piles)}, at the bound in "
                     f"{sum(bool(r['se_at_bound']) for r in piles)}")
    return lines


AMPLITUDE_PANELS = (("eps_v", r"$\varepsilon_V$ at +θ_rev", 1.0),
                    ("c_window", "C at +θ_rev", 1.0),
                    ("z", "Z (mean over the cycle)", 1.0),
                    ("lambda", r"$\Lambda$ mean over the cycle [%]", 100.0),
                    ("residual", r"$(\sigma_T/\sigma_N)_{res}$ / typical [%]", 100.0),
                    ("phi_w_width", r"W of $\Phi^w$ over the cycle [°]", 1.0))


def _amplitudes_figure(path, curves):
    """The protocols side by side: one panel per AMPLITUDE_PANELS quantity, a curve each."""
    fig, axes = plt.subplots(2, 3, figsize=(16, 7.5))
    for ax, (name, label, scale) in zip(axes.ravel(), AMPLITUDE_PANELS):
        for protocol, (n, means, stds) in curves.items():
            line, = ax.plot(n, means[name] * scale, "-", label=protocol)
            ax.fill_between(n, (means[name] - np.nan_to_num(stds[name])) * scale,
                            (means[name] + np.nan_to_num(stds[name])) * scale,
                            color=line.get_color(), alpha=0.2)
        ax.set_xscale("log")
        ax.set_xlabel("cycle n")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("long cycling: mean over the piles ± their standard deviation", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def run_study(ensembles, out):
    lines, cycle_rows, fit_rows, curves = [], [], [], {}
    for protocol, runs in long_protocols(ensembles[0]).items():
        n, stacked = protocol_tables(runs)
        means = {name: np.nanmean(stacked[name], axis=0) for name in PER_CYCLE}
        stds = {name: np.array([describe(col).std for col in stacked[name].T])
                for name in PER_CYCLE}
        for k, cycle in enumerate(n):
            row = {"protocol": protocol, "cycle": int(cycle), "piles": len(runs)}
            for name in PER_CYCLE:
                row[f"{name}_mean"], row[f"{name}_std"] = means[name][k], stds[name][k]
            cycle_rows.append(row)
        rows = protocol_fits(protocol, runs, n, stacked, means)
        fit_rows += rows
        fits = {r["quantity"]: r for r in rows if r["pile"] == "mean"}
        _figure(os.path.join(out, f"long_{protocol}.png"), protocol, n, means, stds, fits)
        curves[protocol] = (n, means, stds)
        lines += fit_lines(protocol, rows)
    if not cycle_rows:
        raise SystemExit(f"{ensembles[0].dir}: no complete runs of {MIN_CYCLES}+ cycles")
    _amplitudes_figure(os.path.join(out, "long_cycling_amplitudes.png"), curves)
    write_rows(os.path.join(out, "long_cycling.csv"), cycle_rows)
    write_rows(os.path.join(out, "long_cycling_fits.csv"), fit_rows)
    lines.append(os.path.join(out, "long_cycling.csv"))
    return lines
