"""The studies' analyses (unjam.study, memory_curve, single_piles, long_cycling) on synthetic
series with known answers."""

import contextlib
import csv
import math
import os
import tempfile
import unittest

import numpy as np

import synthetic
from unjam import compaction_laws, long_cycling, memory_curve, memory_fabric, single_piles, study
from unjam.columns import HOLD
from unjam.io import Ensemble, Run

DT = 0.01  # θ_g per sample of the fine paths below [°] (the paper's rate, a sample every 10)


@contextlib.contextmanager
def fine_samples():
    """synthetic._path with DT per sample instead of its 0.1°."""
    saved = synthetic.SAMPLE_EVERY
    synthetic.SAMPLE_EVERY = DT / synthetic.RATE
    try:
        yield
    finally:
        synthetic.SAMPLE_EVERY = saved


def path(targets):
    with fine_samples():
        theta_g, segment, branch, cycle = synthetic._path(targets)
    return {"theta_g": theta_g, "theta": theta_g.copy(), "segment": segment, "branch": branch,
            "cycle": cycle, "time": np.arange(theta_g.size) * 10 * synthetic.STEP}


class Reversals(unittest.TestCase):
    def test_cycle(self):
        s = path([10.0, -10.0, 10.0])
        # reversals at the last sample of the first two segments, exactly at ±10°
        idx = study.reversals(s)
        self.assertEqual(len(idx), 2)
        np.testing.assert_allclose(s["theta_g"][idx], [10.0, -10.0], atol=1e-9)

    def test_reloading_pair(self):
        s = path([6.0, -6.0, 6.0, -6.0, 25.0])
        prev, final, rev = memory_curve.reloading_pair(s)
        self.assertAlmostEqual(rev, 6.0, places=9)
        # the previous reloading is segment 2, the final segment 4: both start at −6°
        self.assertEqual(set(s["segment"][prev]), {2.0})
        self.assertEqual(set(s["segment"][final]), {4.0})


def memory_series(theta_rev, departure, height, noise, pile, linear=0.0):
    """A memory run whose ν is f(θ) = 0.02 + linear·θ on every loading from −θ_rev, plus
    `height` on the final reloading beyond θ_g = `departure`, plus Gaussian noise."""
    s = path([theta_rev, -theta_rev, theta_rev, -theta_rev, 24.0])
    rng = np.random.default_rng(pile)
    base = 0.02 + linear * s["theta_g"]
    final = s["segment"] == 4
    step = np.where(final & (s["theta_g"] > departure), height, 0.0)
    for column in ("nu", "rc", "eps_v"):
        s[column] = base + step + noise * rng.standard_normal(s["theta_g"].size)
    return s


