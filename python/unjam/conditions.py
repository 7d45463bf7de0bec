"""What an ensemble ran, and why a number of ours may lie outside the paper's.

`read_conditions(directory)` gathers the conditions of an ensemble from its files: the program
revision (provenance.json), N, L, μ, the tilt rate, h and the solver tolerance (config.toml of
its runs), the number of piles (ensemble.json) and the wall and CPU time (timing.csv). `flag_rows`
compares each row of the report with the paper's band and, for a row outside it, names the
conditions that differ from the paper's and are known to move that quantity, then what issue 9's
studies measured about that difference at the paper's own conditions (MEASURED).

The paper (Deboeuf et al., PRE 72, 051305, 2005) states most numbers as "≈ x" with no spread;
the band of each quantity (paper.Quantity.band) is our reading of it, written beside it.
"""

import csv
import json
import math
import os
import tomllib
from dataclasses import dataclass, field

from .io import complete_piles

# The paper's conditions (SPEC §2–§5, presets/paper.toml).
PAPER = {"disks": 4000, "box_length": 120.0, "mu": 0.5, "rate": 0.001, "h": 2e-4,
         "tol": 1.666e-4, "piles": 50}


class NotAnEnsemble(Exception):
    """The directory is not an ensemble (no ensemble.json)."""


@dataclass
class Conditions:
    directory: str
    revision: str = "unknown"  # git revision of the program that made the runs
    version: str = "unknown"
    base: str = "unknown"  # the ensemble's base preset or file
    disks: int = None  # N
    box_length: float = None  # L [d̄]
    mu: float = None  # μ grain–grain [-]
    rate: float = None  # tilt rate [°/step]
    h: float = None  # time step [s]
    tol: float = None  # solver tolerance [-]
    piles: int = 0  # deposited piles counted (all listed, or the complete ones)
    listed_piles: int = 0  # deposited piles listed in ensemble.json
    runs: int = 0  # runs listed
    complete: int = 0  # runs complete
    wall_seconds: float = 0.0  # summed over the runs' timing.csv [s]
    cpu_seconds: float = 0.0  # the same for CPU time; 0 from a program before cpu_seconds [s]
    protocols: list = field(default_factory=list)

    def lines(self):
        """The conditions as 'name  value (paper: x)' lines."""
        def vs(value, key, fmt="{}"):
            if value is None:
                return "unknown"
            text = fmt.format(value)
            return text if value == PAPER[key] else f"{text} (paper: {fmt.format(PAPER[key])})"
        return [
            f"ensemble     {self.directory}",
            f"revision     {self.revision} (unjam {self.version})",
            f"base         {self.base}",
            f"protocols    {' '.join(self.protocols)}",
            f"N            {vs(self.disks, 'disks')} disks",
            f"L            {vs(self.box_length, 'box_length', '{:g}')} mean diameters",
            f"μ            {vs(self.mu, 'mu', '{:g}')}",
            f"rate         {vs(self.rate, 'rate', '{:g}')} °/step",
            f"h            {vs(self.h, 'h', '{:g}')} s",
            f"tol          {vs(self.tol, 'tol', '{:g}')}",
            f"piles        {vs(self.piles, 'piles')}"
            + (f", the complete ones of {self.listed_piles} listed"
               if self.piles < self.listed_piles else ""),
            f"runs         {self.complete} of {self.runs} complete",
            f"wall time    {_duration(self.wall_seconds)} summed over the runs",
            f"CPU time     {_duration(self.cpu_seconds)} summed over the runs"
            + ("" if self.cpu_seconds else " (not recorded by this program)"),
        ]


def _duration(s):
    return f"{s / 3600:.2f} h" if s >= 3600 else f"{s / 60:.1f} min" if s >= 60 else f"{s:.1f} s"


def _toml(path):
    try:
        with open(path, "rb") as handle:
            return tomllib.load(handle)
    except (OSError, tomllib.TOMLDecodeError):
        return {}


def _json(path):
    try:
        with open(path) as handle:
            return json.load(handle)
    except (OSError, ValueError):
        return {}


def _timing_seconds(path):
    """(wall, CPU) seconds of a run from its timing.csv, 0 for what it lacks. Each process that
    ran it (a start, then every resumption) counts its times from 0, so the last row before each
    drop of wall_seconds closes one process's share; the shares are summed."""
    try:
        with open(path, newline="") as handle:
            rows = list(csv.reader(handle))
    except OSError:
        return 0.0, 0.0
    header = rows[0] if rows else []
    columns = [header.index(n) if n in header else None for n in ("wall_seconds", "cpu_seconds")]
    if columns[0] is None:
        return 0.0, 0.0
    totals, last = [0.0, 0.0], [0.0, 0.0]
    for row in rows[1:]:
        try:
            now = [float(row[k]) if k is not None else 0.0 for k in columns]
        except (ValueError, IndexError):
            continue  # a row cut short by a kill
        if now[0] < last[0]:
            totals = [t + x for t, x in zip(totals, last)]
        last = now
    return totals[0] + last[0], totals[1] + last[1]


