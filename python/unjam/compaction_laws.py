"""Laws of slow compaction against the number of cycles n, fitted by least squares.

- logarithmic: y(n) = y_1 + b ln n (linear least squares, exact);
- stretched exponential: y(n) = y_∞ + A exp(−(n/τ)^β);
- inverse logarithmic (Knight et al., Phys. Rev. E 51, 3957 (1995), for tapped grains):
  y(n) = y_∞ + A / (1 + B ln(1 + n/τ)), saturating as slowly as 1/ln n.
The last two are linear in (y_∞, A) for fixed (p, q) = (τ, β) or (B, τ): least squares on a
(p, q) grid (τ from TAU_RANGE cycles and B from KNIGHT_B_RANGE on a log scale, β in
BETA_RANGE), refined REFINE times on a grid of ±SPAN cells around the best point (a cell
shrinks 4× a round; ±SPAN cells follow the minimum along the curved τ–β valley where ±1 lost
it). The log law's b over each half of ln n (early: n ≤ √n_max, late: n ≥ √n_max) says
whether the compaction slows faster than logarithmically (late < early) without any fitted
law; the rate dy/dn over the last half of the cycles is the rate it ends at (0 at
saturation). The law with the smallest rms residual (`better`; the two saturating laws have
four parameters each, the log law two) describes the approach to saturation best; y_∞ is the
saturated value if a saturating law wins. Parameters on the edge of the ranges (`*_at_bound`)
mean the data do not determine the law (too few cycles, a decay within the first cycle, a
step); a τ beyond the cycles run means saturation is not reached and y_∞ is an extrapolation.
"""

import math
from dataclasses import dataclass

import numpy as np

TAU_RANGE = (0.1, 1e4)  # τ grid [cycles]
KNIGHT_B_RANGE = (1e-3, 1e3)  # B grid of the inverse-log law [-]
BETA_RANGE = (0.05, 2.0)  # β grid [-]
GRID = 81  # points per axis of the first (p, q) grid
REFINE = 14  # refinements of the grid around the best point ...
SPAN = 3  # ... over ±SPAN cells of the grid before (25 points: each cell a quarter of the last)


def fit_log(n, y):
    """(y_1, b, rms) of y = y_1 + b ln n."""
    n, y = np.asarray(n, dtype=float), np.asarray(y, dtype=float)
    b, y1 = np.polyfit(np.log(n), y, 1)
    rms = float(np.sqrt(np.mean((y1 + b * np.log(n) - y) ** 2)))
    return float(y1), float(b), rms


@dataclass(frozen=True)
class Law:
    """y = y_∞ + A e(n; p, q): linear in (y_∞, A) for fixed (p, q), fitted on a (p, q) grid
    (module docstring); an axis in `log_axes` is gridded on a log scale."""

    name: str  # prefix of its columns
    label: str
    params: tuple  # names of (p, q)
    basis: object  # (n, p, q) broadcast -> e
    p_range: tuple
    q_range: tuple
    log_axes: tuple  # (p on a log scale, q on a log scale)

    def curve(self, row, n):
        """The law with the parameters of a fit row, at n."""
        p, q = (row[f"{self.name}_{k}"] for k in self.params)
        return row[f"{self.name}_y_inf"] + row[f"{self.name}_A"] * self.basis(n, p, q)


STRETCHED = Law("se", "stretched", ("tau", "beta"),
                lambda n, tau, beta: np.exp(-(n / tau) ** beta), TAU_RANGE, BETA_RANGE,
                (True, False))
KNIGHT = Law("knight", "inverse log", ("B", "tau"),
             lambda n, b, tau: 1.0 / (1.0 + b * np.log1p(n / tau)), KNIGHT_B_RANGE, TAU_RANGE,
             (True, True))
LAWS = (STRETCHED, KNIGHT)


