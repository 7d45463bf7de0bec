"""Runs as a user starts them (issue 3): deposition, tilt, the cycle schedule, bad input."""
import json
import math
import pathlib
import tempfile
import unittest

import h5py
import numpy as np

from unjam_cli import SMALL, output_files, read_series, tiny_pile, unjam, write_config


def summary(run_dir):
    return json.loads((pathlib.Path(run_dir) / "summary.json").read_text())


class Deposition(unittest.TestCase):
    def test_same_seed_same_pile_other_seed_other_pile(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp)
            unjam("deposit", config, "-o", f"{tmp}/again", "-q")
            self.assertEqual(summary(f"{tmp}/again")["hash"], summary(tiny_pile(1)[0])["hash"])
        self.assertNotEqual(summary(tiny_pile(2)[0])["hash"], summary(tiny_pile(1)[0])["hash"])

    def test_pile_at_rest_without_overlap_with_physical_c_and_z(self):
        run, _ = tiny_pile(1)
        s, last = summary(run), read_series(run)[-1]
        # Rest criterion of SPEC §3: E_k per grain < 1e-8 m g d for 1000 steps.
        self.assertLess(last["ek"], 1e-8)
        self.assertLess(s["max_overlap"], 1e-3)  # in mean diameters, over the whole deposition
        # 2D frictional random packings (mu = 0.5): C between loose (~0.75) and close (~0.84)
        # packing, lowered by the walls of a 12 d box; Z between 2 (rattlers count) and the
        # frictionless isostatic 4.
        print(f"\ntiny pile: C = {s['solid_fraction']:.4f}, Z = {s['coordination']:.3f}, "
              f"thickness = {s['thickness']:.2f} d")
        self.assertGreater(s["solid_fraction"], 0.70)
        self.assertLess(s["solid_fraction"], 0.88)
        self.assertGreater(s["coordination"], 2.0)
        self.assertLess(s["coordination"], 4.0)


# A frictionless fall (docs/deposition.md), which never comes to rest (E_k stays ~1e-6), cut at
# 3000 steps, then the settling at the law's mu = 0.5 (capped at 3000 steps too).
FALL_0 = (("[pile]\n", "[pile]\nfall_friction = 0.0\nmax_steps = 3000\n"),)
TOL = 1.666e-4  # solver.tol of the defaults


def grain_balance(pile_h5):
    """max over grains of |sum of contact forces + m g| / (m g) and |sum of torques| / (m g r),
    from the impulses and frames of the pile's last step (the sign conventions of SPEC 2.2: an
    impulse R_n n + R_t t on b, its opposite on a, a torque -r R_t on both; a >= N is a wall),
    every force times h, so impulses are compared with m g h; and the contacts' mu, R_n, R_t."""
    with h5py.File(pile_h5, "r") as f:
        d = {k: f[f"disks/{k}"][()] for k in ("m", "r")}
        c = {k: f[f"contacts/{k}"][()] for k in ("a", "b", "nx", "ny", "rn", "rt", "ra", "rb", "mu")}
        g, h = f.attrs["gravity"], f.attrs["h"]
    n = len(d["m"])
    px = c["rn"] * c["nx"] - c["rt"] * c["ny"]
    py = c["rn"] * c["ny"] + c["rt"] * c["nx"]
    fx, fy, torque = np.zeros(n), -d["m"] * g * h, np.zeros(n)
    grain = c["a"] < n
    np.add.at(fx, c["b"], px)
    np.add.at(fy, c["b"], py)
    np.add.at(torque, c["b"], -c["rb"] * c["rt"])
    np.subtract.at(fx, c["a"][grain], px[grain])
    np.subtract.at(fy, c["a"][grain], py[grain])
    np.add.at(torque, c["a"][grain], -c["ra"][grain] * c["rt"][grain])
    mgh = d["m"] * g * h
    return np.max(np.hypot(fx, fy) / mgh), np.max(np.abs(torque) / (mgh * d["r"])), c