class Departure(unittest.TestCase):
    def runs(self, **kw):
        return [Run(dir="", series=memory_series(pile=k, **kw), summary={}, config_text="")
                for k in range(4)]

    def departure(self, theta_rev, **kw):
        runs = self.runs(theta_rev=theta_rev, **kw)
        prev, final, _ = memory_curve.reloading_pair(runs[0].series)
        pairs = [memory_curve.branch_difference(r.series, "nu", prev, final, len(r))
                 for r in runs]
        return memory_curve.departure_angle(pairs[0][0], np.array([p[1] for p in pairs]),
                                            [p[2] for p in pairs], theta_rev)

    def test_step_before_theta_rev(self):
        # A step of 0.05 ≫ 3σ (σ ≈ 1e-3/√(4·50) after the 0.5° smoothing): the smoothed
        # difference exceeds 3σ as soon as its window reaches the step, SMOOTH/2 before it,
        # plus the fraction of the window needed to pass 3σ (3σ/h·SMOOTH < 0.01°).
        theta_d, sigma = self.departure(10.0, departure=7.0, height=0.05, noise=1e-3)
        self.assertGreaterEqual(theta_d, 7.0 - memory_curve.SMOOTH / 2 - DT)
        self.assertLessEqual(theta_d, 7.0 - memory_curve.SMOOTH / 2 + 0.02)

    def test_step_beyond_theta_rev_on_a_sloped_branch(self):
        # The branch rises linearly: its straight continuation past θ_rev is exact, so the
        # only departure is the step at 14°.
        theta_d, _ = self.departure(10.0, departure=14.0, height=0.05, noise=1e-3,
                                    linear=2e-3)
        self.assertAlmostEqual(theta_d, 14.0 - memory_curve.SMOOTH / 2, delta=0.03)

    def test_no_departure(self):
        # Pure noise: |D| > 3σ for PERSIST = 1° in a row (≈ 3 independent 0.5° windows) has
        # probability ≈ (0.0027)^3 per start: none in 34°.
        theta_d, sigma = self.departure(8.0, departure=99.0, height=0.0, noise=1e-3)
        self.assertTrue(math.isnan(theta_d))
        # σ is the standard error of the mean of 4 piles of d = final − previous, each noise
        # 1e-3, smoothed over 51 samples (0.5° at 0.01°): √2·1e-3/√51/√4; its estimate from
        # 4 piles (3 degrees of freedom per sample, 51-sample correlated windows over 1600
        # samples: ~100 independent values) within 20 %
        expected = math.sqrt(2) * 1e-3 / math.sqrt(51) / 2
        self.assertAlmostEqual(sigma, expected, delta=0.2 * expected)

    def spread(self, runs, theta_rev):
        prev, final, _ = memory_curve.reloading_pair(runs[0].series)
        pairs = [memory_curve.branch_difference(r.series, "nu", prev, final, len(r))
                 for r in runs]
        return memory_curve.departure_spread(pairs[0][0], np.array([p[1] for p in pairs]),
                                             [p[2] for p in pairs], theta_rev, resamples=100)

    def test_spread_of_a_common_step_is_narrow(self):
        # Every pile steps at 7°: every resample finds it where the full ensemble does
        # (test_step_before_theta_rev), so both percentiles within its 0.02° and all found.
        lo, hi, found = self.spread(self.runs(theta_rev=10.0, departure=7.0, height=0.05,
                                              noise=1e-3), 10.0)
        self.assertEqual(found, 1.0)
        for p in (lo, hi):
            self.assertAlmostEqual(p, 7.0 - memory_curve.SMOOTH / 2, delta=0.02)

    def test_spread_of_one_pile_departing(self):
        # One pile of 8 steps at 14° (height 0.05), beyond θ_rev = 10° so that it does not
        # enter σ (pooled below θ_rev); the branch is linear so its continuation is exact.
        # A resample with that pile has a mean step ≥ 0.05/8 ≫ 3σ (σ ≈ 1e-4, as in
        # test_no_departure with 8 piles, plus the continuation's error) and finds
        # 14° − SMOOTH/2; one without it (probability (7/8)^8 = 34 %) finds none (+∞).
        # So: found = 1 − (7/8)^8 = 0.656 within 3 binomial std of 100 draws (0.14), the
        # 16th percentile at the step, the 84th +∞.
        runs = [Run(dir="", series=memory_series(pile=k, theta_rev=10.0,
                                                 departure=14.0 if k == 0 else 99.0,
                                                 height=0.05, noise=1e-3, linear=2e-3),
                    summary={}, config_text="") for k in range(8)]
        lo, hi, found = self.spread(runs, 10.0)
        self.assertAlmostEqual(found, 1 - (7 / 8) ** 8, delta=0.14)
        self.assertAlmostEqual(lo, 14.0 - memory_curve.SMOOTH / 2, delta=0.03)
        self.assertTrue(math.isinf(hi))

    def test_cumulative_offset_ignored(self):
        # ε_V shifted by a constant on the final reloading (compaction of a cycle) does not
        # count as a departure: cumulative columns are compared as increments
        runs = self.runs(theta_rev=8.0, departure=99.0, height=0.0, noise=1e-4)
        for r in runs:
            r.series["eps_v"] = r.series["eps_v"] - 1e-2 * (r.series["segment"] == 4)
        prev, final, _ = memory_curve.reloading_pair(runs[0].series)
        pairs = [memory_curve.branch_difference(r.series, "eps_v", prev, final, len(r))
                 for r in runs]
        theta_d, _ = memory_curve.departure_angle(pairs[0][0], np.array([p[1] for p in pairs]),
                                                  [p[2] for p in pairs], 8.0)
        self.assertTrue(math.isnan(theta_d))


def doubled(alpha):
    """(cos 2α, sin 2α) of axial angles α [°]."""
    return np.cos(np.deg2rad(2 * alpha)), np.sin(np.deg2rad(2 * alpha))


def switching_series(theta_rev, delta, plateau, pile, targets=None):
    """A memory run (or the path through `targets`) whose axes switch as
    α = plateau·tanh((θ − θ_s)/0.3°): Φ^w at θ_s = θ_rev − Δ on the unloadings and
    −θ_rev + Δ on the loadings (a switch Δ after each reversal), Φ^s and Φ at θ_s = 0 both
    ways; plus 0.5° of noise."""
    s = path(targets or [theta_rev, -theta_rev, theta_rev, -theta_rev, 24.0])
    rng = np.random.default_rng(pile)
    down = np.diff(s["theta_g"], prepend=s["theta_g"][0]) < 0
    early = np.where(down, theta_rev - delta, -theta_rev + delta)
    for column, at in (("phi_w", early), ("phi_s", 0.0), ("phi", 0.0)):
        s[column] = (plateau * np.tanh((s["theta_g"] - at) / 0.3)
                     + 0.5 * rng.standard_normal(s["theta_g"].size))
    return s


