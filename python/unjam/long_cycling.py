"""Long cycling (issue 14, item 4): compaction against the number of cycles.

Cycle n ≥ 1 of a run is the samples of its `cycle` column equal to n (from +θ_rev back to
+θ_rev; cycle 0 is the first loading). Per pile and cycle: C (interior window) and ε_V at the
cycle's last sample (at +θ_rev, the same state of the protocol every cycle), the means of Z
and Λ over the cycle, and its residual stress ratio (paper.residual_stress over the cycle,
with the pile's first-loading a, over the cycle's max |σ_T/σ_N|), and the loop widths W of
Φ^w and Φ^s over the cycle (memory_fabric: the switch angle of its unloading minus that of
its loading), the largest E_k of the cycle and its number of rearrangements (holds of the
rotation, SPEC §4). The ensemble means of C(n) and ε_V(n), and each pile's, are fitted by
the laws of compaction_laws (the piles' fits give the laws' spread).
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import paper  # noqa: E402
from .aggregate import describe  # noqa: E402
from .columns import HOLD  # noqa: E402
from .compaction_laws import LAWS, fit_row  # noqa: E402
from .memory_fabric import axis_switch, loop_width  # noqa: E402
from .study import rotation_segments, write_rows  # noqa: E402

MIN_CYCLES = 3  # a run is "long cycling" with at least this many whole cycles
PER_CYCLE = ("c_window", "eps_v", "z", "lambda", "residual", "phi_w_width", "phi_s_width",
             "ek_max", "holds")
FITTED = ("c_window", "eps_v")
WINDOW = 10  # cycles averaged at the start and at the end (window_rows)


def whole_cycles(series, finished=True):
    """The cycles a series has completed: its highest cycle number, less the one under way if
    the run is not `finished` (0 without cycles)."""
    cycle = np.asarray(series["cycle"]) if "cycle" in series else np.empty(0)
    return int(np.nanmax(cycle)) - (not finished) if cycle.size else 0


def per_cycle(series, finished=True):
    """{column: array over cycles 1..M} and the cycle numbers (module docstring); the last
    cycle of an unfinished run (not `finished`) is left out: it may be partial."""
    cycle = np.asarray(series["cycle"])
    numbers = np.arange(1, whole_cycles(series, finished) + 1)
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


def run_cycles(run):
    return whole_cycles(run.series, run.status == "complete")


def long_protocols(ensemble):
    """Per protocol, its runs of MIN_CYCLES whole cycles or more (a run of --include-running
    still in its first cycles would cut every pile's table to its length); the protocols
    without such runs are not long cycling."""
    long = {p: [r for r in runs if run_cycles(r) >= MIN_CYCLES]
            for p, runs in sorted(ensemble.by_protocol.items())}
    return {p: runs for p, runs in long.items() if runs}


def _figure(path, protocol, n, stacked, means, stds, fits):
    fig, axes = plt.subplots(2, 3, figsize=(16, 7.5))
    fine = np.geomspace(1, n[-1], 200)
    for ax, name, label, scale in ((axes[0, 0], "c_window", "C", 1.0),
                                   (axes[0, 1], "eps_v", r"$\varepsilon_V$ [$10^{-3}$]", 1e3)):
        for k, pile in enumerate(stacked[name]):
            ax.plot(n, pile * scale, "-", color="0.6", linewidth=0.7,
                    label="each pile" if k == 0 else None)
        ax.plot(n, means[name] * scale, "o", markersize=3, label="mean over piles")
        f = fits[name]
        ax.plot(fine, (f["log_y1"] + f["log_b"] * np.log(fine)) * scale, "-",
                label=f"log: b = {f['log_b']:.3g}, rms {f['log_rms']:.2g}")
        for law, style in zip(LAWS, ("--", ":")):
            values = ", ".join(f"{k} = {f[law.name + '_' + k]:.3g}" for k in law.params)
            ax.plot(fine, law.curve(f, fine) * scale, style,
                    label=f"{law.label}: {values}, rms {f[law.name + '_rms']:.2g}")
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
        spread = {key: describe([r[key] for r in piles]) for key in piles[0]
                  if key not in ("quantity", "pile", "protocol", "better")}
        votes = ", ".join(f"{law} {sum(r['better'] == law for r in piles)}"
                          for law in ("log", *(law.label for law in LAWS)))
        lines.append(f"{protocol} {name}: better {mean['better']} (piles: {votes})")
        lines.append("  log: " + ", ".join(
            f"{k} {mean['log_' + k]:.4g} (piles {spread['log_' + k].mean:.4g} ± "
            f"{spread['log_' + k].std:.2g})" for k in ("b", "b_early", "b_late"))
            + f", y1 {mean['log_y1']:.6g}, rms {mean['log_rms']:.2g}")
        lines.append(f"  rate over the last half of the cycles {mean['rate_late']:.3g} a cycle "
                     f"(piles {spread['rate_late'].mean:.3g} ± {spread['rate_late'].std:.2g})")
        for law in LAWS:
            key = law.name + "_"
            params = ", ".join(f"{k} {mean[key + k]:.4g} (piles {spread[key + k].min:.3g}.."
                               f"{spread[key + k].max:.3g})" for k in law.params)
            bound = sum(bool(r[key + "at_bound"]) for r in piles)
            lines.append(f"  {law.label}: y_inf {mean[key + 'y_inf']:.6g} (piles "
                         f"{spread[key + 'y_inf'].mean:.5g} ± {spread[key + 'y_inf'].std:.2g}),"
                         f" A {mean[key + 'A']:.4g}, {params}, rms {mean[key + 'rms']:.2g}"
                         f"{', at the grid bound' if mean[key + 'at_bound'] else ''}"
                         f" (piles at the bound: {bound})")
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


def window_rows(protocol, n, stacked):
    """Per quantity: each pile's mean over the first and the last WINDOW cycles and its change
    (last − first), as mean ± std over the piles (the change's spread is free of the piles'
    offsets, which dominate the spread of C)."""
    count = min(WINDOW, n.size)
    rows = []
    for name in PER_CYCLE:
        first = np.array([describe(pile).mean for pile in stacked[name][:, :count]])
        last = np.array([describe(pile).mean for pile in stacked[name][:, -count:]])
        row = {"protocol": protocol, "quantity": name, "window": count,
               "last_cycle": int(n[-1])}
        for key, values in (("first", first), ("last", last), ("change", last - first)):
            stats = describe(values)
            row[f"{key}_mean"], row[f"{key}_std"] = stats.mean, stats.std
        rows.append(row)
    return rows


def window_lines(rows):
    return [f"{r['protocol']} {r['quantity']}: cycles 1-{r['window']} {r['first_mean']:.5g} ± "
            f"{r['first_std']:.2g}, last {r['window']} {r['last_mean']:.5g} ± "
            f"{r['last_std']:.2g}, change {r['change_mean']:.4g} ± {r['change_std']:.2g}"
            for r in rows]


def run_study(ensembles, out):
    lines, cycle_rows, fit_rows, curves, windows = [], [], [], {}, []
    for protocol, runs in long_protocols(ensembles[0]).items():
        left_out = [r.pile for r in ensembles[0].by_protocol[protocol]
                    if run_cycles(r) < MIN_CYCLES]
        if left_out:
            lines.append(f"{protocol}: piles {left_out} left out (fewer than {MIN_CYCLES} "
                         "whole cycles)")
        n, stacked = protocol_tables(runs)
        stats = {name: [describe(col) for col in stacked[name].T] for name in PER_CYCLE}
        means = {name: np.array([c.mean for c in stats[name]]) for name in PER_CYCLE}
        stds = {name: np.array([c.std for c in stats[name]]) for name in PER_CYCLE}
        for k, cycle in enumerate(n):
            row = {"protocol": protocol, "cycle": int(cycle), "piles": len(runs)}
            for name in PER_CYCLE:
                row[f"{name}_mean"], row[f"{name}_std"] = means[name][k], stds[name][k]
            cycle_rows.append(row)
        rows = protocol_fits(protocol, runs, n, stacked, means)
        fit_rows += rows
        fits = {r["quantity"]: r for r in rows if r["pile"] == "mean"}
        _figure(os.path.join(out, f"long_{protocol}.png"), protocol, n, stacked, means, stds,
                fits)
        curves[protocol] = (n, means, stds)
        lines += fit_lines(protocol, rows)
        windows += window_rows(protocol, n, stacked)
    if not cycle_rows:
        raise SystemExit(f"{ensembles[0].dir}: no complete runs of {MIN_CYCLES}+ cycles")
    _amplitudes_figure(os.path.join(out, "long_cycling_amplitudes.png"), curves)
    write_rows(os.path.join(out, "long_cycling.csv"), cycle_rows)
    write_rows(os.path.join(out, "long_cycling_fits.csv"), fit_rows)
    write_rows(os.path.join(out, "long_cycling_windows.csv"), windows)
    lines += window_lines(windows)
    lines.append(os.path.join(out, "long_cycling.csv"))
    return lines
