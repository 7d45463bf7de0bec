"""The numbers Deboeuf et al. (PRE 72, 051305, 2005) state, and ours computed from an ensemble.

Each Quantity has the paper's value, a function computing ours from a Context (the loaded
ensemble and its aggregated curves), and a note of how. A function returns a Measurement:
the value and its ensemble spread. Two kinds of spread:
- per-pile quantities (fits, initial values, end values): the value is the mean over piles of
  the per-pile value, the spread its sample standard deviation over piles;
- extrema of an ensemble curve (ν_c, Λ max): the value is the extremum of the slide-averaged
  ensemble mean, the spread the standard deviation over piles at that sample.
A function raises Unavailable(reason) when the ensemble has no data for it.
"""

import math
from dataclasses import dataclass

import numpy as np

from .aggregate import describe, slide_average, split_branches
from .columns import CYCLE_PROTOCOLS, DEPOSIT, HOLD, LOADING, PROTOCOLS
from .io import pile_geometry

PAPER_A = 0.8  # σ_T/σ_N ≈ a tanθ on first loading
NEAR_ZERO = 1.0  # |θ| below this is "θ ≈ 0" for the residual stress ratio [°]
NEAR_REVERSAL = 1.0  # |θ_g| within this of θ_rev is "large inclination" for Ψ [°]
ONSET_MARGIN = 1.0  # I_max: samples this far below the pile's θ_a, to exclude the onset [°]


class Unavailable(Exception):
    """The ensemble cannot give this quantity; the message says why."""


@dataclass
class Measurement:
    value: float
    spread: float  # ensemble spread (see the module docstring); NaN for a single pile
    n: int  # piles
    source: str  # the protocol(s) used


@dataclass
class Context:
    ensemble: object  # io.Ensemble
    curves: dict  # protocol -> aggregate.EnsembleCurve
    angles: dict  # "theta_a" / "theta_r" -> aggregate.Stats

    def runs(self, *protocols):
        """(protocol, runs) of the first of `protocols` that has runs."""
        for protocol in protocols:
            if self.ensemble.runs(protocol):
                return protocol, self.ensemble.runs(protocol)
        raise Unavailable(f"no {' or '.join(protocols)} runs")


# --- per-run helpers ------------------------------------------------------------------------

def first_loading(series):
    """Boolean mask of the first loading (|θ_g| increasing from the start): the first loading
    piece and, in the same segment, the holds and loading pieces after it up to the last
    loading piece before anything else. A tilt's rotation holds at each rearrangement (SPEC
    §4) and then resumes: those holds are part of its loading to the avalanche; the hold at
    θ_a (the avalanche and the rest) is not."""
    mask = np.zeros(len(series["theta_g"]), dtype=bool)
    pieces = split_branches(series["segment"], series["branch"])
    first = next((k for k, p in enumerate(pieces) if p.branch == LOADING), None)
    if first is None:
        return mask
    last = first
    for k in range(first + 1, len(pieces)):
        if pieces[k].segment != pieces[first].segment or pieces[k].branch not in (LOADING, HOLD):
            break
        if pieces[k].branch == LOADING:
            last = k
    mask[pieces[first].start:pieces[last].stop] = True
    return mask


def after_first_loading(series):
    """Boolean mask of the samples after the first loading piece (the cycles proper)."""
    mask = first_loading(series)
    end = np.nonzero(mask)[0][-1] + 1 if mask.any() else 0
    after = np.zeros_like(mask)
    after[end:] = True
    return after


def rotation_direction(theta_g):
    """Sign of dθ_g/dt per sample [-]: +1 clockwise, −1 anticlockwise, 0 held."""
    return np.sign(np.gradient(np.asarray(theta_g, dtype=float)))


def slope_through_origin(x, y):
    """Least-squares b of y = b x [-], NaNs skipped; NaN when no pair is finite."""
    ok = np.isfinite(x) & np.isfinite(y)
    if not ok.any():
        return math.nan
    return float(np.sum(x[ok] * y[ok]) / np.sum(x[ok] ** 2))


def stress_ratio_slope(series, column="stress_ratio"):
    """a of σ_T/σ_N = a tanθ, least squares through the origin on the first loading; `column`
    is the whole pile's ratio or the interior window's (stress_ratio_win)."""
    mask = first_loading(series)
    return slope_through_origin(np.tan(np.deg2rad(series["theta"][mask])),
                                series[column][mask])