class FabricLoops(unittest.TestCase):
    def test_switch_either_way_round(self):
        # α from −50° to +50° through 0°, and from +50° to +130° (≡ −50°) through 90°: both
        # halfway (by symmetry) at θ* = 3°, whichever way the axis turns
        theta = np.linspace(0.0, 6.0, 601)
        ramp = np.tanh((theta - 3.0) / 0.3)
        for alpha in (50.0 * ramp, 90.0 + 40.0 * ramp):
            self.assertAlmostEqual(memory_fabric.switch_angle(theta, *doubled(alpha)), 3.0,
                                   delta=1e-3)

    def test_small_turn_is_no_switch(self):
        # a turn of 0.9 MIN_TURN has no switch, one of 1.1 MIN_TURN has it at 3°
        theta = np.linspace(0.0, 6.0, 601)
        ramp = np.tanh((theta - 3.0) / 0.3)
        small, large = (0.5 * f * memory_fabric.MIN_TURN * ramp for f in (0.9, 1.1))
        self.assertTrue(math.isnan(memory_fabric.switch_angle(theta, *doubled(small))))
        self.assertAlmostEqual(memory_fabric.switch_angle(theta, *doubled(large)), 3.0,
                               delta=1e-3)

    def test_loop_width_of_an_early_switch(self):
        # Φ^w switches Δ = 3° after each reversal of 10° cycles: W = 2θ_rev − 2Δ = 14°, in
        # every pile and for the mean axis; Φ^s switches at 0° both ways: W = 0. The 0.5°
        # noise averages over the 0.5° window (51 samples) to 0.07°, which moves a crossing
        # on a slope of 50°/0.3° by 4e-4°.
        runs = [Run(dir="", series=switching_series(10.0, 3.0, 40.0, k), summary={},
                    config_text="") for k in range(4)]
        _, final, _ = memory_curve.reloading_pair(runs[0].series)
        row, curves = memory_fabric.loop_row(10.0, runs, final)
        self.assertAlmostEqual(row["phi_w_width_mean"], 14.0, delta=0.02)
        self.assertAlmostEqual(row["phi_w_width_of_mean"], 14.0, delta=0.02)
        self.assertAlmostEqual(row["phi_w_switch_unloading_mean"], 7.0, delta=0.02)
        self.assertAlmostEqual(row["phi_s_width_mean"], 0.0, delta=0.02)
        # four half cycles: two unloadings, the first cycle's reloading, the final one to +θ_rev
        self.assertEqual(len(curves["phi_w"]), 4)
        self.assertLessEqual(curves["phi_w"][-1][0][-1], 10.0)


class MemoryStudy(unittest.TestCase):
    def test_study_writes_rows_and_figures(self):
        # 3 piles, tilt and θ_rev = 8°, 10°: ν = 0.01 θ_g everywhere plus a noise of 1e-3 (no
        # departure; no offset from the virgin loading beyond the noise's mean over 400–500
        # samples, 1e-3·√2/√400 = 7e-5), Φ^w switching 3° after each reversal (W = 2θ_rev − 6°)
        def run(series, protocol, k):
            rng = np.random.default_rng(k)
            for column in ("nu", "rc", "eps_v", "stress_ratio", "lambda"):
                series[column] = 0.01 * series["theta_g"] + 1e-3 * rng.standard_normal(
                    series["theta_g"].size)
            return Run(dir="", series=series, config_text="",
                       summary={"pile": k, "protocol": protocol, "theta_a": 22.0 + k})
        by_protocol = {"tilt": [run(path([24.0]), "tilt", k) for k in range(3)]}
        for rev in (8.0, 10.0):
            by_protocol[f"memory{rev:02.0f}"] = [
                run(switching_series(rev, 3.0, 40.0, k), f"memory{rev:02.0f}", k)
                for k in range(3)]
        with tempfile.TemporaryDirectory() as out:
            lines = memory_curve.run_study([Ensemble(dir="synthetic",
                                                     by_protocol=by_protocol)], out)
            for name in ("memory_summary.png", "memory_reloading_nu.png",
                         "memory_loops_phi_w.png", "memory_loops_phi_s.png",
                         "memory_loop_width.png"):
                self.assertTrue(os.path.exists(os.path.join(out, name)), name)
            with open(os.path.join(out, "memory_curve.csv")) as handle:
                rows = list(csv.DictReader(handle))
        self.assertEqual(lines[0], "tilt θ_a: 23.00 ± 1.00° (n = 3)")
        self.assertEqual([float(r["theta_rev"]) for r in rows], [8.0, 10.0])
        for r in rows:
            rev = float(r["theta_rev"])
            self.assertAlmostEqual(float(r["phi_w_width_mean"]), 2 * rev - 6.0, delta=0.02)
            self.assertTrue(math.isnan(float(r["theta_d_nu"])))
            for side in ("below", "above"):  # 3 standard errors of the noise's mean
                self.assertAlmostEqual(float(r[f"virgin_nu_{side}_mean"]), 0.0, delta=2.1e-4)


