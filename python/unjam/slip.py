"""The contacts' accumulated slip (issue 14): is the slip of critical contacts the plastic
variable? Per contact, from a snapshot (docs/hdf5.md, contacts/slip and contacts/slip_total [m]);
over a run, from series.csv (slip_mean, slip_max, slip_step [d̄] beside rc [d̄]).

    python3 -m unjam.slip RUN_DIR [SNAPSHOT.h5] -o OUT_DIR

writes OUT_DIR/slip_distribution.csv (the histogram), slip_depth.csv (slip by depth bin),
slip_summary.json (the correlations; those over the series use its rows up to the snapshot) and
slip_map.png, slip_distribution.png.

Definitions (docs/observables.md): s = Σ |u_t| h over the steps a contact ended critical, since
the contact formed or the protocol began. The contacts are the active grain–grain ones (R_n > 0,
the set of ν). Depth = h(x) − y of the contact's point, h(x) the free surface on bins of d̄ (the
top of the highest disk in the bin, SPEC §5.6), in d̄.
"""

import argparse
import json
import pathlib
from dataclasses import dataclass

import numpy as np

from .io import load_snapshot, read_series


@dataclass
class ContactSlip:
    """The active grain–grain contacts of one snapshot (arrays, one entry a contact)."""

    x: np.ndarray  # contact point [d̄] (the middle of the two centres), box frame
    y: np.ndarray
    depth: np.ndarray  # below the free surface [d̄]
    slip: np.ndarray  # accumulated critical slip [d̄]
    slip_total: np.ndarray  # accumulated slip, critical or not [d̄]
    critical: np.ndarray  # bool: sliding now
    d_bar: float  # mean diameter [m]
    box_length: float  # [d̄]
    theta_g: float  # [°]


def surface_height(x, y, r, box_length, bin_width):
    """h(x) on bins of `bin_width` (SPEC §5.6): the top of the highest disk whose centre is in
    the bin; an empty bin takes its neighbours' (linear interpolation between filled bins)."""
    n = max(1, int(np.ceil(box_length / bin_width)))
    k = np.clip((x / bin_width).astype(int), 0, n - 1)
    top = np.full(n, np.nan)
    np.fmax.at(top, k, y + r)
    filled = ~np.isnan(top)
    centres = (np.arange(n) + 0.5) * bin_width
    return centres, np.interp(centres, centres[filled], top[filled])


def contact_slip(snapshot):
    """ContactSlip of a SnapshotFile (io.load_snapshot)."""
    d, c = snapshot.disks, snapshot.contacts
    n = len(d["x"])
    d_bar = float(np.mean(2 * d["r"]))
    a, b = c["a"], c["b"]
    keep = (a < n) & (c["rn"] > 0)
    a, b = a[keep], b[keep]
    x = 0.5 * (d["x"][a] + d["x"][b])
    y = 0.5 * (d["y"][a] + d["y"][b])
    length = float(snapshot.attrs["box_length"])
    centres, top = surface_height(d["x"], d["y"], d["r"], length, d_bar)
    depth = np.interp(x, centres, top) - y
    return ContactSlip(x / d_bar, y / d_bar, depth / d_bar, c["slip"][keep] / d_bar,
                       c["slip_total"][keep] / d_bar, c["status"][keep] == 2, d_bar,
                       length / d_bar, float(snapshot.attrs["tilt_deg"]))


def slip_distribution(slip, bins_per_decade=5):
    """The histogram of the contacts' slip [d̄] on logarithmic bins: rows (low, high, count,
    fraction), plus the count of contacts that never slid (slip = 0, no log bin)."""
    slid = slip[slip > 0]
    zero = int(np.sum(slip == 0))
    if len(slid) == 0:
        return np.empty((0, 4)), zero
    lo = np.floor(np.log10(slid.min()) * bins_per_decade) / bins_per_decade
    hi = np.ceil(np.log10(slid.max()) * bins_per_decade) / bins_per_decade
    edges = 10.0 ** np.arange(lo, hi + 0.5 / bins_per_decade, 1.0 / bins_per_decade)
    if len(edges) < 2:
        edges = np.array([slid.min(), slid.max() * (1 + 1e-12)])
    counts, _ = np.histogram(slid, edges)
    rows = np.column_stack([edges[:-1], edges[1:], counts, counts / len(slip)])
    return rows, zero


def spearman(u, v):
    """Spearman's rank correlation (ties by mean rank); NaN with fewer than 3 points or a
    constant series."""
    u, v = np.asarray(u, float), np.asarray(v, float)
    ok = np.isfinite(u) & np.isfinite(v)
    u, v = u[ok], v[ok]
    if len(u) < 3:
        return float("nan")

    def ranks(z):  # 0-based ranks, tied values sharing their mean rank
        _, inverse, counts = np.unique(z, return_inverse=True, return_counts=True)
        end = np.cumsum(counts)
        return ((end - counts + end - 1) / 2.0)[inverse]

    ru, rv = ranks(u), ranks(v)
    if np.std(ru) == 0 or np.std(rv) == 0:
        return float("nan")
    return float(np.corrcoef(ru, rv)[0, 1])


def slip_by_depth(cs, bin_width=2.0):
    """Rows (depth_low, depth_high [d̄], contacts, mean slip [d̄], fraction that slid, fraction
    critical now), depth bins of `bin_width` d̄ (the strong/weak split's 2 d̄)."""
    top = max(float(np.max(cs.depth)) if len(cs.depth) else 0.0, bin_width)
    edges = np.arange(0.0, top + bin_width, bin_width)
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (cs.depth >= lo) & (cs.depth < hi)
        if m.sum() == 0:
            continue
        rows.append((lo, hi, int(m.sum()), float(cs.slip[m].mean()), float(np.mean(cs.slip[m] > 0)),
                     float(np.mean(cs.critical[m]))))
    return np.array(rows)