def residual_stress_ratio(series):
    """(σ_T/σ_N)_res relative to the typical stress ratio [-].

    After the first loading, σ_T/σ_N ≈ a tanθ − sign(dθ/dt)·res (the paper's ε = −1 on
    loading towards +θ): res = ½[mean(r − a tanθ | dθ/dt < 0) − mean(r − a tanθ | dθ/dt > 0)]
    over |θ| < NEAR_ZERO, with the pile's own a; typical = max |σ_T/σ_N| over the cycles.
    """
    after = after_first_loading(series)
    res = residual_stress(series, stress_ratio_slope(series), after)
    return res / np.nanmax(np.abs(series["stress_ratio"][after]))


def residual_stress(series, a, mask):
    """res of σ_T/σ_N ≈ a tanθ − sign(dθ/dt)·res over the samples of `mask` with |θ| <
    NEAR_ZERO [-]: half the difference of the mean of σ_T/σ_N − a tanθ between decreasing and
    increasing θ_g; NaN unless θ crosses 0 both ways within the mask."""
    theta = series["theta"]
    deviation = series["stress_ratio"] - a * np.tan(np.deg2rad(theta))
    direction = rotation_direction(series["theta_g"])
    near = mask & (np.abs(theta) < NEAR_ZERO)
    down, up = near & (direction < 0), near & (direction > 0)
    if not down.any() or not up.any():
        return math.nan
    return 0.5 * (np.nanmean(deviation[down]) - np.nanmean(deviation[up]))


def compaction_rate(series):
    """dε_V/dt [1/s]: slope of a least-squares line of ε_V against time over the run."""
    ok = np.isfinite(series["eps_v"])
    return float(np.polyfit(series["time"][ok], series["eps_v"][ok], 1)[0])


def thickness(run):
    """Initial pile thickness [d̄] = V0 / (L d̄²), V the pile area [m²]."""
    geometry = pile_geometry(run)
    if geometry is None:
        raise Unavailable("config.toml lacks box_length, d_min or d_max")
    length, diameter = geometry
    return float(run.series["volume"][0] / (length * diameter ** 2))


def run_slide(run, column):
    """Slide average of one column of a single run over 1° windows of its θ."""
    series = run.series
    pieces = split_branches(series["segment"], series["branch"])
    return slide_average(series["theta"], series[column], pieces)


def inertial_number(run, theta_r, theta_a):
    """I_max = γ̇ d sqrt(ρ/P) estimated from the kinetic energy [-].

    γ̇ ≈ v/H with v = sqrt(2 E_k / m̄) the rms grain velocity and H the thickness; P = ρ C g H/2
    the mean gravity pressure. With ek = E_k/(m̄ g d̄) and t = H/d̄ this gives
    I = 2 sqrt(ek / C) t^(−3/2). E_k is the maximum of the slide-averaged E_k on the first
    loading for θ in [θ_r, θ_a − ONSET_MARGIN] (coherent shearing, avalanche onset excluded).
    """
    try:
        t = thickness(run)
    except Unavailable:
        t = 35.0  # the paper's thickness, when the config cannot give ours
    theta = run.series["theta"]
    window = first_loading(run.series) & (theta >= theta_r) & (theta <= theta_a - ONSET_MARGIN)
    if not window.any():
        return math.nan
    ek = np.nanmax(run_slide(run, "ek")[window])
    return 2.0 * math.sqrt(ek / run.series["c_window"][0]) * t ** -1.5


# --- measurements ---------------------------------------------------------------------------

def over_piles(runs, function, source):
    """Measurement of the mean and std over piles of function(run)."""
    stats = describe([function(run) for run in runs])
    if stats.n == 0:
        raise Unavailable(f"no finite value in the {source} runs")
    return Measurement(stats.mean, stats.std, stats.n, source)


def curve_extremum(ctx, protocol, column, mask=None):
    """Maximum of the slide-averaged ensemble mean of a column, spread = std at that sample."""
    curve = ctx.curves.get(protocol)
    if curve is None or column not in curve.slide:
        raise Unavailable(f"no {protocol} runs")
    values = curve.slide[column].copy()
    if mask is not None:
        values[~mask] = np.nan
    if not np.isfinite(values).any():
        raise Unavailable(f"no {column} samples in {protocol}")
    k = int(np.nanargmax(values))
    return Measurement(float(values[k]), float(curve.std[column][k]), len(curve.piles), protocol)