def read_conditions(directory, only_complete_piles=False):
    """Conditions of the ensemble in `directory`, of its complete piles alone with
    only_complete_piles (io.complete_piles); raises NotAnEnsemble without ensemble.json."""
    listing = os.path.join(directory, "ensemble.json")
    if not os.path.isfile(listing):
        raise NotAnEnsemble(f"{directory} is not an ensemble directory (no ensemble.json); "
                            "make one with `unjam ensemble FILE` or `unjam reproduce`")
    entries = _json(listing).get("runs", [])
    listed_piles = len({e.get("pile") for e in entries})
    if only_complete_piles:
        keep = complete_piles(directory)
        entries = [e for e in entries if e.get("pile") in keep]
    spec = _toml(os.path.join(directory, "ensemble.toml"))
    c = Conditions(directory=os.path.abspath(directory), base=str(spec.get("base", "unknown")))
    c.runs = len(entries)
    c.piles = len({e.get("pile") for e in entries})
    c.listed_piles = listed_piles
    c.protocols = list(spec.get("protocols", sorted({e.get("protocol", "") for e in entries
                                                      if e.get("protocol") != "deposit"})))
    for e in entries:
        run = os.path.join(directory, e.get("dir", ""))
        if _json(os.path.join(run, "summary.json")).get("status") == "complete":
            c.complete += 1
        wall, cpu = _timing_seconds(os.path.join(run, "timing.csv"))
        c.wall_seconds += wall
        c.cpu_seconds += cpu
        if c.revision == "unknown":
            provenance = _json(os.path.join(run, "provenance.json"))
            c.revision = provenance.get("git_revision", "unknown")
            c.version = provenance.get("version", "unknown")
        if e.get("protocol") != "deposit" and c.rate is None:
            config = _toml(os.path.join(run, "config.toml"))
            pile, contact = config.get("pile", {}), config.get("contact", {})
            c.disks, c.box_length = pile.get("disks"), pile.get("box_length")
            c.mu = contact.get("mu_grain")
            c.rate = config.get("protocol", {}).get("rate")
            c.h = config.get("time", {}).get("h")
            c.tol = config.get("solver", {}).get("tol")
    return c


# Conditions known to move a quantity: (test on the conditions, words of the quantities it
# moves, the reason as a function of the conditions).
def _ratio(value, paper):
    return value / paper if value else math.nan


def _rate_reason(c):
    return (f"tilt rate {c.rate:g}°/step, {_ratio(c.rate, PAPER['rate']):g}× the paper's "
            f"{PAPER['rate']:g}: the pile has that much less time to relax per degree, "
            "so more contacts sit at the Coulomb limit, the avalanche comes later and "
            "compaction per second is faster")


KNOWN_EFFECTS = [
    (lambda c: c.rate is not None and c.rate > PAPER["rate"],
     ("ν_c", "θ_a", "θ_r", "I_max", "compaction rate", "densification", "Λ", "residual"),
     _rate_reason),
    (lambda c: c.disks is not None and c.disks < PAPER["disks"],
     ("thickness", "θ_a", "θ_r", "coordination number Z", "variation of Z", "solid fraction",
      "ν_c"),
     lambda c: f"N = {c.disks} disks in L = {c.box_length:g} d (paper: 4000 in 120 d): a "
               "thinner pile, with more of it near the walls and the floor"),
    (lambda c: c.mu is not None and c.mu != PAPER["mu"],
     ("θ_a", "θ_r", "ν_c", "Z", "solid fraction", "C", "a in", "Λ"),
     lambda c: f"μ = {c.mu:g} (paper: 0.5): friction sets the angles, the packing and the "
               "fraction of sliding contacts"),
]


def known_reasons(label, conditions):
    """The reasons, from KNOWN_EFFECTS, that the conditions may move the quantity `label`."""
    reasons = []
    for applies, words, reason in KNOWN_EFFECTS:
        if applies(conditions) and any(w in label for w in words):
            reasons.append(reason(conditions))
    return reasons


