"""Rate and numerics study (issue 9): which numbers of the report depend on the tilt rate, the
time step and the solver tolerance.

    python3 -m unjam.study rates DIR... [-o OUT]

Each DIR is an ensemble of the same piles' tilt and cycle10 runs at one setting
(presets/studies/rates/rate_*.toml); the first DIR is the reference (the paper's 0.001°/step,
h = 2e-4 s, tol = 1.666e-4). For every setting the report's quantities (paper.QUANTITIES) are
evaluated as in report.csv; each is compared with the reference by the difference of the means
and its standard error √(s₁²/n₁ + s₂²/n₂) over piles ("differs" when |difference| > 2 standard
errors). For θ_a and θ_r, whose piles are the same in both ensembles when only the rate
changes, the paired difference (mean and standard error over the common piles) is given too.
Writes rates.csv (one row per setting and quantity), rates.md (the same as a Markdown table:
one column per setting, bold where the difference exceeds two standard errors) and rates.png.
"""

import math
import os

import numpy as np

from . import aggregate, conditions, paper
from .study import write_rows

QUANTITIES = [
    "avalanche angle θ_a",
    "repose angle θ_r",
    "maximal density of critical contacts ν_c",
    "a in σ_T/σ_N ≈ a tanθ (first loading)",
    "a in σ_T/σ_N ≈ a tanθ (first loading), interior window",
    "fabric anisotropy Λ, small cycles",
    "residual stress ratio (σ_T/σ_N)_res / typical, θ_rev = 10°",
    "densification −ε_V after the cycles, θ_rev = 10°",
    "compaction rate dε_V/dt, θ_rev = 10°",
    "variation of Z, θ_rev = 10°",
    "maximal inertial number I_max",
    "initial solid fraction C",
    "initial coordination number Z",
]
PAIRED = {"avalanche angle θ_a": "theta_a", "repose angle θ_r": "theta_r"}
FIGURE = ["avalanche angle θ_a", "repose angle θ_r", "maximal density of critical contacts ν_c",
          "a in σ_T/σ_N ≈ a tanθ (first loading)", "fabric anisotropy Λ, small cycles",
          "densification −ε_V after the cycles, θ_rev = 10°", "maximal inertial number I_max",
          "compaction rate dε_V/dt, θ_rev = 10°"]


def setting_name(cond, reference):
    """'rate 0.003', 'h/2', 'tol/10' … relative to the reference conditions."""
    parts = []
    if cond.h != reference.h:
        parts.append(f"h × {cond.h / reference.h:g}")
    if cond.tol != reference.tol:
        parts.append(f"tol × {cond.tol / reference.tol:g}")
    if not parts or cond.rate / cond.h != reference.rate / reference.h:
        parts.insert(0, f"{cond.rate:g} °/step")
    return ", ".join(parts)


def evaluate(ensemble):
    """{label: paper.Row} of the report's quantities for one ensemble, and its tilt summaries
    by pile."""
    curves, angles = aggregate.aggregate_ensemble(ensemble, aggregate.SLIDE_WINDOW)
    rows = paper.evaluate(paper.Context(ensemble, curves, angles))
    tilts = {run.pile: run.summary for run in ensemble.runs("tilt")
             if run.status == "complete"}
    return {row.quantity.label: row for row in rows}, tilts


def unconverged(ensemble):
    return sum(int(run.summary.get("unconverged_steps", 0))
               for runs in ensemble.by_protocol.values() for run in runs)


def paired_difference(tilts, reference_tilts, key):
    """Mean and standard error of the per-pile difference of summary[key] over common piles."""
    diffs = [tilts[p][key] - reference_tilts[p][key] for p in sorted(tilts)
             if p in reference_tilts and tilts[p].get(key) is not None
             and reference_tilts[p].get(key) is not None]
    if len(diffs) < 2:
        return math.nan, math.nan, len(diffs)
    d = np.asarray(diffs, dtype=float)
    return float(d.mean()), float(d.std(ddof=1) / math.sqrt(d.size)), d.size


def compare(row, reference_row):
    """(difference, standard error) of a measurement against the reference's, display units."""
    m, r = row.measurement, reference_row.measurement
    if m is None or r is None:
        return math.nan, math.nan
    scale = row.quantity.scale
    se = math.sqrt(m.spread ** 2 / m.n + r.spread ** 2 / r.n) if m.n and r.n else math.nan
    return (m.value - r.value) * scale, se * scale


