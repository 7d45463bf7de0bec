"""Ensemble aggregation (SPEC §6) against closed forms."""

import os
import tempfile
import unittest

import h5py
import numpy as np

import synthetic
from unjam import aggregate, io
from unjam.aggregate import Piece


def make_run(pile, theta_g, **columns):
    """An in-memory Run with index columns of a single rotation and the given columns."""
    n = len(theta_g)
    series = {"step": np.arange(n) * 10.0, "time": np.arange(n) * 2e-3,
              "theta_g": np.asarray(theta_g, dtype=float), "segment": np.zeros(n),
              "branch": np.ones(n), "cycle": np.zeros(n)}
    series.update({k: np.asarray(v, dtype=float) for k, v in columns.items()})
    return io.Run(dir="", series=series, summary={"pile": pile, "protocol": "test"},
                  config_text="")


def aligned_length(runs):
    return len(aggregate.align(runs)[0])


class Alignment(unittest.TestCase):
    def test_shortest_run(self):
        theta = np.linspace(0, 10, 101)
        runs = [make_run(0, theta), make_run(1, theta[:60]), make_run(2, theta[:80])]
        self.assertEqual(aligned_length(runs), 60)

    def test_cut_where_theta_g_differs(self):
        # Two tilts that rotate together until sample 40, where one stops (avalanche).
        a = np.linspace(0, 10, 101)
        b = a.copy()
        b[40:] = b[39]
        self.assertEqual(aligned_length([make_run(0, a), make_run(1, b)]), 40)

    def test_a_rearrangement_delays_only_its_pile(self):
        # Pile 1 rotates with pile 0 (0.1° per sample) to 4.0°, holds at 4.03° for 7 samples
        # (branch 0, a rearrangement), then resumes from 4.03° on a grid offset by 0.05° and
        # ends at 10° as pile 0 does. Its hold samples carry the value −1, which must not
        # reach the aligned series.
        theta = np.round(np.arange(101) * 0.1, 12)
        resumed = np.append(4.03 + 0.1 * np.arange(1, 61) - 0.05, 10.0)
        held = np.concatenate([theta[:41], np.full(7, 4.03), resumed])
        branch = np.concatenate([np.ones(41), np.zeros(7), np.ones(61)])
        values = np.where(branch == 0, -1.0, held)
        runs = [make_run(0, theta, nu=theta), make_run(1, held, branch=branch, nu=values)]
        aligned = aggregate.align(runs)
        self.assertEqual(len(aligned[0]), 101)  # both rotate to 10°: nothing is cut
        np.testing.assert_array_equal(aligned[0].series["theta_g"], theta)
        delay = aligned[1].series["theta_g"] - theta
        # nearest sample: within half a sample spacing (0.05°) of the reference θ_g
        self.assertLessEqual(np.max(np.abs(delay)), 0.05 + 1e-9)
        self.assertTrue(np.all(aligned[1].series["nu"] >= 0.0), "a hold sample was kept")
        np.testing.assert_array_equal(aligned[1].series["theta_g"][:41], theta[:41])
        # the reference is the pile without a hold, whichever comes first
        swapped = aggregate.align(runs[::-1])
        np.testing.assert_array_equal(swapped[1].series["theta_g"], theta)

    def test_a_hold_of_the_protocol_is_kept(self):
        # rotate (segment 0) then hold (segment 1, a relaxation): all samples are aligned
        n = 30
        theta = np.concatenate([np.arange(11) * 0.5, np.full(n, 5.0)])
        segment = np.concatenate([np.zeros(11), np.ones(n)])
        branch = np.concatenate([np.ones(11), np.zeros(n)])
        runs = [make_run(k, theta, segment=segment, branch=branch) for k in range(2)]
        self.assertEqual(aligned_length(runs), 11 + n)
        self.assertEqual(aggregate.rotation_samples(runs[0].series).tolist(),
                         list(range(11 + n)))