def initial_runs(ctx):
    """One run per pile (every protocol starts from the same deposited pile)."""
    return ctx.runs(*PROTOCOLS)


def initial_value(summary_key, per_run):
    """The deposited pile's figure: from the deposition runs' summaries (the program's own pile
    figures, SPEC §3) when the ensemble has them, else per_run(run) of the first sample of a
    protocol run."""
    def compute(ctx):
        deposits = ctx.ensemble.runs(DEPOSIT)
        if deposits and all(run.summary.get(summary_key) is not None for run in deposits):
            return over_piles(deposits, lambda run: run.summary[summary_key],
                              f"{DEPOSIT} summaries")
        protocol, runs = initial_runs(ctx)
        return over_piles(runs, per_run, f"{protocol}, first sample")
    return compute


def tilt_angle(key):
    def compute(ctx):
        stats = ctx.angles.get(key)
        if stats is None or stats.n == 0:
            raise Unavailable("no tilt runs")
        return Measurement(stats.mean, stats.std, stats.n,
                           f"tilt, range [{stats.min:.2f}, {stats.max:.2f}]°")
    return compute


def critical_density(ctx):
    """ν_c: maximum of the slide-averaged mean ν on the first loading towards θ_a."""
    for protocol in ("tilt", "large_cycle", "cycle18"):
        curve = ctx.curves.get(protocol)
        if curve is not None:
            mask = first_loading({**curve.index})
            return curve_extremum(ctx, protocol, "nu", mask)
    raise Unavailable("no tilt, large_cycle or cycle18 runs")


def stress_slope(column):
    """a per pile from the σ_T/σ_N of `column`; runs written before the column existed have
    none (Unavailable)."""
    def compute(ctx):
        protocol, runs = ctx.runs("cycle18", "cycle10", "tilt")
        if any(column not in run.series for run in runs):
            raise Unavailable(f"no {column} column in the {protocol} series (an older unjam)")
        return over_piles(runs, lambda run: stress_ratio_slope(run.series, column), protocol)
    return compute


def for_cycles(protocol, function):
    def compute(ctx):
        _, runs = ctx.runs(protocol)
        return over_piles(runs, lambda run: function(run.series), protocol)
    return compute


def _mean_where(column, selector):
    def function(series):
        mask = selector(series)
        return float(np.nanmean(series[column][mask])) if mask.any() else math.nan
    return function


def _at_reversal(sign):
    def selector(series):
        theta_g = series["theta_g"]
        rev = np.nanmax(np.abs(theta_g))
        return sign * theta_g >= rev - NEAR_REVERSAL
    return selector


def psi_limit(sign):
    def compute(ctx):
        protocol, runs = ctx.runs("cycle18", "cycle10")
        function = _mean_where("psi", _at_reversal(sign))
        return over_piles(runs, lambda run: function(run.series), protocol)
    return compute


def lambda_small(ctx):
    _, runs = ctx.runs("cycle10")
    return over_piles(runs, lambda run: float(np.nanmean(run.series["lambda"])), "cycle10")


def lambda_large(ctx):
    return curve_extremum(ctx, "cycle18", "lambda")


def z_variation(protocol):
    """(max − min)/mean of the slide-averaged Z over the cycles: the value from the ensemble
    curve, the spread the std over piles of the same statistic of each pile."""
    def relative_range(values):
        return float((np.nanmax(values) - np.nanmin(values)) / np.nanmean(values))

    def compute(ctx):
        curve = ctx.curves.get(protocol)
        if curve is None:
            raise Unavailable(f"no {protocol} runs")
        per_pile = describe([relative_range(run_slide(run, "z"))
                             for run in ctx.ensemble.runs(protocol)])
        return Measurement(relative_range(curve.slide["z"]), per_pile.std, per_pile.n, protocol)
    return compute


def inertial(ctx):
    stats = ctx.angles.get("theta_r")
    theta_r = stats.mean if stats is not None and stats.n else 15.0
    protocol, runs = ctx.runs("tilt", "large_cycle", "cycle18")

    def per_run(run):
        theta_a = run.summary.get("theta_a") or float(np.nanmax(run.series["theta"]))
        return inertial_number(run, theta_r, theta_a)
    return over_piles(runs, per_run, protocol)


