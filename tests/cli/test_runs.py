"""Runs as a user starts them (issue 3): deposition, tilt, the cycle schedule, bad input."""
import json
import math
import pathlib
import tempfile
import unittest

from unjam_cli import SMALL, read_series, tiny_pile, unjam, write_config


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


class Tilt(unittest.TestCase):
    def test_avalanche_found_with_repose_below_avalanche_angle(self):
        _, pile = tiny_pile(1, SMALL)
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp, pile, [('preset = "cycle"', 'preset = "tilt"'),
                                              ("rate = 0.01", "rate = 0.02"), *SMALL])
            unjam("run", config, "-o", f"{tmp}/tilt", "-q")
            s = summary(f"{tmp}/tilt")
        print(f"\ntiny tilt: theta_a = {s['theta_a']:.2f}, theta_r = {s['theta_r']:.2f}")
        self.assertTrue(5 < s["theta_r"] < s["theta_a"] < 40, s)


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
