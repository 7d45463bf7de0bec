"""C, Z (several conventions) and thickness of deposited piles: one row per pile directory.

usage: measure_piles.py OUT.csv RECIPE=DIR_GLOB ...
Conventions of Z (SPEC §5.8 is `z`):
  z            active contacts (R_n > 0) per grain, a wall contact counted once (unjam's Z)
  z_grains     active grain-grain contacts only: 2 n_gg / N
  z_norattlers unjam's Z without rattlers (grains < 2 contacts removed recursively)
  z_nr_once    Z without rattlers removed once (grains with < 2 active contacts, no repetition)
  z_detected   every detected contact (gap < alert distance, R_n >= 0) per grain, walls once
  z_gapE       contacts with a gap below E mean diameters (touching), active or not, walls once
C: c_pile = area / (L x mean surface height) (unjam's summary), c_window (interior window).
"""
import csv, glob, json, sys
import h5py, numpy as np


def last_row(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows[-1]


def pile_numbers(d):
    s = json.load(open(f"{d}/summary.json"))
    row = last_row(f"{d}/series.csv")
    with h5py.File(f"{d}/pile.h5", "r") as f:
        n = f["disks/r"].shape[0]
        a, b = f["contacts/a"][()], f["contacts/b"][()]
        rn = f["contacts/rn"][()]
        gap = f["contacts/gap"][()] / (2 * f["disks/r"][()].mean())
    active = rn > 0
    wall = a >= n
    deg = np.zeros(n)
    np.add.at(deg, b[active], 1)
    np.add.at(deg, a[active & ~wall], 1)
    degall = np.zeros(n)
    np.add.at(degall, b, 1)
    np.add.at(degall, a[~wall], 1)
    keep = deg >= 2

    def z_within(eps):  # contacts with gap below eps mean diameters, walls once
        close = gap < eps
        return (2.0 * np.sum(close & ~wall) + np.sum(close & wall)) / n
    return {
        "steps": s["steps"], "c_pile": s["solid_fraction"], "c_window": float(row["c_window"]),
        "z": float(row["z"]), "z_grains": 2.0 * np.sum(active & ~wall) / n,
        "z_norattlers": float(row["z_norattlers"]), "z_nr_once": deg[keep].mean(),
        "z_detected": degall.mean(), "z_gap1e-4": z_within(1e-4), "z_gap1e-3": z_within(1e-3),
        "z_gap1e-2": z_within(1e-2), "rattlers": float(np.mean(deg < 2)),
        "thickness": s["thickness"], "max_overlap": s["max_overlap"],
    }


def main():
    out = sys.argv[1]
    rows = []
    for arg in sys.argv[2:]:
        recipe, pattern = arg.split("=", 1)
        for d in sorted(glob.glob(pattern)):
            try:
                r = pile_numbers(d)
            except (OSError, KeyError) as e:
                print("skip", d, e, file=sys.stderr)
                continue
            rows.append({"recipe": recipe, "pile": d.rstrip("/").split("/")[-1], **r})
    keys = list(rows[0].keys())
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        w.writerows(rows)
    cols = ["c_pile", "c_window", "z", "z_grains", "z_norattlers", "z_nr_once", "z_detected",
            "z_gap1e-4", "z_gap1e-3", "z_gap1e-2",
            "rattlers", "thickness", "steps"]
    print("recipe n " + " ".join(cols))
    for recipe in dict.fromkeys(r["recipe"] for r in rows):
        sel = [r for r in rows if r["recipe"] == recipe]
        print(recipe, len(sel), " ".join(
            f"{np.mean([r[c] for r in sel]):.4g}±{np.std([r[c] for r in sel], ddof=1) if len(sel) > 1 else 0:.2g}"
            for c in cols))
    markdown(rows)


def markdown(rows):
    """The table of docs/deposition.md: mean ± std over the piles of each recipe."""
    cols = [("c_pile", "C", 3), ("c_window", "C window", 3), ("z", "Z", 2),
            ("z_grains", "Z no walls", 2), ("z_norattlers", "Z no rattlers", 2),
            ("z_gap1e-3", "Z gap < 1e-3 d", 2), ("thickness", "thickness [d]", 1),
            ("steps", "steps", 0)]
    print("| recipe | piles | " + " | ".join(c[1] for c in cols) + " |")
    print("|---|---|" + "---|" * len(cols))
    for recipe in dict.fromkeys(r["recipe"] for r in rows):
        sel = [r for r in rows if r["recipe"] == recipe]
        cells = []
        for key, _, digits in cols:
            v = np.array([r[key] for r in sel], dtype=float)
            sd = np.std(v, ddof=1) if len(v) > 1 else 0.0
            cells.append(f"{v.mean():.{digits + 1}f} ± {sd:.{digits + 1}f}" if digits else
                         f"{v.mean():.0f} ± {sd:.0f}")
        print(f"| {recipe} | {len(sel)} | " + " | ".join(cells) + " |")


main()