@dataclass
class Quantity:
    label: str  # the quantity, with the paper's symbol
    paper: str  # the paper's value as it states it
    compute: object  # Context -> Measurement
    how: str  # how ours is computed
    scale: float = 1.0  # display factor (e.g. 100 for %)
    unit: str = ""  # display unit
    band: tuple = None  # (lo, hi) in display units: our reading of the paper's value

    def unit_text(self):
        return self.unit if self.unit in ("", "°") else f" {self.unit}"


# Our reading of the paper's "≈ x" as a band (display units), quantity by quantity: ±0.01 on a
# solid fraction, ±0.1 on Z, ±2 d on the thickness, ±1.5° on the angles, ±2 points on ν_c, ±0.1
# on a, ±5° on Ψ, ±0.02 on Λ, half to twice the value for the residual ratio, rates, strains and
# I (stated to an order of magnitude); Z's variation below 1 %.
BANDS = {
    "initial solid fraction C": (0.775, 0.795),
    "initial coordination number Z": (3.36, 3.56),
    "pile thickness": (33.0, 37.0),
    "repose angle θ_r": (13.5, 16.5),
    "avalanche angle θ_a": (19.5, 22.5),
    "maximal density of critical contacts ν_c": (6.0, 10.0),
    "a in σ_T/σ_N ≈ a tanθ (first loading)": (0.7, 0.9),
    "a in σ_T/σ_N ≈ a tanθ (first loading), interior window": (0.7, 0.9),
    "Ψ at large inclination θ > 0": (-50.0, -40.0),
    "Ψ at large inclination θ < 0": (40.0, 50.0),
    "fabric anisotropy Λ, small cycles": (0.03, 0.07),
    "fabric anisotropy Λ, maximum in large cycles": (0.08, 0.14),
    "maximal inertial number I_max": (5e-6, 2e-5),
}


def _cycle_rows():
    rows = []
    for protocol, rev in CYCLE_PROTOCOLS.items():
        tag = f"θ_rev = {rev:g}°"
        paper_rate = {10.0: "−2e-5 1/s", 18.0: "−7e-5 1/s"}[rev]
        rows += [
            Quantity(f"residual stress ratio (σ_T/σ_N)_res / typical, {tag}", "≈ 5 %",
                     for_cycles(protocol, residual_stress_ratio),
                     "per pile, after the first loading, |θ| < 1°: half the difference of "
                     "σ_T/σ_N − a tanθ between decreasing and increasing θ, over max|σ_T/σ_N|",
                     100, "%"),
            Quantity(f"densification −ε_V after the cycles, {tag}", "≈ 1e-3",
                     for_cycles(protocol, lambda s: -s["eps_v"][-1]),
                     "per pile, −ε_V at the last sample"),
            Quantity(f"solid fraction C after the cycles, {tag}", "≈ 0.79",
                     for_cycles(protocol, lambda s: s["c_window"][-1]),
                     "per pile, C of the interior window at the last sample"),
            Quantity(f"compaction rate dε_V/dt, {tag}", paper_rate,
                     for_cycles(protocol, compaction_rate),
                     "per pile, least-squares slope of ε_V against t over the whole run",
                     1, "1/s"),
            Quantity(f"variation of Z, {tag}", "< 1 %", z_variation(protocol),
                     "(max − min)/mean of the slide-averaged ensemble Z over the run; spread: "
                     "std over piles of the same statistic per pile", 100, "%"),
        ]
    return rows