class FallFriction(unittest.TestCase):
    def test_fall_friction_equal_to_mu_gives_the_default_pile(self):
        # With fall_friction = mu_grain = mu_wall there is nothing to switch: one settling, the
        # default's segments, the same bytes (docs/deposition.md).
        run, _ = tiny_pile(1, (("[pile]\n", "[pile]\nfall_friction = 0.5\n"),))
        self.assertEqual(summary(run)["hash"], summary(tiny_pile(1)[0])["hash"])

    def test_frictionless_fall_settles_again_at_the_laws_mu_in_balance(self):
        run, pile = tiny_pile(1, FALL_0)
        s, rows = summary(run), read_series(run)
        self.assertNotEqual(s["hash"], summary(tiny_pile(1)[0])["hash"])
        # Two settle segments: 0, the fall at mu = 0, ended by rest or by its cap of 3000 steps
        # (the first row of segment 1 is the first sample after: at most step 3005 at
        # sample_every = 5), then 1 at mu = 0.5, ended by the rest criterion of SPEC 3 (E_k <
        # 1e-8 for 1000 consecutive steps) before its cap.
        segments = [r["segment"] for r in rows]
        self.assertEqual(sorted(set(segments)), [0, 1])
        first = rows[segments.index(1)]["step"]
        self.assertLessEqual(first, 3005)
        self.assertGreater(first, 1000)  # the fall's own rest needs 1000 calm steps at least
        self.assertLess(rows[-1]["step"], 6000)
        self.assertLess(rows[-1]["ek"], 1e-8)
        self.assertLess(s["max_overlap"], 1e-3)  # SPEC 2.3, in mean diameters
        force, torque, c = grain_balance(pile)
        # The final contacts carry the law's mu, not the fall's, and obey its Coulomb cone
        # (exact projection, to rounding).
        np.testing.assert_array_equal(c["mu"], 0.5)
        self.assertTrue(np.all(np.abs(c["rt"]) <= 0.5 * c["rn"] * (1 + 1e-12)))
        # At rest each grain's net impulse is its m dv, which the solver leaves below 16.666 tol
        # of the typical |W R| ~ g h (QM/16, the bound of tests/solver/pile_test.cpp).
        self.assertLess(force, 16.666 * TOL)
        self.assertLess(torque, 16.666 * TOL)


class Tilt(unittest.TestCase):
    def test_avalanche_found_with_repose_below_avalanche_angle(self):
        _, pile = tiny_pile(1, SMALL)
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp, pile, [('preset = "cycle"', 'preset = "tilt"'),
                                              ("rate = 0.01", "rate = 0.02"), *SMALL])
            unjam("run", config, "-o", f"{tmp}/tilt", "-q")
            s = summary(f"{tmp}/tilt")
        print(f"\ntiny tilt: theta_a = {s['theta_a']:.2f}, theta_r = {s['theta_r']:.2f}")
        # A real avalanche, before the 60° at which the search gives up. The tiny piles' θ_a
        # spreads widely: 18–45° over seeds 1–12 at f7e93b6, 26–48° with the check after 5
        # sweeps (the same pile: 27.6°, then 40.8°).
        self.assertTrue(5 < s["theta_r"] < s["theta_a"] < 55, s)


class OnsetRule(unittest.TestCase):
    def test_summary_names_the_only_rule_that_can_fire(self):
        # avalanche_energy = 1e9 m g d: no flow of these grains reaches it (it would take
        # speeds of ~4e4 sqrt(g d)), so the onset must be the displacement rule's; the summary
        # says so, with the E_k it had then, below that threshold.
        _, pile = tiny_pile(1, SMALL)
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp, pile, [('preset = "cycle"', 'preset = "tilt"'),
                                              ("rate = 0.01", "rate = 0.02"),
                                              ("[measure]\n",
                                               "[detector]\navalanche_energy = 1e9\n[measure]\n"),
                                              *SMALL])
            unjam("run", config, "-o", f"{tmp}/tilt", "-q")
            s = summary(f"{tmp}/tilt")
        self.assertTrue(math.isfinite(s["theta_a"]), s)
        self.assertEqual(s["onset_rule"], "displacement")
        self.assertTrue(0 <= s["onset_ek"] < 1e9, s)


