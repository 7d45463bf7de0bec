"""The ensemble report: `python3 -m unjam.report ENSEMBLE_DIR`.

Aggregates the ensemble (aggregate/<protocol>.csv, aggregate/ensemble.h5), draws Figs. 2–15
(figures/figNN.png and .pdf) and writes report.html (the conditions of the ensemble, the table
of the paper's numbers beside ours with a note on each row outside the paper's band, then the
figures) and report.csv (the same table), all under ENSEMBLE_DIR. It prints the conditions and
the flagged rows, and refuses a directory that is not an ensemble (no ensemble.json).
"""

import argparse
import csv
import html
import math
import os
import sys

from . import aggregate, conditions, figures, io, paper

CAPTIONS = {
    2: "Surface slope θ(t) for θ_rev = 10° (gray) and 18° (black); bands: θ_r and θ_a, mean ± "
       "std over the tilt runs.",
    3: "Density of critical contacts ν, (a) first loading from θ = 0, (b) from −θ_rev towards "
       "the avalanche (large_cycle).",
    4: "Relaxation of ν after the rotation stops at t = 0, θ = 3, 11, 16, 18, 20°.",
    5: "ν(θ) over the cycles, θ_rev = 18°.",
    6: "Correlation length of critical contacts r_c(θ), θ_rev = 18°.",
    7: "Shear stress ratio σ_T/σ_N (a) and principal stress direction Ψ (b).",
    8: "Volumetric strain ε_V against θ (a) and t with the fitted compaction rates (b).",
    9: "Kinetic energy per grain E_k / (m̄ g d̄).",
    10: "Coordination number Z.",
    11: "Fabric anisotropy Λ (a) and fabric direction Φ (b).",
    12: "Principal stress direction of the strong network Ψ^s.",
    13: "Fabric direction of the strong network Φ^s.",
    14: "Principal stress direction of the weak network Ψ^w.",
    15: "Fabric direction of the weak network Φ^w.",
}
TABLE_HEADER = ["quantity", "paper", "ours", "value", "spread", "unit", "piles", "source",
                "how", "note"]


def table_rows(rows, notes=None):
    """The table as lists of strings, in TABLE_HEADER order; `notes`: {label: note}."""
    notes = notes or {}
    table = []
    for row in rows:
        q, m = row.quantity, row.measurement
        value = spread = piles = source = ""
        if m is not None:
            value = f"{m.value * q.scale:.6g}"
            spread = f"{m.spread * q.scale:.3g}" if math.isfinite(m.spread) else ""
            piles, source = str(m.n), m.source
        table.append([q.label, q.paper, paper.format_ours(row), value, spread, q.unit, piles,
                      source, q.how, notes.get(q.label, "")])
    return table


def write_table_csv(table, path):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(TABLE_HEADER)
        writer.writerows(table)


def _html_table(header, rows):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _runs_section(ensemble, curves):
    rows = [[protocol, len(ensemble.runs(protocol)), curve.length,
             int(curve.index["step"][-1]) if curve.length else 0]
            for protocol, curve in curves.items()]
    text = _html_table(["protocol", "piles", "common samples", "last common step"], rows)
    if ensemble.skipped:
        text += "<p>Left out: " + html.escape(
            "; ".join(f"{name} ({why})" for name, why in ensemble.skipped)) + "</p>"
    return text


def _figures_section(png_paths, directory):
    parts = []
    for path in png_paths:
        number = int(os.path.basename(path)[3:5])
        rel = os.path.relpath(path, directory)
        pdf = rel[:-4] + ".pdf"
        parts.append(f'<figure><img src="{html.escape(rel)}" alt="Fig. {number}">'
                     f"<figcaption>Fig. {number}. {html.escape(CAPTIONS[number])} "
                     f'(<a href="{html.escape(pdf)}">PDF</a>)</figcaption></figure>')
    return "\n".join(parts)


STYLE = ("body{font-family:sans-serif;max-width:1100px;margin:auto}"
         "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #bbb;"
         "padding:3px 6px;text-align:left}th{background:#eee}img{max-width:100%}"
         "figure{margin:2em 0}")