QUANTITIES = [
    Quantity("initial solid fraction C", "≈ 0.785",
             initial_value("solid_fraction", lambda run: run.series["c_window"][0]),
             "per pile, the deposition summary's solid fraction of the pile, else C of the "
             "interior window at the first sample of a protocol run"),
    Quantity("initial coordination number Z", "≈ 3.46",
             initial_value("coordination", lambda run: run.series["z"][0]),
             "per pile, the deposition summary's Z, else Z at the first sample"),
    Quantity("pile thickness", "≈ 35 d", initial_value("thickness", thickness),
             "per pile, the deposition summary's thickness, else V0 / (L d̄²) from the pile "
             "area and config.toml", 1, "d̄"),
    Quantity("repose angle θ_r", "≈ 15°", tilt_angle("theta_r"),
             "tilt summaries: mean ± std over piles", 1, "°"),
    Quantity("avalanche angle θ_a", "≈ 21°", tilt_angle("theta_a"),
             "tilt summaries: mean ± std over piles", 1, "°"),
    Quantity("maximal density of critical contacts ν_c", "≈ 8 %", critical_density,
             "maximum of the slide-averaged ensemble ν on the first loading (tilt); spread: "
             "std over piles at that sample", 100, "%"),
    Quantity("a in σ_T/σ_N ≈ a tanθ (first loading)", "0.8", stress_slope("stress_ratio"),
             "per pile, least squares of σ_T/σ_N = a tanθ through 0 on the first loading"),
    Quantity("a in σ_T/σ_N ≈ a tanθ (first loading), interior window", "0.8",
             stress_slope("stress_ratio_win"),
             "the same fit of the window stress: the grains at least measure.window_margin d̄ "
             "from the side walls, the floor and the surface profile (stress_ratio_win)"),
    Quantity("Ψ at large inclination θ > 0", "→ −45°", psi_limit(+1),
             "per pile, mean Ψ for θ_g ≥ θ_rev − 1°", 1, "°"),
    Quantity("Ψ at large inclination θ < 0", "→ +45°", psi_limit(-1),
             "per pile, mean Ψ for θ_g ≤ −θ_rev + 1°", 1, "°"),
    Quantity("fabric anisotropy Λ, small cycles", "≈ 0.05", lambda_small,
             "per pile, mean Λ over the θ_rev = 10° run"),
    Quantity("fabric anisotropy Λ, maximum in large cycles", "up to 0.12", lambda_large,
             "maximum of the slide-averaged ensemble Λ, θ_rev = 18°; spread: std over piles "
             "at that sample"),
] + _cycle_rows() + [
    Quantity("maximal inertial number I_max", "≈ 1e-5", inertial,
             "per pile, I = 2 sqrt(E_k/(m̄ g d̄) / C) (H/d̄)^(−3/2): γ̇ ≈ v_rms/H, "
             "P = ρ C g H/2, max slide-averaged E_k on the first loading for θ in "
             "[θ_r, θ_a − 1°]"),
]


def _cycle_bands():
    bands = {}
    for rev in CYCLE_PROTOCOLS.values():
        tag = f"θ_rev = {rev:g}°"
        rate = {10.0: -2e-5, 18.0: -7e-5}[rev]
        bands[f"residual stress ratio (σ_T/σ_N)_res / typical, {tag}"] = (2.5, 10.0)
        bands[f"densification −ε_V after the cycles, {tag}"] = (5e-4, 2e-3)
        bands[f"solid fraction C after the cycles, {tag}"] = (0.78, 0.80)
        bands[f"compaction rate dε_V/dt, {tag}"] = (2 * rate, 0.5 * rate)
        bands[f"variation of Z, {tag}"] = (0.0, 1.0)
    return bands


BANDS.update(_cycle_bands())
for _q in QUANTITIES:
    _q.band = BANDS.get(_q.label)


@dataclass
class Row:
    quantity: Quantity
    measurement: Measurement = None
    reason: str = ""  # why there is no measurement


def evaluate(ctx):
    """[Row] of every Quantity for the ensemble."""
    rows = []
    for quantity in QUANTITIES:
        try:
            rows.append(Row(quantity, quantity.compute(ctx)))
        except Unavailable as why:
            rows.append(Row(quantity, reason=str(why)))
    return rows


def _significant(x, digits):
    return f"{x:.{digits}g}"


def format_ours(row):
    """'value ± spread unit', or 'n/a (reason)'."""
    if row.measurement is None:
        return f"n/a ({row.reason})"
    q, m = row.quantity, row.measurement
    value = _significant(m.value * q.scale, 4)
    unit = q.unit if q.unit in ("", "°") else f" {q.unit}"
    if not math.isfinite(m.spread):
        return f"{value}{unit} (1 pile, no spread)" if m.n == 1 else f"{value}{unit}"
    return f"{value} ± {_significant(m.spread * q.scale, 2)}{unit}"