class VirginLoading(unittest.TestCase):
    def test_offsets_below_and_above_theta_rev(self):
        # virgin ν = 0.01 θ; the final reloading 0.005 lower up to θ_rev = 8°, on the virgin
        # curve past it: below −0.005 (over 3°–8°), above 0 (8°–12°); θ_g of the tilt run on a
        # grid of its own, so the comparison interpolates (exact for a linear ν)
        s = path([8.0, -8.0, 8.0, -8.0, 24.0])
        _, final, _ = memory_curve.reloading_pair(s)
        s["nu"] = 0.01 * s["theta_g"] - 0.005 * (s["theta_g"] < 8.0)
        tilt = {"theta_g": np.linspace(0.0, 25.0, 1234), "segment": np.zeros(1234)}
        tilt["nu"] = 0.01 * tilt["theta_g"]
        run, virgin = (Run(dir="", series=x, summary={}, config_text="") for x in (s, tilt))
        below = memory_curve.virgin_offset(run, virgin, "nu", final, 3.0, 8.0)
        above = memory_curve.virgin_offset(run, virgin, "nu", final, 8.0, 12.0)
        # the sample at θ_g = 8.0 exactly is on the virgin curve: 1 of the 501 samples below
        self.assertAlmostEqual(below, -0.005 * 500 / 501, delta=1e-9)
        self.assertAlmostEqual(above, 0.0, delta=1e-12)
        self.assertTrue(math.isnan(memory_curve.virgin_offset(run, virgin, "nu", final,
                                                              30.0, 31.0)))


def reversal_series(nu0=0.12, decay=1.0, rc0=20.0, jump_at=5.0, phi_before=40.0,
                    phi_after=-40.0):
    """One reversal at +18° then unloading to −18°: ν and r_c constant before, then
    ν0 e^(−Δ/decay), r_c = 2 + (rc0 − 2) e^(−Δ/decay); Φ^w switches from phi_before to
    phi_after at Δ = jump_at."""
    s = path([18.0, -18.0])
    delta = np.where(s["segment"] == 1, 18.0 - s["theta_g"], 0.0)
    s["nu"] = nu0 * np.exp(-delta / decay)
    s["rc"] = 2 + (rc0 - 2) * np.exp(-delta / decay)
    s["phi_w"] = np.where(delta > jump_at, phi_after, phi_before)
    return s


class ReversalSignature(unittest.TestCase):
    def test_exponential_drop(self):
        decay = 1.0
        row = single_piles.reversal_signature(reversal_series(decay=decay),
                                              study.reversals(reversal_series())[0])
        self.assertAlmostEqual(row["theta_rev"], 18.0, places=9)
        self.assertAlmostEqual(row["nu_before"], 0.12, places=12)
        # a window mean of e^(−Δ) over ±W/2 is e^(−Δ)·sinh(x)/x, x = W/2: 0.26 % high
        x = single_piles.WINDOW / 2
        self.assertAlmostEqual(row["nu_2deg"], 0.12 * math.exp(-2) * math.sinh(x) / x,
                               delta=2e-4)
        # half point ln 2 · decay, moved by decay·ln(sinh x / x) by the smoothing and by
        # up to one sample (0.01°)
        self.assertAlmostEqual(row["nu_half_angle"], math.log(2) * decay, delta=0.015)
        self.assertAlmostEqual(row["rc_before"], 20.0, places=12)

    def test_phi_w_jump(self):
        s = reversal_series(jump_at=5.0)
        row = single_piles.reversal_signature(s, study.reversals(s)[0])
        # 40° → −40° is an 80° rotation of an axis; the 1° span covers the 0.5° smoothed
        # transition for starts in [4.25°, 4.75°], the first of which is reported
        self.assertAlmostEqual(row["phi_w_jump"], 80.0, delta=0.5)
        self.assertGreaterEqual(row["phi_w_jump_at"], 4.25 - DT)
        self.assertLessEqual(row["phi_w_jump_at"], 4.75)

    def test_phi_w_axial_wrap(self):
        # 89° → −89° is a 2° rotation of an axis, not 178°
        s = reversal_series(phi_before=89.0, phi_after=-89.0)
        row = single_piles.reversal_signature(s, study.reversals(s)[0])
        self.assertAlmostEqual(row["phi_w_jump"], 2.0, delta=0.05)

    def test_axial_resultant(self):
        # axes at +45° and −45° are perpendicular: doubled, they cancel (R = 0); equal
        # axes give R = 1; +89° and −89° are 2° apart, R = cos 2° (exact in double precision)
        def runs(*angles):
            return [Run(dir="", series={"phi_w": np.array([a])}, summary={}, config_text="")
                    for a in angles]
        self.assertAlmostEqual(single_piles.axial_resultant(runs(45.0, -45.0))[0], 0.0,
                               places=12)
        self.assertAlmostEqual(single_piles.axial_resultant(runs(30.0, 30.0))[0], 1.0,
                               places=12)
        self.assertAlmostEqual(single_piles.axial_resultant(runs(89.0, -89.0))[0],
                               math.cos(math.radians(2.0)), places=12)

    def test_study_writes_summary(self):
        runs = [Run(dir="", series=reversal_series(nu0=0.1 + 0.01 * k),
                    summary={"pile": k}, config_text="") for k in range(3)]
        for r in runs:
            for column in ("stress_ratio", "z", "lambda", "c_window", "eps_v"):
                r.series[column] = np.zeros_like(r.series["theta_g"])
        ensemble = Ensemble(dir="synthetic", by_protocol={"cycle18": runs})
        with tempfile.TemporaryDirectory() as out:
            single_piles.run_study([ensemble], out)
            self.assertTrue(os.path.exists(os.path.join(out, "piles_synthetic_cycle18.png")))
            with open(os.path.join(out, "reversals_summary.csv")) as handle:
                rows = handle.read().splitlines()
        self.assertEqual(len(rows), 2)  # header + the one reversal
        header, values = rows[0].split(","), rows[1].split(",")
        row = dict(zip(header, values))
        # ν(2°)/ν_before = e^(−2)·1.0026 < 0.25 in every pile; r_c(2°) ≈ 4.4 d < 5 d
        self.assertEqual(float(row["fraction_nu_drop"]), 1.0)
        self.assertEqual(float(row["fraction_rc_few"]), 1.0)
        # the mean of 0.10, 0.11, 0.12 before the reversal
        self.assertAlmostEqual(float(row["nu_before_mean"]), 0.11, places=5)