def study_rows(ensembles):
    results = [(conditions.read_conditions(e.dir), e, *evaluate(e)) for e in ensembles]
    reference_cond, _, reference_rows, reference_tilts = results[0]
    out = []
    for cond, ensemble, rows, tilts in results:
        name = setting_name(cond, reference_cond)
        for label in QUANTITIES:
            row, reference = rows[label], reference_rows[label]
            m = row.measurement
            diff, se = compare(row, reference)
            record = {"ensemble": os.path.basename(os.path.normpath(ensemble.dir)),
                      "setting": name, "rate": cond.rate, "h": cond.h, "tol": cond.tol,
                      "quantity": label, "unit": row.quantity.unit,
                      "value": m.value * row.quantity.scale if m else math.nan,
                      "spread": m.spread * row.quantity.scale if m else math.nan,
                      "piles": m.n if m else 0, "difference": diff, "standard_error": se,
                      "differs": bool(abs(diff) > 2 * se) if math.isfinite(se) else ""}
            if label in PAIRED:
                pd, pse, pn = paired_difference(tilts, reference_tilts, PAIRED[label])
                record.update(paired_difference=pd, paired_standard_error=pse, paired_piles=pn)
            out.append(record)
        out.append({"ensemble": os.path.basename(os.path.normpath(ensemble.dir)),
                    "setting": name, "rate": cond.rate, "h": cond.h, "tol": cond.tol,
                    "quantity": "unconverged steps (all runs)", "unit": "",
                    "value": float(unconverged(ensemble)), "piles": cond.piles,
                    "wall_hours": cond.wall_seconds / 3600})
    return out


def _cell(row, reference):
    if row["quantity"].startswith("unconverged"):
        return str(int(row["value"]))
    if not math.isfinite(row["value"]):
        return "—"
    cell = f"{row['value']:.3g} ± {row['spread']:.2g}"
    if row.get("differs") is True:
        cell = f"**{cell}**"
    if row["ensemble"] != reference and row["piles"] != 8:
        cell += f" (n = {row['piles']})"
    return cell


def markdown_table(rows):
    """The rows of study_rows as a Markdown table, one column per setting."""
    ensembles = list(dict.fromkeys(r["ensemble"] for r in rows))
    setting = {r["ensemble"]: r["setting"] for r in rows}
    lines = ["| quantity | " + " | ".join(setting[e] for e in ensembles) + " |",
             "|---|" + "---|" * len(ensembles)]
    for quantity in dict.fromkeys(r["quantity"] for r in rows):
        by_ensemble = {r["ensemble"]: r for r in rows if r["quantity"] == quantity}
        unit = next(iter(by_ensemble.values()))["unit"]
        cells = [_cell(by_ensemble[e], ensembles[0]) if e in by_ensemble else "" for e in ensembles]
        lines.append(f"| {quantity}{f' [{unit}]' if unit else ''} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _figure(path, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 4, figsize=(16, 7))
    for ax, label in zip(axes.flat, FIGURE):
        for row in (r for r in rows if r["quantity"] == label):
            variant = row["setting"]
            rate = row["rate"] * conditions.PAPER["h"] / row["h"]  # °/step at the paper's h
            marker = "s" if "h ×" in variant else "^" if "tol ×" in variant else "o"
            value = abs(row["value"]) if "compaction" in label else row["value"]
            ax.errorbar([rate], [value], yerr=[row["spread"]], fmt=marker, capsize=3,
                        label=f"{row['ensemble']}: {variant}")
        ax.set_xscale("log")
        if "inertial" in label or "compaction" in label:
            ax.set_yscale("log")
        ax.set_xlabel(f"tilt rate [° per {conditions.PAPER['h']:g} s]")
        ax.set_title(("|" + label + "|") if "compaction" in label else label, fontsize=9)
    axes.flat[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def run_study(ensembles, out):
    rows = study_rows(ensembles)
    write_rows(os.path.join(out, "rates.csv"), rows)
    with open(os.path.join(out, "rates.md"), "w") as handle:
        handle.write(markdown_table(rows))
    _figure(os.path.join(out, "rates.png"), rows)
    lines = []
    for row in rows:
        if "difference" in row and row["ensemble"] != rows[0]["ensemble"]:
            flag = " DIFFERS" if row["differs"] is True else ""
            lines.append(f"{row['ensemble']:>14s}  {row['quantity'][:55]:55s} {row['value']:.4g} ± "
                         f"{row['spread']:.3g}  Δ {row['difference']:+.3g} ± "
                         f"{row['standard_error']:.2g}{flag}")
    lines += [os.path.join(out, name) for name in ("rates.csv", "rates.md", "rates.png")]
    return lines
