"""Projected conjugate gradient on captured contact problems (issue 8): a measurement, not a
solver of the engine.

    PYTHONPATH=python /usr/bin/python3 bench/pcg_prototype.py DUMP.h5... [--validate N]
        [--out bench/results/<machine>_pcg_prototype.csv]

Reads contact problems dumped by bench/hard_problems (contact-problem HDF5), builds the
Delassus matrix W = H M⁻¹ Hᵀ as a sparse matrix (scipy) and solves the exact Signorini–Coulomb
problem with the projected conjugate gradient of Renouf and Alart (CMAME 2005) in the form
below, to the engine's criterion (QM/16 at tol = 1.666e-4 on LMGC90's norms of the impulses,
convergence.hpp). It counts iterations and products by W; their cost in sweeps is the
question, not its Python wall time. `--validate N` also runs plain NLGS sweeps (problem order,
a check every 10) on the first N dumps, to check that this reading of the problem and of the
criterion gives the engine's sweep counts (the dump's name carries them).

The method. With the thresholds s = μ R_n frozen, the problem is the convex QP
min ½ Rᵀ W R + qᵀ R on the box R_n ≥ 0, |R_t| ≤ s. Its projected CG (Polyak): the gradient
g = W R + q, reduced on the free set (components at a bound that the gradient pushes outwards
are zeroed), Jacobi-preconditioned (D = diag W), a conjugate direction p = z + β p_old
(Polyak–Ribière, β ≥ 0), the exact line-search
step α = gᵀp / pᵀWp, and the step projected onto the law: R ← coulomb_projection(R − αp), the
same projection as the NLGS's, so the thresholds follow R_n at every iteration (the Tresca
fixed point merged into the iterations, as APGD and the NLGS do). Its fixed points are the
Signorini–Coulomb solutions. Two products by W per iteration (Wp, and g at the projected R).
Rejected: restarting the conjugacy (β = 0) whenever the active set changes, as the projected CG
for bound constraints does: some contact changes bound at every iteration of these problems,
so it is preconditioned steepest descent, and it did not converge in 3000 iterations on two
problems the NLGS solves in 100 sweeps.
"""

import argparse
import csv
import os
import re
import sys

import h5py
import numpy as np
import scipy.sparse as sp

TOL = 1.666e-4
MAX_BOUND = 16.666  # qm16: the max norms' bound


def load(path):
    with h5py.File(path, "r") as f:
        attrs = dict(f.attrs)
        b = {k: f["bodies"][k][()] for k in f["bodies"]}
        c = {k: f["contacts"][k][()] for k in f["contacts"]}
    return attrs, b, c


def gap_term(gap, inv_h, recovery, slop):
    closing = np.where(gap > 0.0, gap * inv_h, 0.0)
    recover = (recovery > 0.0) & (gap < -slop)
    return np.where(recover, recovery * (gap + slop) * inv_h, closing)