class CompactionLaws(unittest.TestCase):
    n = np.arange(1, 101, dtype=float)

    def test_log_law(self):
        y1, b, rms = compaction_laws.fit_log(self.n, 0.80 + 0.002 * np.log(self.n))
        self.assertAlmostEqual(y1, 0.80, places=12)
        self.assertAlmostEqual(b, 0.002, places=12)
        self.assertLess(rms, 1e-12)
        # the halves of ln n (split at √100 = 10): the same b for a log law, b₁ and b₂ for a
        # law whose slope in ln n changes from b₁ to b₂ at n = 10
        early, late = compaction_laws.half_slopes(self.n, 0.80 + 0.002 * np.log(self.n))
        self.assertAlmostEqual(early, 0.002, places=12)
        self.assertAlmostEqual(late, 0.002, places=12)
        log_n = np.log(self.n)
        kinked = np.where(self.n <= 10, -2e-3 * log_n, -2e-3 * math.log(10)
                          - 5e-4 * (log_n - math.log(10)))
        early, late = compaction_laws.half_slopes(self.n, kinked)
        self.assertAlmostEqual(early, -2e-3, places=12)
        self.assertAlmostEqual(late, -5e-4, places=12)

    def test_late_rate(self):
        # over n = 50..100: a steady creep 0.80 + 3e-6 n ends at its 3e-6 a cycle; a saturated
        # law (constant from n = 40 on) at 0; the log law 0.002 ln n at the least-squares slope
        # of ln n on n over 50..100, between its end points' 0.002/100 and 0.002/50
        rate = compaction_laws.late_rate
        self.assertAlmostEqual(rate(self.n, 0.80 + 3e-6 * self.n), 3e-6, places=15)
        self.assertAlmostEqual(rate(self.n, np.minimum(self.n, 40.0)), 0.0, places=12)
        late = self.n >= 50
        expected = np.polyfit(self.n[late], 0.002 * np.log(self.n[late]), 1)[0]
        self.assertAlmostEqual(rate(self.n, 0.002 * np.log(self.n)), expected, places=15)
        self.assertTrue(2e-5 < expected < 4e-5)

    def assert_recovers(self, law, y, p, q):
        """Noise-free y = 0.82 − 0.01 e(n; p, q) fitted by `law`: the grid, refined 14 times by
        4 per axis, resolves its axes to ~1e-9; the parameters come back to 0.1 % (y_∞, A to
        1e-6 absolute), the tolerance of a well-conditioned least-squares problem at double
        precision."""
        y_inf, amp, p_fit, q_fit, rms = compaction_laws.fit_law(self.n, y, law)
        self.assertAlmostEqual(y_inf, 0.82, delta=1e-6)
        self.assertAlmostEqual(amp, -0.01, delta=1e-6)
        self.assertAlmostEqual(p_fit, p, delta=1e-3 * p)
        self.assertAlmostEqual(q_fit, q, delta=1e-3 * q)
        self.assertLess(rms, 1e-7)

    def test_stretched_exponential(self):
        y = 0.82 - 0.01 * np.exp(-(self.n / 7.0) ** 0.6)
        self.assert_recovers(compaction_laws.STRETCHED, y, 7.0, 0.6)

    def test_inverse_logarithmic_law(self):
        y = 0.82 - 0.01 / (1 + 2.0 * np.log1p(self.n / 5.0))
        self.assert_recovers(compaction_laws.KNIGHT, y, 2.0, 5.0)
        self.assertEqual(compaction_laws.fit_row("c", self.n, y)["better"], "inverse log")

    def test_bound_flagged(self):
        # a step at n = 50 is the limit β → ∞ of the law: the fit stops at the range's β = 2
        # and says so
        row = compaction_laws.fit_row("c", self.n, 0.81 + 0.01 * (self.n > 50))
        self.assertEqual(row["se_beta"], compaction_laws.BETA_RANGE[1])
        self.assertTrue(row["se_at_bound"])
        self.assertFalse(compaction_laws.fit_row("c", self.n, 0.82 - 0.01 * np.exp(
            -(self.n / 7.0) ** 0.6))["se_at_bound"])

    def test_better_law(self):
        row = compaction_laws.fit_row("c", self.n, 0.82 - 0.01 * np.exp(-(self.n / 7.0) ** 0.6))
        self.assertEqual(row["better"], "stretched")

    def test_per_cycle(self):
        # three cycles at 10°: C and ε_V read at each cycle's last sample (+θ_rev), Z and Λ
        # averaged over the cycle
        targets = [10.0, -10.0, 10.0, -10.0, 10.0, -10.0, 10.0]
        s = path(targets)
        cycle = s["cycle"]
        s["c_window"] = 0.80 + 0.001 * cycle
        s["eps_v"] = -1e-4 * cycle
        s["z"] = 3.0 + 0.1 * cycle
        s["lambda"] = 0.05 + 0 * cycle
        s["ek"] = 1e-4 + 0 * cycle
        s["stress_ratio"] = 0.8 * np.tan(np.deg2rad(s["theta"]))
        # Φ^w switching 3° after each reversal (W = 2·10° − 6° = 14° every cycle), Φ^s at 0°
        switching = switching_series(10.0, 3.0, 40.0, 0, targets)
        s["phi_w"], s["phi_s"] = switching["phi_w"], switching["phi_s"]
        n, values = long_cycling.per_cycle(s)
        np.testing.assert_array_equal(n, [1, 2, 3])
        np.testing.assert_allclose(values["phi_w_width"], 14.0, atol=0.02)
        np.testing.assert_allclose(values["phi_s_width"], 0.0, atol=0.02)
        np.testing.assert_allclose(values["c_window"], [0.801, 0.802, 0.803], rtol=1e-12)
        np.testing.assert_allclose(values["z"], [3.1, 3.2, 3.3], rtol=1e-12)
        # no residual: σ_T/σ_N = a tanθ both ways
        np.testing.assert_allclose(values["residual"], 0.0, atol=1e-12)

    def test_per_cycle_of_an_unfinished_run(self):
        # the same run cut halfway through its third cycle: cycles 1 and 2 as before, the
        # partial third left out (its last sample is not at +θ_rev)
        s = path([10.0, -10.0, 10.0, -10.0, 10.0, -10.0, 10.0])
        cut = np.nonzero(s["cycle"] == 3)[0][0] + 1000
        s = {k: v[:cut] for k, v in s.items()}
        s["c_window"] = 0.80 + 0.001 * s["cycle"]
        for column in ("eps_v", "z", "lambda", "ek", "stress_ratio", "phi_w", "phi_s"):
            s[column] = np.tan(np.deg2rad(s["theta"]))
        n, values = long_cycling.per_cycle(s, finished=False)
        np.testing.assert_array_equal(n, [1, 2])
        np.testing.assert_allclose(values["c_window"], [0.801, 0.802], rtol=1e-12)


    def test_holds_and_largest_kinetic_energy(self):
        # a rearrangement in cycle 2 (a hold of 50 samples inside its unloading) and one at
        # the very start of cycle 3; E_k = 1e-4·n with a spike of 5e-3 during the first hold
        s = path([10.0, -10.0, 10.0, -10.0, 10.0, -10.0, 10.0])
        starts = [np.nonzero(s["cycle"] == n)[0][0] for n in (2, 3)]
        s["branch"][starts[0] + 100:starts[0] + 150] = HOLD
        s["branch"][starts[1]:starts[1] + 20] = HOLD
        s["ek"] = 1e-4 * s["cycle"]
        s["ek"][starts[0] + 120] = 5e-3
        for column in ("c_window", "eps_v", "z", "lambda", "stress_ratio", "phi_w", "phi_s"):
            s[column] = np.tan(np.deg2rad(s["theta"]))
        n, values = long_cycling.per_cycle(s)
        np.testing.assert_array_equal(values["holds"], [0, 1, 1])
        np.testing.assert_allclose(values["ek_max"], [1e-4, 5e-3, 3e-4], rtol=1e-12)
        self.assertEqual(long_cycling.hold_count(np.array([HOLD, HOLD, 1, HOLD, 1])), 2)
        self.assertEqual(long_cycling.hold_count(np.array([], dtype=float)), 0)


