"""Each call of the engine against the program of the same build (issue 11): same hashes, same
observables, same solver statistics; the paper's tilt as a Python loop, bit for bit."""
import math
import pathlib
import unittest

import numpy as np

from engine_support import (engine, pile, read_series, snapshot_hashes, summary, tilt_config,
                            tmpdir, unjam)


class Load(unittest.TestCase):
    def test_load_gives_the_programs_state_hash(self):
        w = engine.load(pile())
        self.assertEqual(f"{w.hash():016x}", summary(pathlib.Path(pile()).parent)["hash"])
        self.assertEqual(w.n_disks, 80)
        self.assertEqual(w.tilt_deg, 0.0)

    def test_arrays_are_copies_with_the_documented_names(self):
        w = engine.load(pile())
        d = w.disks
        self.assertEqual(sorted(d), sorted(["x", "y", "phi", "vx", "vy", "w", "r", "m", "inv_m",
                                            "inv_i"]))
        d["x"][:] = 0  # a copy: the world is unchanged
        self.assertGreater(w.disks["x"].min(), 0)
        c = w.contacts
        for name in ("a", "b", "nx", "ny", "rn", "rt", "status", "N", "T", "mobilisation"):
            self.assertEqual(len(c[name]), len(c["a"]), name)
        np.testing.assert_array_equal(c["N"], c["rn"] / w.h)
        self.assertTrue(np.all(c["b"] < w.n_disks))  # b is always a disk; a a disk or a wall

    def test_save_and_load_round_trip_bit_for_bit(self):
        w = engine.load(pile())
        w.step(3)
        with tmpdir() as tmp:
            w.save(f"{tmp}/s.h5")
            self.assertEqual(engine.load(f"{tmp}/s.h5").hash(), w.hash())

    def test_from_arrays_equals_the_loaded_pile(self):
        w = engine.load(pile())
        d = w.disks
        v = engine.World.from_arrays(d["x"], d["y"], d["r"], w.box_length, vx=d["vx"],
                                     vy=d["vy"], w=d["w"], phi=d["phi"], m=d["m"])
        # m = rho pi r^2 and 1/I as Disks::add computes them: the arrays are bit-identical (the
        # contacts, and so the warm start, are not in the arrays).
        for name in d:
            np.testing.assert_array_equal(v.disks[name], d[name], name)


class Measure(unittest.TestCase):
    def test_measure_equals_unjam_measure(self):
        p = unjam("measure", "--csv", pile())
        names, values = (line.split(",") for line in p.stdout.splitlines())
        ours = engine.measure(engine.load(pile()))
        self.assertEqual(list(ours), names)
        self.assertEqual(engine.column_names(), names)
        for name, text in zip(names, values):
            want = float(text)
            if math.isnan(want):
                self.assertTrue(math.isnan(ours[name]), name)
            else:
                self.assertEqual(ours[name], want, name)