def _linear_fits(n, y, e):
    """Least squares of y = y_∞ + A e for every column of e (samples × grid points):
    (SSR, y_∞, A), one value a column."""
    e_mean, y_mean = e.mean(axis=0), y.mean()
    var_e = ((e - e_mean) ** 2).sum(axis=0)
    cov = ((e - e_mean) * (y - y_mean)[:, None]).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        amp = np.where(var_e > 0, cov / var_e, 0.0)
    y_inf = y_mean - amp * e_mean
    ssr = ((y[:, None] - y_inf - amp * e) ** 2).sum(axis=0)
    return ssr, y_inf, amp


def fit_law(n, y, law):
    """(y_∞, A, p, q, rms) of `law` (module docstring)."""
    n, y = np.asarray(n, dtype=float), np.asarray(y, dtype=float)
    ranges = [np.log(r) if log else np.asarray(r, dtype=float)
              for r, log in zip((law.p_range, law.q_range), law.log_axes)]
    axes = [np.linspace(*r, GRID) for r in ranges]
    for _ in range(REFINE + 1):
        u, v = np.meshgrid(*axes, indexing="ij")
        p, q = (np.exp(a) if log else a for a, log in zip((u, v), law.log_axes))
        ssr, y_inf, amp = _linear_fits(n, y, law.basis(n[:, None], p.ravel()[None, :],
                                                       q.ravel()[None, :]))
        best = int(np.nanargmin(ssr))
        i, j = np.unravel_index(best, u.shape)
        axes = [np.linspace(*_within(a[k], SPAN * (a[1] - a[0]), r), 25)
                for a, k, r in zip(axes, (i, j), ranges)]
    return (float(y_inf[best]), float(amp[best]), float(p[i, j]), float(q[i, j]),
            float(math.sqrt(ssr[best] / n.size)))


def _within(centre, half, bounds):
    """[centre − half, centre + half] clipped to bounds."""
    return max(centre - half, bounds[0]), min(centre + half, bounds[1])


def at_bound(p, q, law=STRETCHED, relative=1e-6):
    """Whether fitted parameters lie on the edge of the law's grid ranges: the law is then not
    determined by the data (e.g. a decay within the first cycle, or no curvature)."""
    def near(x, bounds):
        return any(abs(x - b) <= relative * abs(b) for b in bounds)
    return near(p, law.p_range) or near(q, law.q_range)


def half_slopes(n, y):
    """b of the log law over each half of ln n (n ≤ √n_max and n ≥ √n_max): a pure log law
    has equal halves; a late half smaller than the early one is compaction slowing towards
    saturation faster than logarithmically. NaN below 2 cycles a half."""
    n, y = np.asarray(n, dtype=float), np.asarray(y, dtype=float)
    split = math.sqrt(n[-1])
    halves = (n <= split, n >= split)
    return tuple(fit_log(n[h], y[h])[1] if np.count_nonzero(h) >= 2 else math.nan
                 for h in halves)


def late_rate(n, y):
    """dy/dn [per cycle] over the last half of the cycles (n ≥ n_max/2), by linear least
    squares: the rate the compaction ends at, 0 at saturation. NaN below 2 cycles."""
    n, y = np.asarray(n, dtype=float), np.asarray(y, dtype=float)
    late = n >= n[-1] / 2
    if np.count_nonzero(late) < 2:
        return math.nan
    return float(np.polyfit(n[late], y[late], 1)[0])


def fit_row(name, n, y):
    y1, b, rms_log = fit_log(n, y)
    b_early, b_late = half_slopes(n, y)
    row = {"quantity": name, "cycles": int(n.size), "log_y1": y1, "log_b": b,
           "log_rms": rms_log, "log_b_early": b_early, "log_b_late": b_late,
           "rate_late": late_rate(n, y)}
    rms = {"log": rms_log}
    for law in LAWS:
        y_inf, amp, p_fit, q_fit, rms[law.label] = fit_law(n, y, law)
        p, q = law.params
        row.update({f"{law.name}_y_inf": y_inf, f"{law.name}_A": amp, f"{law.name}_{p}": p_fit,
                    f"{law.name}_{q}": q_fit, f"{law.name}_rms": rms[law.label],
                    f"{law.name}_at_bound": at_bound(p_fit, q_fit, law)})
    row["better"] = min(rms, key=rms.get)
    return row