class LongCyclingStudy(unittest.TestCase):
    def test_first_and_last_cycles(self):
        # 2 piles, 30 cycles, z = 3 + 0.01 n + 0.1 k: cycles 1–10 average 3.055 + 0.1 k, the
        # last 10 (21–30) 3.255 + 0.1 k; each pile's change is 0.2 (std 0: the piles' offset
        # cancels), the windows' spread is that of 0 and 0.1, 0.1/√2
        n = np.arange(1, 31)
        stacked = {name: np.zeros((2, 30)) for name in long_cycling.PER_CYCLE}
        stacked["z"] = 3 + 0.01 * n[None, :] + 0.1 * np.arange(2)[:, None]
        row = next(r for r in long_cycling.window_rows("p", n, stacked) if r["quantity"] == "z")
        self.assertAlmostEqual(row["first_mean"], 3.105, places=12)
        self.assertAlmostEqual(row["last_mean"], 3.305, places=12)
        self.assertAlmostEqual(row["first_std"], 0.1 / math.sqrt(2), places=12)
        self.assertAlmostEqual(row["change_mean"], 0.2, places=12)
        self.assertAlmostEqual(row["change_std"], 0.0, places=12)
        self.assertEqual((row["window"], row["last_cycle"]), (10, 30))

    def test_fits_of_the_mean_and_of_each_pile(self):
        # 3 piles of 12 cycles at 10° with ε_V = −b_k ln n at +θ_rev, b_k = 1e-3 (1 + 0.1 k):
        # each pile's log fit returns its b_k, the mean's returns 1.1e-3, the spread line
        # their mean 1.1e-3 ± 1e-4 (the sample std of 1.0, 1.1, 1.2 times 1e-3); Φ^w
        # switching 3° after each reversal: W = 14° every cycle
        targets = [10.0, -10.0] * 12 + [10.0]
        def run(k):
            s = switching_series(10.0, 3.0, 40.0, k, targets)
            n = np.maximum(s["cycle"], 1)
            s["eps_v"] = -1e-3 * (1 + 0.1 * k) * np.log(n)
            s["c_window"] = 0.80 + 1e-3 * np.log(n)
            for column in ("z", "lambda", "ek", "stress_ratio"):
                s[column] = np.tan(np.deg2rad(s["theta"]))
            return Run(dir="", series=s, config_text="",
                       summary={"pile": k, "protocol": "cycle10x12", "status": "complete"})
        ensemble = Ensemble(dir="synthetic", by_protocol={"cycle10x12": [run(k)
                                                                          for k in range(3)]})
        with tempfile.TemporaryDirectory() as out:
            lines = long_cycling.run_study([ensemble], out)
            for name in ("long_cycle10x12.png", "long_cycling_amplitudes.png",
                         "long_cycling_windows.csv"):
                self.assertTrue(os.path.exists(os.path.join(out, name)), name)
            with open(os.path.join(out, "long_cycling_fits.csv")) as handle:
                rows = [r for r in csv.DictReader(handle) if r["quantity"] == "eps_v"]
            with open(os.path.join(out, "long_cycling.csv")) as handle:
                cycles = list(csv.DictReader(handle))
        self.assertEqual([int(r["cycle"]) for r in cycles], list(range(1, 13)))
        for r in cycles:
            self.assertAlmostEqual(float(r["phi_w_width_mean"]), 14.0, delta=0.02)
        self.assertEqual([r["pile"] for r in rows], ["mean", "0", "1", "2"])
        for r, b in zip(rows, (-1.1e-3, -1.0e-3, -1.1e-3, -1.2e-3)):
            self.assertAlmostEqual(float(r["log_b"]), b, delta=1e-15)
            self.assertLess(float(r["log_rms"]), 1e-15)
        self.assertEqual(lines[5], "cycle10x12 eps_v: better log (piles: log 3, stretched 0, "
                         "inverse log 0)")
        self.assertIn("  log: b -0.0011 (piles -0.0011 ± 0.0001), b_early -0.0011 (piles "
                      "-0.0011 ± 0.0001), b_late -0.0011 (piles -0.0011 ± 0.0001)", lines[6])
        # the late rate: b_k times the least-squares slope s of ln n on n over cycles 6–12
        late = np.arange(6, 13)
        s = np.polyfit(late, np.log(late), 1)[0]
        self.assertEqual(lines[7], f"  rate over the last half of the cycles {-1.1e-3 * s:.3g} "
                         f"a cycle (piles {-1.1e-3 * s:.3g} ± {1e-4 * s:.2g})")

    def test_a_run_in_its_first_cycles_is_left_out(self):
        # --include-running: pile 1 is in its third cycle (2 whole cycles, fewer than
        # MIN_CYCLES = 3); the table of cycles is pile 0's 12 (not cut to 2), and the run left
        # out is named
        targets = [10.0, -10.0] * 12 + [10.0]
        def run(k, targets, status):
            s = switching_series(10.0, 3.0, 40.0, k, targets)
            for column in ("eps_v", "c_window", "z", "lambda", "ek", "stress_ratio"):
                s[column] = 1e-3 * np.log(np.maximum(s["cycle"], 1)) + 1e-4 * s["theta"]
            return Run(dir="", series=s, config_text="",
                       summary={"pile": k, "protocol": "cycle10x12", "status": status})
        third_cycle = [10.0, -10.0, 10.0, -10.0, 10.0, -2.0]
        ensemble = Ensemble(dir="synthetic", by_protocol={"cycle10x12": [
            run(0, targets, "complete"), run(1, third_cycle, "unfinished")]})
        with tempfile.TemporaryDirectory() as out:
            lines = long_cycling.run_study([ensemble], out)
            with open(os.path.join(out, "long_cycling.csv")) as handle:
                cycles = list(csv.DictReader(handle))
        self.assertEqual([int(r["cycle"]) for r in cycles], list(range(1, 13)))
        self.assertEqual({r["piles"] for r in cycles}, {"1"})
        self.assertEqual(lines[0], "cycle10x12: piles [1] left out (fewer than 3 whole cycles)")


