"""Continuing from a snapshot (issue 11): keeps theta_g, step, time, velocities and the warm-start
impulses, and goes on bit for bit as the uninterrupted run; a new protocol from a snapshot is
an explicit choice (pile.start), never a silent one."""
import pathlib
import unittest

from engine_support import (engine, pile, read_series, snapshot_hashes, summary, tilt_config,
                            tmpdir, unjam)


class PythonContinuation(unittest.TestCase):
    def test_save_load_continue_equals_straight_through(self):
        straight = engine.load(pile())
        straight.start_new_protocol()
        hashes = []
        for k in range(1, 41):
            straight.tilt_deg = 0.05 * k
            straight.step(1)
            hashes.append(straight.hash())
        w = engine.load(pile())
        w.start_new_protocol()
        with tmpdir() as tmp:
            for k in range(1, 21):
                w.tilt_deg = 0.05 * k
                w.step(1)
            w.save(f"{tmp}/mid.h5")
            v = engine.load(f"{tmp}/mid.h5")
        self.assertEqual((v.step_count, v.time, v.tilt_deg), (w.step_count, w.time, w.tilt_deg))
        self.assertGreater(len(v.contacts["rn"]), 0)
        self.assertEqual(list(v.contacts["rn"]), list(w.contacts["rn"]))  # the warm start
        for k in range(21, 41):
            v.tilt_deg = 0.05 * k
            v.step(1)
            self.assertEqual(v.hash(), hashes[k - 1], f"step {k}")


class CliContinuation(unittest.TestCase):
    def test_continue_from_a_runs_snapshot_equals_the_uninterrupted_run(self):
        with tmpdir() as tmp:
            config = tilt_config(tmp, pile(), rate=0.02, theta_max=1.2, snapshot_every=25)
            unjam("run", config, "-o", f"{tmp}/a", "-q")
            snap = pathlib.Path(f"{tmp}/a/snapshots/step000000025.h5")
            cont = tilt_config(tmp, snap, extra='start = "continue"', rate=0.02, theta_max=1.2,
                               snapshot_every=25, name="cont.toml")
            unjam("run", cont, "-o", f"{tmp}/b", "-q")
            self.assertEqual(summary(f"{tmp}/b")["hash"], summary(f"{tmp}/a")["hash"])
            a, b = snapshot_hashes(f"{tmp}/a"), snapshot_hashes(f"{tmp}/b")
            self.assertEqual(min(b), 25)
            for step, h in b.items():
                self.assertEqual(h, a[step], f"step {step}")
            # The series rows after the snapshot (observables, eps_v against the run's V0,
            # labels, solver statistics) are the same text.
            rows_a = (pathlib.Path(f"{tmp}/a/series.csv").read_text().splitlines())
            rows_b = (pathlib.Path(f"{tmp}/b/series.csv").read_text().splitlines())
            self.assertEqual(rows_a[0], rows_b[0])
            self.assertEqual(rows_b[2:], rows_a[2 + 25:])
            # The first row is the state at the start, written without that step's solver
            # statistics (sweeps, open, stick, slide are 0 there): the rest is the same text.
            names = rows_a[0].split(",")
            solver = {names.index(n) for n in ("sweeps", "open", "stick", "slide")}
            first_a, first_b = rows_a[1 + 25].split(","), rows_b[1].split(",")
            self.assertEqual([v for k, v in enumerate(first_b) if k not in solver],
                             [v for k, v in enumerate(first_a) if k not in solver])
            self.assertEqual(read_series(f"{tmp}/b")[0]["step"], 25)

    def test_snapshot_without_start_is_refused_and_new_is_explicit(self):
        with tmpdir() as tmp:
            config = tilt_config(tmp, pile(), rate=0.05, theta_max=0.5, snapshot_every=5)
            unjam("run", config, "-o", f"{tmp}/a", "-q")
            snap = f"{tmp}/a/snapshots/step000000005.h5"
            silent = tilt_config(tmp, snap, name="silent.toml")
            p = unjam("run", silent, "-o", f"{tmp}/b", "-q", check=False)
            self.assertEqual(p.returncode, 2)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
            self.assertIn("pile.start", p.stderr)
            self.assertFalse(pathlib.Path(f"{tmp}/b").exists())
            new = tilt_config(tmp, snap, extra='start = "new"', rate=0.05, theta_max=0.5,
                              snapshot_every=5, name="new.toml")
            unjam("run", new, "-o", f"{tmp}/c", "-q")
            first = read_series(f"{tmp}/c")[0]
            self.assertEqual((first["step"], first["theta_g"]), (0, 0))

    def test_python_saved_world_continues_with_its_clock(self):
        with tmpdir() as tmp:
            w = engine.load(pile())
            w.start_new_protocol()
            w.tilt_deg = 0.3
            w.step(5)
            w.save(f"{tmp}/w.h5")
            cont = tilt_config(tmp, f"{tmp}/w.h5", extra='start = "continue"', rate=0.05,
                               theta_max=0.6, snapshot_every=0)
            unjam("run", cont, "-o", f"{tmp}/r", "-q")
            first = read_series(f"{tmp}/r")[0]
            self.assertEqual((first["step"], first["theta_g"]), (5, 0.3))


if __name__ == "__main__":
    unittest.main()
