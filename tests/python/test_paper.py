"""The per-pile estimators behind the table of the paper's numbers, against known answers."""

import math
import unittest

import numpy as np

import synthetic
from unjam import paper
from unjam.io import Run


def cycle_series(theta_rev=18.0, a=0.8, residual=0.0, noise=0.0, seed=1):
    """A cycle 0 → θ_rev → −θ_rev → θ_rev with σ_T/σ_N = a tanθ − sign(dθ/dt)·res after the
    first loading, plus Gaussian noise."""
    theta_g, segment, branch, cycle = synthetic._path([theta_rev, -theta_rev, theta_rev])
    direction = paper.rotation_direction(theta_g)
    ratio = a * np.tan(np.deg2rad(theta_g)) - residual * direction * (segment > 0)
    ratio += noise * np.random.default_rng(seed).standard_normal(theta_g.size)
    return {"theta_g": theta_g, "theta": theta_g.copy(), "segment": segment, "branch": branch,
            "cycle": cycle, "stress_ratio": ratio}


class StressRatioSlope(unittest.TestCase):
    def test_exact(self):
        self.assertAlmostEqual(paper.stress_ratio_slope(cycle_series(a=0.8)), 0.8, places=12)

    def test_recovers_a_with_noise(self):
        noise = 0.02
        series = cycle_series(a=0.73, noise=noise, residual=0.01)
        # the estimator's std is noise / sqrt(Σ tan²θ) over the first loading; allow 4 of it
        mask = paper.first_loading(series)
        sigma = noise / math.sqrt(np.sum(np.tan(np.deg2rad(series["theta"][mask])) ** 2))
        self.assertLess(abs(paper.stress_ratio_slope(series) - 0.73), 4 * sigma)

    def test_first_loading_only(self):
        # the residual after the first loading must not bias a: same a with and without it
        self.assertAlmostEqual(paper.stress_ratio_slope(cycle_series(residual=0.05)), 0.8,
                               places=12)


class WindowStressSlope(unittest.TestCase):
    def test_fits_the_column_it_is_given(self):
        # whole pile a = 0.8, window a = 0.6 on the same θ: each fit reads its own column
        series = cycle_series(a=0.8)
        series["stress_ratio_win"] = 0.6 * np.tan(np.deg2rad(series["theta"]))
        self.assertAlmostEqual(paper.stress_ratio_slope(series, "stress_ratio_win"), 0.6,
                               places=12)
        self.assertAlmostEqual(paper.stress_ratio_slope(series), 0.8, places=12)

    def test_empty_window_gives_nan(self):
        # a margin too large for the pile: every window sample is NaN, so is a
        series = cycle_series()
        series["stress_ratio_win"] = np.full(series["theta"].size, np.nan)
        self.assertTrue(math.isnan(paper.stress_ratio_slope(series, "stress_ratio_win")))

    def test_runs_without_the_column_are_unavailable(self):
        run = Run(dir="", series=cycle_series(), summary={}, config_text="", config={})
        ctx = paper.Context(ensemble=_OneProtocol("tilt", [run]), curves={}, angles={})
        with self.assertRaises(paper.Unavailable):
            paper.stress_slope("stress_ratio_win")(ctx)
        self.assertAlmostEqual(paper.stress_slope("stress_ratio")(ctx).value, 0.8, places=12)


class _OneProtocol:
    """The part of io.Ensemble that Context.runs reads."""

    def __init__(self, protocol, runs):
        self._protocol, self._runs = protocol, runs

    def runs(self, protocol):
        return self._runs if protocol == self._protocol else []


class Residual(unittest.TestCase):
    def test_known_residual(self):
        # σ_T/σ_N = a tanθ ∓ res: the estimator gives res / max|σ_T/σ_N|. The maximum is
        # a tan(θ_rev − 0.1°) + res, one sample (0.1°) after a reversal: at the reversal
        # itself dθ/dt = 0 and the residual term vanishes.
        res, a, rev = 0.013, 0.8, 18.0
        series = cycle_series(theta_rev=rev, a=a, residual=res)
        expected = res / (a * math.tan(math.radians(rev - 0.1)) + res)
        # tolerance: θ_g of the path is a sum of 0.1° steps, exact to ~1e-13
        self.assertAlmostEqual(paper.residual_stress_ratio(series), expected, places=9)


def tilt_with_rearrangement():
    """A tilt 0 → 18° (loading), a hold at 18° (a rearrangement), 18° → 22° (loading), then the
    hold at θ_a = 22° (avalanche and rest), all in segment 0 as the program writes it."""
    theta = np.concatenate([[0.0], np.linspace(0.1, 18, 180), np.full(50, 18.0),
                            np.linspace(18.1, 22, 40), np.full(60, 22.0)])
    branch = np.concatenate([[0], np.ones(180), np.zeros(50), np.ones(40), np.zeros(60)])
    return {"theta_g": theta, "theta": theta.copy(), "segment": np.zeros(theta.size),
            "branch": branch}


class FirstLoading(unittest.TestCase):
    def test_a_tilt_goes_on_through_its_rearrangement_holds(self):
        series = tilt_with_rearrangement()
        mask = paper.first_loading(series)
        # from the first loading sample (index 1) to the last one before the avalanche's hold
        self.assertEqual(np.flatnonzero(mask).tolist(), list(range(1, 271)))
        self.assertEqual(series["theta"][mask].max(), 22.0)

    def test_a_cycle_stops_at_its_first_reversal(self):
        series = cycle_series()
        mask = paper.first_loading(series)
        self.assertEqual(series["theta"][mask].max(), 18.0)
        self.assertTrue(np.all(series["segment"][mask] == 0))


class CompactionRate(unittest.TestCase):
    def test_linear(self):
        time = np.linspace(0, 30, 301)
        self.assertAlmostEqual(paper.compaction_rate({"time": time, "eps_v": -7e-5 * time}),
                               -7e-5, places=15)


class InertialNumber(unittest.TestCase):
    def test_closed_form(self):
        # constant E_k: I = 2 sqrt(ek / C) t^(−3/2) with t = V0 / (L d̄²) = 35
        n = 221
        theta = np.linspace(0, 22, n)
        d = 0.5 * (synthetic.D_MIN + synthetic.D_MAX)
        series = {"theta_g": theta, "theta": theta, "segment": np.zeros(n),
                  "branch": np.ones(n), "ek": np.full(n, 1e-6), "c_window": np.full(n, 0.8),
                  "volume": np.full(n, synthetic.LENGTH * 35.0 * d * d)}
        config = {"deposition": {"box_length": synthetic.LENGTH, "d_min": synthetic.D_MIN,
                                 "d_max": synthetic.D_MAX}}
        run = Run(dir="", series=series, summary={}, config_text="", config=config)
        expected = 2 * math.sqrt(1e-6 / 0.8) * 35.0 ** -1.5
        self.assertAlmostEqual(paper.inertial_number(run, 15.0, 21.0) / expected, 1.0,
                               places=9)


if __name__ == "__main__":
    unittest.main()