class StudyFiles(unittest.TestCase):
    """presets/studies/*.toml: the memory protocols are the cycles the analysis expects."""

    directory = os.path.join(os.path.dirname(__file__), "..", "..", "presets", "studies")

    def load(self, name):
        import tomllib
        with open(os.path.join(self.directory, name), "rb") as handle:
            return tomllib.load(handle)

    def test_memory_protocols(self):
        for name, amplitudes in (("memory_curve.toml", list(range(2, 21))),
                                 ("memory_curve_quick.toml", [2, 4, 6, 8, 10, 12, 14, 18])):
            spec = self.load(name)
            tables = {p["name"]: p["segments"] for p in spec["protocol"]}
            self.assertEqual(sorted(spec["protocols"]),
                             sorted(["tilt"] + [f"memory{a:02d}" for a in amplitudes]))
            for a in amplitudes:
                segments = tables[f"memory{a:02d}"]
                # +θ_rev, −θ_rev twice, then the avalanche, all at the paper's 0.001°/step
                self.assertEqual([s.get("target") for s in segments[:4]], [a, -a, a, -a])
                self.assertEqual(segments[4]["kind"], "avalanche")
                self.assertEqual({s["rate"] for s in segments}, {0.001})

    def test_long_cycling(self):
        self.assertEqual(self.load("long_cycling.toml")["protocols"],
                         ["cycle10x100", "cycle18x100"])
        self.assertEqual(self.load("long_cycling.toml")["base"], "paper")