class Problem:
    """W, q, the diagonal blocks and μ of one dump. Unknowns x = (R_n, R_t) stacked."""

    def __init__(self, path):
        attrs, b, c = load(path)
        m, nb = len(c["a"]), len(b["inv_m"])
        a, bb = c["a"].astype(int), c["b"].astype(int)
        inv_i = np.zeros(nb)
        for body, lever, ratio in ((a, c["ra"], c["ca"]), (bb, c["rb"], c["cb"])):
            ok = lever > 0
            inv_i[body[ok]] = ratio[ok] / lever[ok]
        nx, ny = c["nx"], c["ny"]
        k = np.arange(m)
        # rows 0..m-1: u_n; m..2m-1: u_t; columns 3*body + (vx, vy, w)
        rows = np.concatenate([k, k, k, k, m + k, m + k, m + k, m + k, m + k, m + k])
        cols = np.concatenate([3 * bb, 3 * bb + 1, 3 * a, 3 * a + 1,
                               3 * bb, 3 * bb + 1, 3 * bb + 2, 3 * a, 3 * a + 1, 3 * a + 2])
        vals = np.concatenate([nx, ny, -nx, -ny, -ny, nx, -c["rb"], ny, -nx, -c["ra"]])
        self.H = sp.csr_matrix((vals, (rows, cols)), shape=(2 * m, 3 * nb))
        minv = np.stack([b["inv_m"], b["inv_m"], inv_i], axis=1).ravel()
        self.W = (self.H @ sp.diags(minv) @ self.H.T).tocsr()
        v_free = np.stack([b["vx"], b["vy"], b["w"]], axis=1).ravel()
        x0 = np.concatenate([c["rn"], c["rt"]])
        # the dump's bodies hold the free velocities (the warm start is not applied)
        q = self.H @ v_free
        q[:m] += gap_term(c["gap"], 1.0 / attrs["h"], attrs["overlap_recovery"],
                          attrs["overlap_slop"])
        self.q, self.x0, self.m, self.mu = q, x0, m, c["mu"]
        self.inv_d = np.concatenate([c["inv_w_nn"], c["inv_w_tt"]])
        self.d = 1.0 / self.inv_d
        diag = self.W.diagonal()
        self.diagonal_error = float(np.max(np.abs(diag * self.inv_d - 1.0)))

    def split(self, x):
        return x[:self.m], x[self.m:]

    def project(self, x):
        """coulomb_projection (local_law.hpp) of trial impulses, per contact."""
        rn, rt = self.split(x)
        limit = self.mu * rn
        out_t = np.where(rn <= 0, 0.0, np.where(np.abs(rt) <= limit, rt,
                                                np.copysign(limit, rt)))
        return np.concatenate([np.where(rn <= 0, 0.0, rn), out_t])

    def ratio(self, x, u):
        """criterion_ratio of qm16 at impulses x with local velocities u = W x + q."""
        local = self.project(x - u * self.inv_d)
        rn, rt = self.split(x)
        ln, lt = self.split(local)
        wnn, wtt = self.split(self.d)
        mrn, mrt = 0.5 * (rn + ln), 0.5 * (rt + lt)
        dun, dut = wnn * (ln - rn), wtt * (lt - rt)
        du2 = dun ** 2 + dut ** 2
        r2 = mrn ** 2 + mrt ** 2
        wr2 = 0.5 * ((wnn * rn) ** 2 + (wtt * rt) ** 2 + (wnn * ln) ** 2 + (wtt * lt) ** 2)
        wrr = 0.5 * (wnn * rn ** 2 + wtt * rt ** 2 + wnn * ln ** 2 + wtt * lt ** 2)
        on = (mrn != 0) | (mrt != 0)
        n = int(on.sum())
        if n == 0:
            return 0.0
        quad_wr = np.sqrt(wr2[on].sum() / n)
        mean_wrr = wrr[on].sum() / n
        quad_dv = np.sqrt(du2[on].sum() / n) / (quad_wr * TOL)
        quad_dvr = np.sqrt((du2 * r2)[on].sum() / n) / (mean_wrr * TOL)
        mean_dvor = (mrn * dun + mrt * dut)[on].sum() / (wrr[on].sum() * TOL)
        maxm_dv = np.sqrt(du2[on].max()) / (quad_wr * TOL)
        maxm_dvr = np.sqrt((du2 * r2)[on].max()) / (mean_wrr * TOL)
        return max(abs(mean_dvor), quad_dv, quad_dvr, maxm_dv / MAX_BOUND, maxm_dvr / MAX_BOUND)