class UnconvergedProblems(unittest.TestCase):
    def test_first_unconverged_steps_keep_their_problem_and_change_no_result(self):
        # Two sweeps at tol 1e-12 converge no step (the warm-started steps of this pile need
        # tens of sweeps at 1e-4), so steps 1, 2, 3 are the first three unconverged ones. Keeping their
        # problems must not change a bit of any result: the copy is taken before the solve.
        _, pile = tiny_pile(1)
        subs = [("[measure]\n", "[solver]\ncheck_every = 1\nmax_sweeps = 2\ntol = 1e-12\n[measure]\n"),
                ("cycles = 2", "cycles = 1")]
        with tempfile.TemporaryDirectory() as tmp:
            plain = write_config(tmp, pile, subs, name="plain.toml")
            kept = write_config(tmp, pile, subs + [("[output]\n",
                                                    "[output]\nunconverged_problems = 3\n")],
                                name="kept.toml")
            unjam("run", plain, "-o", f"{tmp}/plain", "-q")
            unjam("run", kept, "-o", f"{tmp}/kept", "-q")
            files = output_files(f"{tmp}/kept")
            problems = sorted(k for k in files if k.startswith("problems/"))
            self.assertEqual(problems, [f"problems/step{k:09d}.h5" for k in (1, 2, 3)])
            plain_files = output_files(f"{tmp}/plain")
            differ = sorted(k for k in set(files) | set(plain_files)
                            if files.get(k) != plain_files.get(k))
            # The configurations differ in that key, and so does the marker that records the
            # configuration's hash; every result is the same.
            self.assertEqual(differ, sorted([".unjam-dir", "config.toml"] + problems))
            with h5py.File(pathlib.Path(tmp) / "kept" / problems[0]) as f:
                self.assertEqual(f.attrs["format"], b"unjam-contact-problem"
                                 if isinstance(f.attrs["format"], bytes) else
                                 "unjam-contact-problem")
                self.assertEqual(len(f["bodies/vx"]), 80 + 3)  # the disks and the three walls
            log = (pathlib.Path(tmp) / "kept" / "log.txt").read_text()
        self.assertIn("step 1: solver not converged after 2 sweeps (norms / tol: QuadDV ", log)
        self.assertIn("MaxmDVR ", log)
        self.assertIn("; its contact problem: problems/step000000001.h5", log)


class CycleSchedule(unittest.TestCase):
    def test_theta_g_branch_and_cycle_follow_the_schedule_row_by_row(self):
        _, pile = tiny_pile(1)
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp, pile)
            unjam("run", config, "-o", f"{tmp}/cycle", "-q")
            rows = read_series(f"{tmp}/cycle")
        rate, rev = 0.01, 3.0
        up = round(rev / rate)  # 300 steps 0 -> 3, then legs of 600 steps
        self.assertEqual(rows[-1]["step"], up + 4 * 2 * up)
        for r in rows[1:]:
            s = int(r["step"])
            if s <= up:
                theta, segment, cycle, loading = rate * s, 0, 0, True
            else:
                leg, j = divmod(s - up - 1, 2 * up)
                j += 1
                theta = rev - rate * j if leg % 2 == 0 else -rev + rate * j
                segment, cycle = 1 + leg, 1 + leg // 2
                loading = abs(theta) > abs(theta + (rate if leg % 2 == 0 else -rate))
            with self.subTest(step=s):
                self.assertAlmostEqual(r["theta_g"], theta, delta=1e-9)
                self.assertEqual(r["segment"], segment)
                self.assertEqual(r["cycle"], cycle)
                self.assertEqual(r["branch"], 1 if loading else -1)


class BadInput(unittest.TestCase):
    def test_misspelt_key_is_one_line_naming_file_line_and_key(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = pathlib.Path(tmp) / "bad.toml"
            config.write_text("[solver]\ntlo = 1e-4\n")
            p = unjam("run", config, "-o", f"{tmp}/run", check=False)
            self.assertEqual(p.returncode, 2)
            lines = p.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, p.stderr)
            self.assertTrue(lines[0].startswith(f"error: {config}:2: solver.tlo: "), lines[0])
            self.assertIn("'tol'", lines[0])
            self.assertFalse(pathlib.Path(f"{tmp}/run").exists())

    def test_existing_run_directory_is_never_overwritten(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = pathlib.Path(tmp) / "run"
            run.mkdir()
            (run / "precious.txt").write_text("keep me")
            p = unjam("run", write_config(tmp), "-o", run, check=False)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("--force", p.stderr)
            self.assertEqual(sorted(x.name for x in run.iterdir()), ["precious.txt"])


if __name__ == "__main__":
    unittest.main()