# Differences measured at the paper's own conditions by issue 9's studies, whatever the
# conditions of the ensemble: (words of the quantities, what the measurement found). The
# numbers are those of the studies named, at 4000 disks and 0.001°/step.
MEASURED = [
    (("initial solid fraction C", "initial coordination number Z"),
     "measured (docs/deposition.md): the preparation; neither the fall friction nor the "
     "column's solid fraction reaches the paper's C and Z together (at 4000 disks a fall at "
     "μ = 0.2 gives Z = 3.50 but C = 0.820), and counting every pair closer than 1e-3 d̄ gives "
     "Z = 3.39 in our default piles: the paper does not say how it counts Z"),
    (("a in σ_T/σ_N",),
     "measured (docs/results/window): the boundary layers; in an interior window a rises with "
     "the margin, 0.55 for the whole pile, 0.64 at 5 d̄, 0.72 ± 0.04 at 12–15 d̄, and the side "
     "walls carry half of the downhill load at 10°; the rest of the gap to 0.8 is not explained"),
    (("solid fraction C after the cycles",),
     "measured (docs/deposition.md, docs/results/paper/cycle18_compaction.py): C here is the "
     "interior window's, which starts at 0.806 in our piles (the paper's pile: 0.785) and rises "
     "over the cycles by about the densification −ε_V of the same run (at θ_rev = 18°: by "
     "−ε_V + 0.001 ± 0.001 relative)"),
    (("compaction rate dε_V/dt, θ_rev = 10°",),
     "measured (docs/results/rates): ours is the least-squares slope of ε_V(t) over the whole "
     "run (18 s), and −ε_V per cycle does not depend on the tilt rate; ours at θ_rev = 18° is "
     "3.4 times ours at 10°, as the paper's 7e-5 is 3.5 times its 2e-5 1/s, and both of ours "
     "are about 6 times the paper's (50 piles, docs/results/paper/cycle18_compaction.py): one "
     "factor common to both amplitudes, which the preparation moves more than that "
     "(docs/results/compaction: on 8 piles, 0.4 times the paper's rate when deposited at fall "
     "friction 0.2, with the paper's Z, and 19 times at 1.0, near its C)"),
    (("compaction rate dε_V/dt, θ_rev = 18°",),
     "measured (docs/results/rates): ours is the least-squares slope of ε_V(t) over the whole "
     "run (32 s), and −ε_V per cycle does not depend on the tilt rate; ours is 3.4 times ours "
     "at θ_rev = 10°, as the paper's 7e-5 is 3.5 times its 2e-5 1/s, and both of ours are about "
     "6 times the paper's (50 piles, docs/results/paper/cycle18_compaction.py): one factor "
     "common to both amplitudes, which the preparation moves more than that "
     "(docs/results/compaction: at θ_rev = 10° on 8 piles, 0.4 to 19 times the paper's rate)"),
    (("densification −ε_V after the cycles, θ_rev = 18°", "variation of Z, θ_rev = 18°"),
     "measured (docs/results/paper/cycle18_compaction.py, 50 piles): the bulk compacts (the "
     "interior window's C rises by −ε_V + 0.001), all of it while |θ| ≤ 15° between the "
     "reversals (the passes beyond 15° dilate by +0.0014); against the paper's own rates "
     "(7e-5 and 2e-5 1/s over our runs' 32 and 18 s: −ε_V 2.3e-3 at 18°, 3.6e-4 at 10°, where "
     "its text says 1e-3 for both) ours is about 6 times the paper's at both amplitudes, and "
     "our compaction rate at 18° is 3.4 times that at 10° (the paper's 3.5); per pile −ε_V "
     "goes only loosely with the largest E_k of the rearrangements near ±18° (r = 0.31) and "
     "with the range of Z (r = 0.37); the common factor of about 6 is within what the "
     "preparation alone moves (docs/results/compaction: at θ_rev = 10°, −ε_V 0.0002 to 0.0069 "
     "over 0.022 of initial C)"),
    (("maximal inertial number I_max",),
     "measured (docs/results/inertial): not the definition; on the first loading of 3 piles "
     "with a snapshot every 100 steps, the paper's coherent shear rate (the grains' "
     "displacements averaged in 2 d̄ bands) gives I ≈ 1e-3 at the median between neighbouring "
     "bands and 5e-5 to 2.3e-4 from the bottom to the top, and the mean shear from θ_r to "
     "θ_a − 1° (a strain of 0.04 to 0.2) I = 2.6e-4 to 3.5e-4, near the report's estimate: our "
     "piles creep before the avalanche about 30 times faster than the paper's 1e-5 implies (a "
     "strain of 0.003 over the same range), which only their quiet intervals reach"),
]


def measured_reasons(label):
    """The findings of MEASURED about the quantity `label`."""
    return [finding for words, finding in MEASURED if any(w in label for w in words)]


def outside_band(value, spread, band):
    """True when value ± spread (display units) does not meet the band [lo, hi]."""
    if band is None or value is None or not math.isfinite(value):
        return False
    s = spread if spread is not None and math.isfinite(spread) else 0.0
    lo, hi = band
    return value + s < lo or value - s > hi


def flag_rows(rows, conditions):
    """{label: note} for each paper.Row outside the paper's band: the band and the reasons."""
    notes = {}
    for row in rows:
        q, m = row.quantity, row.measurement
        if m is None or q.band is None:
            continue
        if not outside_band(m.value * q.scale, m.spread * q.scale, q.band):
            continue
        reasons = known_reasons(q.label, conditions) + measured_reasons(q.label)
        lo, hi = q.band
        why = "; ".join(reasons) if reasons else "no known reason in these conditions"
        notes[q.label] = f"outside the paper's band [{lo:g}, {hi:g}]{q.unit_text()}: {why}"
    return notes
