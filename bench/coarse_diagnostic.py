"""Could a coarse (multilevel) correction help NLGS on the hard steps? A measurement on captured
contact problems (issue 8), not a solver of the engine.

    PYTHONPATH=python /usr/bin/python3 bench/coarse_diagnostic.py DUMP.h5... \
        [--out bench/results/<machine>_coarse_diagnostic.csv]

For each dump (bench/hard_problems, read by pcg_prototype.Problem): plain NLGS sweeps in problem
order (pcg_prototype.nlgs_path) from the warm start, the impulses x_k kept after k sweeps, run
on until the criterion holds to TIGHT (a tenth of the engine's tolerance; with a hundredth, a
load step NLGS solves in 100 sweeps ran about to the 20 000-sweep cap): x*. The error
e_k = x_k − x* in the energy norm ‖e‖²_W = eᵀWe (the kinetic energy of the velocity error; W's
null space, the self-balanced impulses, costs nothing there, as it costs the criterion little).

A two-level method corrects x by the Galerkin step x ← x + P (PᵀWP)⁺ Pᵀ(−g), g = W x + q, on
a coarse space P. On the linear part of the problem (the contacts keeping their status) that
step removes exactly the W-orthogonal projection of e onto range(P): the share of ‖e_k‖²_W it
removes, eᵀWP (PᵀWP)⁺ PᵀWe / eᵀWe, is what a coarse correction could gain at best after k
sweeps, before the law's projection undoes some of it. The Rayleigh quotient eᵀWe / eᵀDe
(D = diag W) says where e lies in W's spectrum: 1 for an error spread over W's typical modes,
≪ 1 for one in its near-null space (the self-balanced impulses that the sweeps leave slowest). Coarse spaces (aggregation as in
algebraic multigrid, from the contact graph, no geometry):
- `aggregates_hN`: the grains grouped greedily into balls of N hops of the contact graph; a
  contact belongs to the aggregate of its grain b; two coarse unknowns per aggregate, the same
  increment of R_n on all its contacts and the same of R_t;
- `smoothed_hN`: the same columns smoothed once by damped Jacobi, (I − ⅔ D⁻¹W) P, as smoothed
  aggregation does;
- `stress_hN`: three unknowns per aggregate, a uniform increment of the stress on its contacts
  (stress_space): the smooth mode of a granular medium, whose normals turn from contact to
  contact.
A share near 1 at the k where NLGS is slow would make a multilevel solver worth building; a
small one says the error the sweeps leave is not in the smooth modes such a space holds.
"""

import argparse
import csv
import os
import sys
from collections import deque

import numpy as np
import scipy.sparse as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pcg_prototype as pp  # noqa: E402

TIGHT = 0.1  # x*: the criterion's ratio below this (the tolerance divided by 10)
KEEP = (5, 10, 20, 50, 100)
HOPS = (1, 2, 3)


def nlgs_path(p, keep=KEEP, tight=TIGHT, max_sweeps=6000, check_every=10):
    """({k: x_k}, sweeps to the criterion, sweeps to `tight`, x*) of plain NLGS sweeps."""
    W = p.W.tocsr()
    x = p.project(p.x0.copy())
    u = W @ x + p.q
    kept, converged = {}, -1
    for sweep in range(1, max_sweeps + 1):
        pp.sweep(p, W, x, u)
        if sweep in keep:
            kept[sweep] = x.copy()
        if sweep % check_every == 0:
            u = W @ x + p.q
            ratio = p.ratio(x, u)
            if converged < 0 and ratio < 1.0:
                converged = sweep
            if ratio < tight and sweep >= max(keep):
                return kept, converged, sweep, x
    return kept, converged, -1, x


def grain_aggregates(inv_m, a, b, hops):
    """Aggregate index of each body: greedy balls of `hops` steps of the contact graph between
    grains (the walls, inv_m = 0, join no aggregate)."""
    n_bodies = inv_m.size
    grains = [i for i in range(n_bodies) if inv_m[i] > 0]
    neighbours = [[] for _ in range(n_bodies)]
    for i, j in zip(a.tolist(), b.tolist()):
        if inv_m[i] > 0 and inv_m[j] > 0:
            neighbours[i].append(j)
            neighbours[j].append(i)
    label = -np.ones(n_bodies, dtype=int)
    count = 0
    for seed in grains:
        if label[seed] >= 0:
            continue
        label[seed] = count
        queue = deque([(seed, 0)])
        while queue:
            node, depth = queue.popleft()
            if depth == hops:
                continue
            for other in neighbours[node]:
                if label[other] < 0:
                    label[other] = count
                    queue.append((other, depth + 1))
        count += 1
    return label, count