def sweep(p, W, x, u):
    """One plain NLGS sweep in problem order, in place: x the impulses, u = W x + q kept."""
    indptr, indices, data = W.indptr, W.indices, W.data
    m, inv_d, mu = p.m, p.inv_d, p.mu
    for k in range(m):
        rn_t = x[k] - u[k] * inv_d[k]
        rt_t = x[m + k] - u[m + k] * inv_d[m + k]
        if rn_t <= 0:
            rn, rt = 0.0, 0.0
        else:
            lim = mu[k] * rn_t
            rn, rt = rn_t, (rt_t if abs(rt_t) <= lim else np.copysign(lim, rt_t))
        for row, new in ((k, rn), (m + k, rt)):
            delta = new - x[row]
            if delta != 0.0:
                x[row] = new
                lo, hi = indptr[row], indptr[row + 1]
                u[indices[lo:hi]] += data[lo:hi] * delta


def nlgs(p, max_sweeps=10000, check_every=10):
    """Plain NLGS sweeps in problem order, a check every `check_every`: sweeps to converge."""
    W = p.W.tocsr()
    x = p.project(p.x0.copy())
    u = W @ x + p.q
    for n in range(1, max_sweeps + 1):
        sweep(p, W, x, u)
        if n % check_every == 0:
            u = W @ x + p.q
            if p.ratio(x, u) < 1.0:
                return n
    return -1


def reduced_gradient(p, x, g):
    """g with the components that a bound stops zeroed (the thresholds s = μ R_n frozen)."""
    rn, rt = p.split(x)
    gn, gt = p.split(g)
    closed = rn > 0
    gn = np.where(~closed & (gn > 0), 0.0, gn)
    s = p.mu * rn
    at_top = closed & (rt >= s) & (gt < 0)
    at_bottom = closed & (rt <= -s) & (gt > 0)
    gt = np.where(~closed | at_top | at_bottom, 0.0, gt)
    return np.concatenate([gn, gt])


def pcg(p, max_iterations=5000, check_every=1):
    """(iterations, products by W, restarts) of the projected CG to the criterion; −1 if not."""
    x = p.project(p.x0.copy())
    g = p.W @ x + p.q
    products, restarts = 1, 0
    r = reduced_gradient(p, x, g)
    z = r * p.inv_d
    direction = z.copy()
    zr = z @ r
    for it in range(1, max_iterations + 1):
        wp = p.W @ direction
        curvature = direction @ wp
        products += 1
        if not curvature > 0:
            return -1, products, restarts
        alpha = (r @ direction) / curvature
        x = p.project(x - alpha * direction)
        g = p.W @ x + p.q
        products += 1
        if it % check_every == 0 and p.ratio(x, g) < 1.0:
            return it, products, restarts
        r_new = reduced_gradient(p, x, g)
        z_new = r_new * p.inv_d
        zr_new = z_new @ r_new
        if not zr > 0:
            beta = 0.0
            restarts += 1
        else:
            beta = max(0.0, (z_new @ (r_new - r)) / zr)
        direction = z_new + beta * direction
        r, z, zr = r_new, z_new, zr_new
    return -1, products, restarts


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dumps", nargs="+")
    parser.add_argument("--validate", type=int, default=0)
    parser.add_argument("--max-iterations", type=int, default=3000)
    parser.add_argument("--out", default="")
    args = parser.parse_args()
    rows = []
    for n, path in enumerate(args.dumps):
        p = Problem(path)
        name = os.path.basename(path)
        engine = re.search(r"_(\d+)sw", name)
        row = {"problem": name, "contacts": p.m, "engine_nlgs_sweeps":
               int(engine.group(1)) if engine else -1,
               "w_diagonal_error": f"{p.diagonal_error:.2e}",
               "start_ratio": f"{p.ratio(p.project(p.x0), p.W @ p.project(p.x0) + p.q):.4g}"}
        if n < args.validate:
            row["python_nlgs_sweeps"] = nlgs(p)
        it, products, restarts = pcg(p, args.max_iterations)
        row.update(pcg_iterations=it, pcg_products=products, pcg_restarts=restarts)
        rows.append(row)
        print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
    if args.out:
        keys = list(dict.fromkeys(k for r in rows for k in r))
        new = not os.path.exists(args.out)
        with open(args.out, "a", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=keys, restval="")
            if new:
                writer.writeheader()
            writer.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