class Step(unittest.TestCase):
    def test_python_tilt_loop_equals_the_cli_tilt_step_for_step(self):
        with tmpdir() as tmp:
            config = tilt_config(tmp, pile(), rate=0.02, theta_max=1.0, snapshot_every=1)
            unjam("run", config, "-o", f"{tmp}/cli", "-q")
            cli = snapshot_hashes(f"{tmp}/cli")
            series = read_series(f"{tmp}/cli")
            cfg = engine.Config.load(f"{tmp}/cli/config.toml")
            w = engine.load(pile())
            w.start_new_protocol()  # what pile.start = "new" (auto, for a pile) does
            self.assertEqual(w.hash(), cli[0])
            last = max(cli)
            self.assertGreater(last, 40)
            rows = {int(r["step"]): r for r in series}
            for k in range(1, last + 1):
                w.tilt_deg = 0.0 + 0.02 * k  # ProtocolRunner::next_angle: start + rate * k
                stats = w.step(1, cfg)
                self.assertEqual(w.hash(), cli[k], f"step {k}")
                row = rows[k]
                self.assertEqual(stats["sweeps"][0], row["sweeps"], f"step {k}")
                self.assertEqual(float(stats["converged"][0]), row["converged"])
                self.assertEqual(stats["open"][0] + stats["stick"][0] + stats["slide"][0],
                                 row["open"] + row["stick"] + row["slide"])
                self.assertEqual(stats["stick"][0], row["stick"])
            self.assertEqual(f"{w.hash():016x}", summary(f"{tmp}/cli")["hash"])

    def test_step_n_equals_n_steps_and_reports_each(self):
        a, b = engine.load(pile()), engine.load(pile())
        stats = a.step(7)
        for _ in range(7):
            b.step(1)
        self.assertEqual(a.hash(), b.hash())
        self.assertEqual(list(stats["step"]), list(range(b.step_count - 6, b.step_count + 1)))
        for name in ("sweeps", "converged", "contacts", "warm_started", "max_overlap", "open",
                     "stick", "slide", "seconds"):
            self.assertEqual(len(stats[name]), 7, name)
        self.assertTrue(stats["converged"].all())
        self.assertAlmostEqual(a.time - engine.load(pile()).time, 7 * 2e-4, places=15)

    def test_config_forms_agree(self):
        a, b, c = engine.load(pile()), engine.load(pile()), engine.load(pile())
        a.step(3)
        b.step(3, "paper")
        c.step(3, engine.Config())
        self.assertEqual(a.hash(), b.hash())
        self.assertEqual(a.hash(), c.hash())
        q = engine.Config.preset("quick")
        self.assertEqual(q.rate, 0.001)  # the paper's: the quick preset differs in N and L only
        slippery = engine.Config()
        slippery.mu_grain = 0.1
        d = engine.load(pile())
        d.step(3, slippery)
        self.assertNotEqual(d.hash(), a.hash())

    def test_run_equals_the_cli_run(self):
        with tmpdir() as tmp:
            config = tilt_config(tmp, pile(), rate=0.05, theta_max=0.5, snapshot_every=0)
            unjam("run", config, "-o", f"{tmp}/cli", "-q")
            out = engine.run(engine.Config.load(config), f"{tmp}/py")
            self.assertEqual(out["status"], "complete")
            self.assertEqual(f"{out['hash']:016x}", summary(f"{tmp}/cli")["hash"])
            self.assertEqual(pathlib.Path(f"{tmp}/py/series.csv").read_bytes(),
                             pathlib.Path(f"{tmp}/cli/series.csv").read_bytes())
            self.assertEqual(engine.run(config, f"{tmp}/py", resume=True)["status"],
                             "already_complete")


class BadInput(unittest.TestCase):
    def check(self, fragment, *args, **kwargs):
        with self.assertRaises(ValueError) as cm:
            engine.World.from_arrays(*args, **kwargs)
        message = str(cm.exception)
        self.assertNotIn("\n", message)
        self.assertIn(fragment, message)

    def test_bad_arrays_are_rejected_with_one_line(self):
        x, y, r = [0.002, 0.004], [0.001, 0.001], [0.001, 0.001]
        self.check("not finite", [0.002, math.nan], y, r, 0.01)
        self.check("radius -0.001 m is not > 0", x, y, [0.001, -0.001], 0.01)
        self.check("radius 0 m is not > 0", x, y, [0.001, 0.0], 0.01)
        self.check("y has 1 values for 2 disks", x, [0.001], r, 0.01)
        self.check("vx has 3 values for 2 disks", x, y, r, 0.01, vx=[0, 0, 0])
        self.check("1-D", [[0.002, 0.004]], y, r, 0.01)
        self.check("not inside the box", x, y, r, 0.0045)
        self.check("box length -1 m is not > 0", x, y, r, -1.0)
        self.check("mass -1 kg/m is not > 0", x, y, r, 0.01, m=[1.0, -1.0])
        self.check("density 0 kg/m^3 is not > 0", x, y, r, 0.01, density=0.0)
        self.check("no disks", [], [], [], 0.01)
        self.check("not an array of numbers", ["a", "b"], y, r, 0.01)

    def test_bad_config_is_a_one_line_value_error(self):
        with self.assertRaises(ValueError) as cm:
            engine.Config.parse("[solver]\ntol = -1\n", "x.toml")
        self.assertIn("x.toml:2: solver.tol", str(cm.exception))
        with self.assertRaises(ValueError):
            engine.load(pile()).step(1, "no-such-preset-or-file.toml")


if __name__ == "__main__":
    unittest.main()