def coarse_space(p, label, count, b):
    """P (2m × 2·count): per aggregate one column for R_n and one for R_t of its contacts."""
    m = p.m
    agg = label[b]
    rows = np.concatenate([np.arange(m), m + np.arange(m)])
    cols = np.concatenate([2 * agg, 2 * agg + 1])
    return sp.csr_matrix((np.ones(2 * m), (rows, cols)), shape=(2 * m, 2 * count))


def stress_space(p, label, count, b, nx, ny, lever):
    """P (2m × 3·count): per aggregate the impulses of a uniform stress increment δσ (xx, yy,
    xy) on its contacts, R_n = n·δσ·n ℓ and R_t = t·δσ·n ℓ, t = (−n_y, n_x), ℓ = r_a + r_b."""
    m = p.m
    agg = label[b]
    tx, ty = -ny, nx
    columns = ((nx * nx, tx * nx), (ny * ny, ty * ny), (2 * nx * ny, tx * ny + ty * nx))
    rows, cols, vals = [], [], []
    for j, (normal, tangent) in enumerate(columns):
        rows += [np.arange(m), m + np.arange(m)]
        cols += [3 * agg + j, 3 * agg + j]
        vals += [normal * lever, tangent * lever]
    return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                         shape=(2 * m, 3 * count))


def captured_share(W, P, e):
    """Share of ‖e‖²_W removed by the Galerkin correction on range(P)."""
    we = W @ e
    energy = e @ we
    if not energy > 0:
        return float("nan")
    A = (P.T @ W @ P).toarray()
    rhs = P.T @ we
    y = np.linalg.lstsq(A, rhs, rcond=1e-12)[0]
    return float(rhs @ y / energy)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dumps", nargs="+")
    parser.add_argument("--out", default="")
    args = parser.parse_args()
    for path in args.dumps:
        p = pp.Problem(path)
        with pp.h5py.File(path, "r") as f:
            a, b = f["contacts"]["a"][()].astype(int), f["contacts"]["b"][()].astype(int)
            inv_m = f["bodies"]["inv_m"][()]
            nx, ny = f["contacts"]["nx"][()], f["contacts"]["ny"][()]
            lever = f["contacts"]["ra"][()] + f["contacts"]["rb"][()]
        kept, converged, tight_sweeps, x_star = nlgs_path(p)
        name = os.path.basename(path)
        print(f"{name}: {p.m} contacts, criterion after {converged} sweeps, TIGHT after "
              f"{tight_sweeps}", flush=True)
        spaces = {}
        smoother = sp.identity(2 * p.m) - (2.0 / 3.0) * sp.diags(p.inv_d) @ p.W
        for hops in HOPS:
            label, count = grain_aggregates(inv_m, a, b, hops)
            P = coarse_space(p, label, count, b)
            spaces[f"aggregates_h{hops}"] = (P, count)
            spaces[f"smoothed_h{hops}"] = ((smoother @ P).tocsr(), count)
            spaces[f"stress_h{hops}"] = (stress_space(p, label, count, b, nx, ny, lever), count)
        rows = []
        for k, x in sorted(kept.items()):
            e = x - x_star
            rayleigh = float(e @ (p.W @ e)) / float(e @ (p.d * e))
            for space, (P, count) in spaces.items():
                share = captured_share(p.W, P, e)
                rows.append({"problem": name, "after_sweeps": k, "rayleigh": rayleigh,
                             "space": space, "aggregates": count, "captured_share": share})
                print(f"{name} k={k:4d} eᵀWe/eᵀDe {rayleigh:.2e} {space:14s} aggregates "
                      f"{count:5d} share {share:.3f}", flush=True)
        if args.out:
            append_rows(args.out, rows)


def append_rows(path, rows):
    """Appends one problem's rows to the CSV (the header if the file is new)."""
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        if new:
            writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()