class MeanStd(unittest.TestCase):
    def test_known_mean_and_std(self):
        # Pile k = f + c·(k − 1.5): mean f exactly, std c·std(0..3, ddof=1) = c·sqrt(5/3).
        theta = np.linspace(0, 18, 181)
        f = np.sin(np.deg2rad(theta))
        runs = [make_run(k, theta, nu=f + 0.01 * (k - 1.5), theta=theta) for k in range(4)]
        curve = aggregate.aggregate_protocol("test", runs)
        # tolerance: rounding of a sum of 4 doubles of order 1
        np.testing.assert_allclose(curve.mean["nu"], f, atol=1e-14)
        np.testing.assert_allclose(curve.std["nu"], 0.01 * np.sqrt(5 / 3), rtol=1e-12)

    def test_nan_is_skipped(self):
        values = np.array([[1.0, np.nan], [3.0, 5.0], [np.nan, np.nan]])
        mean, std = aggregate.mean_std(values)
        np.testing.assert_allclose(mean, [2.0, 5.0])
        # std of (1, 3) with ddof 1 is sqrt(2); one value has no std
        np.testing.assert_allclose(std[0], np.sqrt(2.0))
        self.assertTrue(np.isnan(std[1]))

    def test_axial_mean_across_the_wrap(self):
        # +89° and −89° are 2° apart as directions: mean 90°, deviations ±1°, std sqrt(2).
        mean, std = aggregate.mean_std(np.array([[89.0], [-89.0]]), axial=True)
        self.assertAlmostEqual(float(mean[0]), 90.0, places=10)
        self.assertAlmostEqual(float(std[0]), np.sqrt(2.0), places=10)

    def test_axial_mean_equals_plain_mean_without_wrap(self):
        values = np.array([[-40.0, 10.0], [-44.0, 17.0], [-47.0, 12.0]])
        np.testing.assert_allclose(aggregate.mean_std(values, axial=True)[0],
                                   values.mean(axis=0), atol=1e-12)
        np.testing.assert_allclose(aggregate.mean_std(values, axial=True)[1],
                                   values.std(axis=0, ddof=1), atol=1e-12)


class BranchSplit(unittest.TestCase):
    def test_cycle_pieces(self):
        # 0 → 18 → −18 → 18 at 0.1° per sample: reversals at samples 180 and 540 (new
        # segments), zero crossings at 360 and 720 (branch flips).
        theta_g, segment, branch, _ = synthetic._path([18.0, -18.0, 18.0])
        pieces = aggregate.split_branches(segment, branch)
        bounds = [(p.start, p.stop, p.branch) for p in pieces]
        self.assertEqual(bounds, [(0, 1, 0), (1, 181, 1), (181, 361, -1), (361, 541, 1),
                                  (541, 721, -1), (721, 901, 1)])
        for p in pieces[1:]:
            steps = np.diff(theta_g[p.start:p.stop])
            self.assertTrue(np.all(steps > 0) or np.all(steps < 0), "piece not monotonic")


class SlideAverage(unittest.TestCase):
    H = 0.125  # sample spacing [°], exact in binary so window edges are exact

    def test_window_mean_closed_forms(self):
        # Window |x_j − x_i| ≤ 0.5 holds 9 samples x_i + kH, k = −4..4, in the interior.
        x = np.arange(0, 161) * self.H
        inner = slice(4, -4)
        np.testing.assert_allclose(aggregate.window_mean(x, 2 * x + 1)[inner],
                                   (2 * x + 1)[inner], atol=1e-12)
        # mean of (x + kH)² = x² + H² Σk²/9 = x² + H²·60/9
        np.testing.assert_allclose(aggregate.window_mean(x, x ** 2)[inner],
                                   (x ** 2 + self.H ** 2 * 60 / 9)[inner], rtol=1e-12)
        # at the first sample the window is k = 0..4: mean of 2kH + 1 = 1 + 4H
        self.assertAlmostEqual(aggregate.window_mean(x, 2 * x + 1)[0], 1 + 4 * self.H)

    def test_branches_are_not_mixed(self):
        # Loading and unloading over the same θ with values +1 and −1: a window that mixed
        # them would give values in between.
        up = np.arange(0, 81) * self.H
        theta = np.concatenate([up, up[::-1]])
        values = np.concatenate([np.ones(81), -np.ones(81)])
        pieces = [Piece(0, 81, 0, 1), Piece(81, 162, 1, -1)]
        smoothed = aggregate.slide_average(theta, values, pieces)
        np.testing.assert_array_equal(smoothed, values)

    def test_hold_is_left_as_is(self):
        theta = np.full(10, 5.0)
        values = np.arange(10.0)
        smoothed = aggregate.slide_average(theta, values, [Piece(0, 10, 0, 0)])
        np.testing.assert_array_equal(smoothed, values)

    def test_axial_slide_across_the_wrap(self):
        # A direction going 88, 89, 90, −89, −88 (continuous mod 180°) averages to 90° at the
        # middle, not to the plain mean 30°.
        theta = np.arange(5) * 0.25
        values = np.array([88.0, 89.0, 90.0, -89.0, -88.0])
        smoothed = aggregate.slide_average(theta, values, [Piece(0, 5, 0, 1)], axial=True)
        self.assertAlmostEqual(float(smoothed[2]), 90.0, places=9)