def conditions_text(cond, notes):
    """The report's first screen: the conditions, then the rows outside the paper's band."""
    lines = ["Conditions of the ensemble"] + ["  " + line for line in cond.lines()]
    lines.append("")
    if notes:
        lines.append(f"{len(notes)} rows outside the paper's band (our reading of its values):")
        lines += [f"  {label}: {note}" for label, note in notes.items()]
    else:
        lines.append("Every row with a value lies within the paper's band.")
    return "\n".join(lines)


def write_html(path, ensemble, curves, table, png_paths, cond=None, notes=None):
    directory = os.path.dirname(os.path.abspath(path))
    columns = [0, 1, 2, 6, 7, 8, 9]  # quantity, paper, ours, piles, source, how, note
    rows = [[row[j] for j in columns] for row in table]
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>unjam report</title>"
            f"<style>{STYLE}</style></head><body>"
            f"<h1>Ensemble report: {html.escape(os.path.abspath(ensemble.dir))}</h1>"
            "<p>Deboeuf et al., Phys. Rev. E 72, 051305 (2005): the paper's numbers beside "
            "ours (mean ± ensemble spread).</p>"
            "<h2>Conditions</h2><pre>" + html.escape(conditions_text(cond, notes or {})
                                                      if cond else "unknown") + "</pre>"
            "<h2>Runs</h2>" + _runs_section(ensemble, curves) +
            "<h2>Numbers</h2>" + _html_table([TABLE_HEADER[j] for j in columns], rows) +
            "<h2>Figures</h2>" + _figures_section(png_paths, directory) + "</body></html>")
    with open(path, "w") as handle:
        handle.write(page)


def build_report(directory, include_running=False, width=aggregate.SLIDE_WINDOW,
                 only_complete_piles=False):
    """Aggregate, draw and tabulate an ensemble directory; returns the report.html path.
    only_complete_piles: the piles all of whose runs are complete, alone (a running ensemble).
    Raises conditions.NotAnEnsemble for a directory without ensemble.json."""
    cond = conditions.read_conditions(directory, only_complete_piles)
    ensemble = io.load_ensemble(directory, include_running=include_running,
                                only_complete_piles=only_complete_piles)
    curves, angles = aggregate.aggregate_ensemble(ensemble, width)
    aggregate.write_aggregates(directory, curves, angles)
    ctx = paper.Context(ensemble, curves, angles)
    png_paths = figures.draw_all(ctx, os.path.join(directory, "figures"))
    rows = paper.evaluate(ctx)
    notes = conditions.flag_rows(rows, cond)
    table = table_rows(rows, notes)
    write_table_csv(table, os.path.join(directory, "report.csv"))
    html_path = os.path.join(directory, "report.html")
    write_html(html_path, ensemble, curves, table, png_paths, cond, notes)
    with open(os.path.join(directory, "conditions.txt"), "w") as handle:
        handle.write(conditions_text(cond, notes) + "\n")
    return html_path


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m unjam.report", description=__doc__)
    parser.add_argument("ensemble_dir", help="directory holding ensemble.json and the runs")
    parser.add_argument("--include-running", action="store_true",
                        help="also use unfinished runs (they truncate the ensemble curves)")
    parser.add_argument("--window", type=float, default=aggregate.SLIDE_WINDOW,
                        help="slide-average window in θ [°] (default 1)")
    parser.add_argument("--complete-piles", action="store_true",
                        help="only the piles all of whose runs are complete, so that every "
                             "row counts the same piles (a report of a running ensemble)")
    args = parser.parse_args(argv)
    if args.complete_piles and args.include_running:
        parser.error("--complete-piles and --include-running exclude each other")
    if not os.path.isdir(args.ensemble_dir):
        parser.error(f"{args.ensemble_dir} is not a directory")
    try:
        conditions.read_conditions(args.ensemble_dir)
    except conditions.NotAnEnsemble as why:
        parser.error(str(why))
    path = build_report(args.ensemble_dir, args.include_running, args.window,
                        args.complete_piles)
    with open(os.path.join(args.ensemble_dir, "conditions.txt")) as handle:
        print(handle.read(), file=sys.stderr, end="")
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