class RateStudy(unittest.TestCase):
    """rate_study's comparisons, on numbers whose answers are worked out by hand."""

    def test_paired_difference(self):
        from unjam import rate_study
        reference = {0: {"theta_a": 20.0}, 1: {"theta_a": 24.0}, 2: {"theta_a": 22.0}}
        # every pile 1° higher except pile 2 (3° higher); pile 3 has no reference and is left out
        tilts = {0: {"theta_a": 21.0}, 1: {"theta_a": 25.0}, 2: {"theta_a": 25.0},
                 3: {"theta_a": 30.0}}
        mean, se, n = rate_study.paired_difference(tilts, reference, "theta_a")
        # differences 1, 1, 3: mean 5/3, sample std √(4/3), standard error √(4/3)/√3 = 2/3
        self.assertEqual(n, 3)
        self.assertAlmostEqual(mean, 5.0 / 3.0, places=12)
        self.assertAlmostEqual(se, 2.0 / 3.0, places=12)

    def test_compare_uses_both_spreads(self):
        from unjam import paper, rate_study
        q = paper.Quantity("x", "", None, "", scale=100.0, unit="%")
        row = paper.Row(q, paper.Measurement(0.10, 0.03, 9, ""))
        reference = paper.Row(q, paper.Measurement(0.08, 0.04, 4, ""))
        diff, se = rate_study.compare(row, reference)
        # (0.10 − 0.08) × 100 and √(0.03²/9 + 0.04²/4) × 100 = √(1e-4 + 4e-4) × 100
        self.assertAlmostEqual(diff, 2.0, places=12)
        self.assertAlmostEqual(se, math.sqrt(5e-4) * 100.0, places=12)

    def test_setting_names(self):
        from unjam import conditions, rate_study
        ref = conditions.Conditions(directory="r", rate=0.001, h=2e-4, tol=1.666e-4)
        half = conditions.Conditions(directory="h", rate=0.0005, h=1e-4, tol=1.666e-4)
        tenth = conditions.Conditions(directory="t", rate=0.001, h=2e-4, tol=1.666e-5)
        slow = conditions.Conditions(directory="s", rate=0.0003, h=2e-4, tol=1.666e-4)
        self.assertEqual(rate_study.setting_name(ref, ref), "0.001 °/step")
        # h/2 at the same angular speed: named by the time step alone
        self.assertEqual(rate_study.setting_name(half, ref), "h × 0.5")
        self.assertEqual(rate_study.setting_name(tenth, ref), "tol × 0.1")
        self.assertEqual(rate_study.setting_name(slow, ref), "0.0003 °/step")

    def test_markdown_table(self):
        from unjam import rate_study
        rows = [
            {"ensemble": "a", "setting": "0.001 °/step", "quantity": "θ_a", "unit": "°",
             "value": 21.0, "spread": 1.5, "piles": 8, "differs": False},
            {"ensemble": "b", "setting": "0.01 °/step", "quantity": "θ_a", "unit": "°",
             "value": 25.0, "spread": 1.0, "piles": 6, "differs": True},
            {"ensemble": "a", "setting": "0.001 °/step", "quantity": "unconverged steps",
             "unit": "", "value": 3.0, "piles": 8},
        ]
        lines = rate_study.markdown_table(rows).splitlines()
        self.assertEqual(lines[0], "| quantity | 0.001 °/step | 0.01 °/step |")
        # the reference plain; the other bold (it differs) with its pile count (not 8)
        self.assertEqual(lines[2], "| θ_a [°] | 21 ± 1.5 | **25 ± 1** (n = 6) |")
        # a count as an integer; no cell where a setting lacks the quantity
        self.assertEqual(lines[3], "| unconverged steps | 3 |  |")


if __name__ == "__main__":
    unittest.main()