class AngleStatistics(unittest.TestCase):
    def test_stats(self):
        theta_a = [20.5, 21.0, 22.5, None]
        theta_r = [14.0, 15.5, 15.0, 16.0]
        runs = [io.Run(dir="", series={}, summary={"theta_a": a, "theta_r": r}, config_text="")
                for a, r in zip(theta_a, theta_r)]
        stats = aggregate.angle_statistics(runs)
        self.assertEqual(stats["theta_a"].n, 3)  # the None is not a value
        self.assertAlmostEqual(stats["theta_a"].mean, 64.0 / 3)
        self.assertAlmostEqual(stats["theta_a"].std, np.std([20.5, 21.0, 22.5], ddof=1))
        self.assertEqual((stats["theta_r"].min, stats["theta_r"].max), (14.0, 16.0))


class SyntheticEnsemble(unittest.TestCase):
    """The whole chain on files: write, load, aggregate, write the aggregates, read back."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.piles = 4
        synthetic.make_ensemble(cls.tmp.name, cls.piles, protocols=("tilt", "cycle18"))
        cls.ensemble = io.load_ensemble(cls.tmp.name)
        cls.curves, cls.angles = aggregate.aggregate_ensemble(cls.ensemble)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_known_mean_and_std(self):
        curve = self.curves["cycle18"]
        runs = self.ensemble.runs("cycle18")
        o = synthetic.offsets(self.piles)
        for column in ("nu", "z", "stress_ratio", "psi", "lambda", "eps_v"):
            # f = pile 0's value minus its offset; series are written with 12 digits
            f = runs[0].series[column] - synthetic.SCALE[column] * o[0]
            np.testing.assert_allclose(curve.mean[column], f, atol=1e-10, err_msg=column)
            np.testing.assert_allclose(curve.std[column],
                                       synthetic.SCALE[column] * np.std(o, ddof=1),
                                       rtol=1e-6, atol=1e-12, err_msg=column)

    def test_tilt_truncated_at_the_first_avalanche(self):
        # the earliest θ_a is 19.8° at 0.1° per sample: 198 rotation samples after sample 0
        theta_a, _ = synthetic.pile_angles(self.piles)
        self.assertEqual(self.curves["tilt"].length, int(round(min(theta_a) / 0.1)) + 1)

    def test_angles(self):
        theta_a, theta_r = synthetic.pile_angles(self.piles)
        self.assertAlmostEqual(self.angles["theta_a"].mean, np.mean(theta_a), places=9)
        self.assertAlmostEqual(self.angles["theta_r"].std, np.std(theta_r, ddof=1), places=9)
        self.assertAlmostEqual(self.angles["theta_a"].min, min(theta_a), places=9)

    def test_writers_round_trip(self):
        out = aggregate.write_aggregates(self.tmp.name, self.curves, self.angles)
        curve = self.curves["cycle18"]
        table = io.read_series(os.path.join(out, "cycle18.csv"))
        # CSV has 10 significant digits
        np.testing.assert_allclose(table["nu_mean"], curve.mean["nu"], rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(table["z_slide"], curve.slide["z"], rtol=1e-9)
        with h5py.File(os.path.join(out, "ensemble.h5")) as h5:
            np.testing.assert_array_equal(h5["cycle18/std/psi"][()], curve.std["psi"])
            self.assertEqual(h5["cycle18/pieces"].shape, (len(curve.pieces), 4))
            self.assertAlmostEqual(h5["angles/theta_a"].attrs["mean"], self.angles["theta_a"].mean)


if __name__ == "__main__":
    unittest.main()