def series_correlations(series, last_step=None):
    """Spearman correlations of slip_mean and slip_step with rc and nu over a run's samples.
    The slips count from the protocol's start: give a run from a pile file, or one written with
    output.include_deposition = false (else the deposition's rows carry its own slips). With
    `last_step`, only the rows up to it (e.g. the loading before a snapshot)."""
    keep = np.isfinite(np.asarray(series["slip_mean"]))
    if last_step is not None:
        keep &= np.asarray(series["step"]) <= last_step
    out = {}
    for s in ("slip_mean", "slip_step"):
        for o in ("rc", "nu"):
            out[f"spearman_{s}_{o}"] = spearman(np.asarray(series[s])[keep],
                                                np.asarray(series[o])[keep])
    return out


def _plot(cs, rows, zero, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10, 3.6), dpi=150)
    order = np.argsort(cs.slip)
    positive = cs.slip[cs.slip > 0]
    vmin = np.percentile(positive, 5) if len(positive) else 1e-6
    vmax = cs.slip.max() if len(positive) else 1.0
    sc = ax.scatter(cs.x[order], cs.y[order], c=np.clip(cs.slip[order], vmin, None), s=4,
                    cmap="YlOrRd", norm=matplotlib.colors.LogNorm(vmin=vmin, vmax=vmax))
    ax.set_aspect("equal")
    ax.set_xlim(0, cs.box_length)
    ax.set_xlabel("x [d̄]")
    ax.set_ylabel("y [d̄]")
    ax.set_title(f"accumulated critical slip per active contact, θ_g = {cs.theta_g:.2f}° "
                 "(box frame; below the bar's foot drawn at its foot)", fontsize=9)
    fig.colorbar(sc, ax=ax, label="slip [d̄]", fraction=0.03)
    fig.tight_layout()
    fig.savefig(out / "slip_map.png")
    plt.close(fig)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8), dpi=150)
    if len(rows):
        filled = rows[rows[:, 2] > 0]  # an empty log bin has no point on a log axis
        centres = np.sqrt(filled[:, 0] * filled[:, 1])
        a1.loglog(centres, filled[:, 2] / (filled[:, 1] - filled[:, 0]) / len(cs.slip), "o")
    a1.set_xlabel("slip s [d̄]")
    a1.set_ylabel("P(s) [1/d̄] (of all active contacts)")
    a1.set_title(f"distribution; {zero} of {len(cs.slip)} contacts never slid")
    a2.semilogy(cs.depth[cs.slip > 0], cs.slip[cs.slip > 0], ".", ms=2, alpha=0.5)
    a2.set_xlabel("depth below the free surface [d̄]")
    a2.set_ylabel("slip [d̄]")
    a2.set_title("slip against depth (contacts that slid)")
    fig.tight_layout()
    fig.savefig(out / "slip_distribution.png")
    plt.close(fig)


def analyse(run_dir, snapshot_path, out):
    """Writes the CSV, JSON and PNG files of the module docstring; returns the summary dict."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    snapshot = load_snapshot(snapshot_path)
    cs = contact_slip(snapshot)
    rows, zero = slip_distribution(cs.slip)
    np.savetxt(out / "slip_distribution.csv", rows, delimiter=",", fmt="%.6g",
               header="slip_low_d,slip_high_d,contacts,fraction_of_active", comments="")
    depth = slip_by_depth(cs)
    np.savetxt(out / "slip_depth.csv", depth, delimiter=",", fmt="%.6g",
               header="depth_low_d,depth_high_d,contacts,mean_slip_d,fraction_slid,"
                      "fraction_critical", comments="")
    summary = {
        "snapshot": pathlib.Path(snapshot_path).name,
        "theta_g_deg": cs.theta_g,
        "active_contacts": int(len(cs.slip)),
        "never_slid": zero,
        "critical_now": int(cs.critical.sum()),
        "slip_mean_d": float(cs.slip.mean()) if len(cs.slip) else 0.0,
        "slip_median_d": float(np.median(cs.slip)) if len(cs.slip) else 0.0,
        "slip_max_d": float(cs.slip.max()) if len(cs.slip) else 0.0,
        "slip_total_mean_d": float(cs.slip_total.mean()) if len(cs.slip) else 0.0,
        "spearman_slip_depth": spearman(cs.slip, cs.depth),
        "mean_slip_critical_now_d": float(cs.slip[cs.critical].mean()) if cs.critical.any()
        else 0.0,
        "mean_slip_not_critical_d": float(cs.slip[~cs.critical].mean()) if (~cs.critical).any()
        else 0.0,
    }
    series = read_series(pathlib.Path(run_dir) / "series.csv")
    summary.update(series_correlations(series, last_step=int(snapshot.attrs["step"])))
    (out / "slip_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    _plot(cs, rows, zero, out)
    return summary


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m unjam.slip", description=__doc__.split("\n")[0])
    p.add_argument("run_dir")
    p.add_argument("snapshot", nargs="?", help="default: the run's last snapshot")
    p.add_argument("-o", "--output", default="slip")
    a = p.parse_args(argv)
    snap = a.snapshot or sorted((pathlib.Path(a.run_dir) / "snapshots").glob("*.h5"))[-1]
    print(json.dumps(analyse(a.run_dir, snap, a.output), indent=2))


if __name__ == "__main__":
    main()
