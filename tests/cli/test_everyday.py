"""Everyday use (issue 12): progress lines of a batch run and their log, the run's events in
log.txt, ensembles of any protocol (cycle14, relax05h50, a [[protocol]] of segments), the
ensemble's progress and `unjam inspect` of an ensemble directory."""
import json
import os
import pathlib
import re
import tempfile
import time
import unittest

from unjam_cli import SMALL, UNJAM, read_series, tiny_pile, unjam, write_config

PROGRESS = re.compile(r"step (\d+)/(\d+) \((\d+\.\d)%\) θg ([+-]\d+\.\d+)° (\d+) steps/s "
                      r"ETA (\S+( \S+)*?) sweeps/step")


def summary(run_dir):
    return json.loads((pathlib.Path(run_dir) / "summary.json").read_text())


class BatchProgress(unittest.TestCase):
    """A run whose stderr is a pipe (not a terminal) prints a progress line every
    progress_seconds, and the same lines go to log.txt."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        _, pile = tiny_pile(1)
        config = write_config(cls.tmp.name, pile,
                              [("progress_seconds = 60.0", "progress_seconds = 0.05")])
        cls.run_dir = pathlib.Path(cls.tmp.name) / "cycle"
        cls.p = unjam("run", config, "-o", cls.run_dir)
        cls.lines = [m for m in map(PROGRESS.search, cls.p.stderr.splitlines()) if m]
        cls.log = (cls.run_dir / "log.txt").read_text()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_lines_with_step_of_total_and_eta(self):
        self.assertGreaterEqual(len(self.lines), 2, self.p.stderr)
        # the tiny cycle from a pile file: 0 -> 3° -> -3° -> 3° twice at 0.01°/step
        total = round((3 + 2 * (6 + 6)) / 0.01)
        steps = [int(m.group(1)) for m in self.lines]
        self.assertEqual(steps, sorted(steps))
        for m in self.lines:
            step = int(m.group(1))
            self.assertEqual(int(m.group(2)), total)
            self.assertAlmostEqual(float(m.group(3)), 100 * step / total, delta=0.051)
            self.assertLessEqual(abs(float(m.group(4))), 3.0 + 1e-9)
            self.assertRegex(m.group(6), r"^(\?|\d+ s|\d+ min \d\d s|\d+ h \d\d min)$")

    def test_the_same_lines_in_the_log(self):
        for m in self.lines:
            self.assertIn(m.group(0), self.log)

    def test_checkpoints_and_segments_are_events_of_the_log(self):
        segments = re.findall(r"segment (\d+)/(\d+) begins at step (\d+)", self.log)
        # five rotations: 0 -> 3, then -3, 3, -3, 3; each begins where the last ended
        self.assertEqual([int(s[0]) for s in segments], [1, 2, 3, 4, 5])
        self.assertEqual([int(s[2]) for s in segments], [0, 300, 900, 1500, 2100])
        checkpoints = [int(s) for s in re.findall(r"checkpoint at step (\d+)", self.log)]
        self.assertGreaterEqual(len(checkpoints), 1)
        self.assertEqual(checkpoints[-1], summary(self.run_dir)["steps"])  # the final one


class TerminalStatusLine(unittest.TestCase):
    def test_the_status_line_fits_a_narrow_terminal(self):
        import fcntl, pty, struct, subprocess, termios
        _, pile = tiny_pile(1)
        with tempfile.TemporaryDirectory() as tmp:
            # The status line is redrawn every 0.5 s: the tiny cycles at 0.01°/step end in
            # about 0.6 s and may show none; at 0.002°/step they take about 2.5 s here.
            config = write_config(tmp, pile, [("rate = 0.01", "rate = 0.002")])
            master, slave = pty.openpty()
            fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 50, 0, 0))
            proc = subprocess.Popen([UNJAM, "run", config, "-o", f"{tmp}/r"], stdin=slave,
                                    stdout=subprocess.DEVNULL, stderr=slave)
            os.close(slave)
            out = b""
            while True:
                try:
                    chunk = os.read(master, 4096)
                except OSError:  # the child closed its end
                    break
                if not chunk:
                    break
                out += chunk
            proc.wait()
            os.close(master)
        self.assertEqual(proc.returncode, 0)
        text = out.decode()
        shown = [p.replace("\x1b[K", "") for p in text.split("\r") if "step " in p]
        self.assertTrue(shown, text)
        for line in shown:  # a 50-column terminal: at most 49 characters, no wrap
            self.assertLessEqual(len(line.rstrip("\n")), 49, line)
            self.assertRegex(line, r"step \d+/\d+")


class Events(unittest.TestCase):
    def test_deposition_settled_with_the_summarys_figures(self):
        run, _ = tiny_pile(1)
        log, s = (run / "log.txt").read_text(), summary(run)
        m = re.search(r"deposition settled at step (\d+): C = (\S+), Z = (\S+), "
                      r"thickness = (\S+) d", log)
        self.assertIsNotNone(m, log)
        self.assertEqual(int(m.group(1)), s["steps"])
        self.assertAlmostEqual(float(m.group(2)), s["solid_fraction"], delta=5e-5)
        self.assertAlmostEqual(float(m.group(3)), s["coordination"], delta=5e-4)
        self.assertAlmostEqual(float(m.group(4)), s["thickness"], delta=5e-3)

    def test_avalanche_onset_with_its_rule_and_rest_with_theta_r(self):
        _, pile = tiny_pile(1, SMALL)
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp, pile, [('preset = "cycle"', 'preset = "tilt"'),
                                              ("rate = 0.01", "rate = 0.02"), *SMALL])
            unjam("run", config, "-o", f"{tmp}/tilt", "-q")
            log, s = pathlib.Path(f"{tmp}/tilt/log.txt").read_text(), summary(f"{tmp}/tilt")
        onset = re.findall(r"avalanche onset at step \d+: θ_a = (\S+)°, rule: (E_k > "
                           r"avalanche_energy|median surface displacement)[^,]*, E_k = (\S+) ",
                           log)
        self.assertTrue(onset, log)
        self.assertAlmostEqual(float(onset[-1][0]), s["theta_a"], delta=5e-5)
        if onset[-1][1].startswith("E_k"):  # the energy rule: E_k above its threshold 1e-2
            self.assertGreater(float(onset[-1][2]), 1e-2)
        # the summary records the same onset: its rule and E_k (the log prints 6 digits)
        self.assertEqual(s["onset_rule"],
                         "energy" if onset[-1][1].startswith("E_k") else "displacement")
        self.assertAlmostEqual(s["onset_ek"] / float(onset[-1][2]), 1.0, delta=1e-5)
        rest = re.search(r"rest at step \d+ \(θg \S+\): θ_r = (\S+)°", log)
        self.assertIsNotNone(rest, log)
        self.assertAlmostEqual(float(rest.group(1)), s["theta_r"], delta=5e-5)
        # each rearrangement of the log is one of the summary's
        self.assertEqual(log.count("rearrangement at step"), s["rearrangements"])


ENSEMBLE = """base = "{base}"
piles = 2
master_seed = 3
protocols = ["cycle14", "relax05h50", "ramp"]

[[protocol]]
name = "ramp"
segments = [{{kind = "rotate", target = 4.0, rate = 0.1}}, {{kind = "hold", steps = 30}}]
"""


class AnyProtocol(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = pathlib.Path(cls.tmp.name)
        base = write_config(root, subs=[("rate = 0.01", "rate = 0.1"),
                                        ("progress_seconds = 60.0", "progress_seconds = 0.2")],
                            name="base.toml")
        spec = root / "ens.toml"
        spec.write_text(ENSEMBLE.format(base=base))
        cls.dir = root / "ens"
        cls.p = unjam("ensemble", spec, "-o", cls.dir, "--jobs", "2")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def series(self, protocol, pile=0):
        return read_series(self.dir / "runs" / protocol / f"pile{pile:03d}")

    def test_cycle14_goes_between_plus_and_minus_14(self):
        for pile in (0, 1):
            theta = [r["theta_g"] for r in self.series("cycle14", pile)]
            self.assertAlmostEqual(max(theta), 14.0, delta=1e-9)
            self.assertAlmostEqual(min(theta), -14.0, delta=1e-9)
            # 0 -> 14, then two cycles of 28° down and 28° up, at 0.1°/step
            self.assertEqual(summary(self.dir / "runs" / "cycle14" / f"pile{pile:03d}")["steps"],
                             round((14 + 2 * 56) / 0.1))

    def test_relax05h50_holds_50_steps_at_5(self):
        rows = self.series("relax05h50")
        self.assertAlmostEqual(rows[-1]["theta_g"], 5.0, delta=1e-9)
        self.assertEqual(int(rows[-1]["step"]), round(5.0 / 0.1) + 50)

    def test_custom_segments(self):
        rows = self.series("ramp")
        self.assertAlmostEqual(rows[-1]["theta_g"], 4.0, delta=1e-9)
        self.assertEqual(int(rows[-1]["step"]), round(4.0 / 0.1) + 30)

    def test_progress_counts_every_run_once(self):
        done = [int(n) for n in re.findall(r"^\[(\d+)/8\] \S+ complete$", self.p.stderr, re.M)]
        self.assertEqual(done, list(range(1, 9)), self.p.stderr)  # 2 piles x (deposit + 3)
        log = (self.dir / "log.txt").read_text()
        self.assertEqual(len(re.findall(r"\[\d+/8\] \S+ complete", log)), 8)

    def test_inspect_lists_every_run_and_its_state(self):
        out = unjam("inspect", self.dir).stdout
        self.assertIn("runs        8 of 8 complete, 0 running, 0 interrupted, 0 pending", out)
        index = json.loads((self.dir / "ensemble.json").read_text())["runs"]
        for run in index:
            line = next(l for l in out.splitlines() if l.startswith(run["name"] + " "))
            self.assertEqual(line.split()[1], "complete", line)
            self.assertEqual(int(line.split()[2]), summary(self.dir / run["dir"])["steps"])

    def test_inspect_of_an_unfinished_ensemble(self):
        copy = pathlib.Path(self.tmp.name) / "unfinished"
        os.system(f"cp -r '{self.dir}' '{copy}'")
        (copy / "runs" / "ramp" / "pile001" / "summary.json").unlink()
        old = time.time() - 3600
        os.utime(copy / "runs" / "ramp" / "pile001" / "log.txt", (old, old))
        os.system(f"rm -r '{copy}/runs/cycle14/pile001'")
        out = unjam("inspect", copy).stdout
        self.assertIn("runs        6 of 8 complete, 0 running, 1 interrupted, 1 pending", out)
        line = next(l for l in out.splitlines() if l.startswith("ramp_pile001 "))
        self.assertRegex(line, r"^ramp_pile001 +interrupted \d+%")
        line = next(l for l in out.splitlines() if l.startswith("cycle14_pile001 "))
        self.assertEqual(line.split()[1], "pending")


class ProtocolListErrors(unittest.TestCase):
    def test_an_empty_list_is_an_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            spec = pathlib.Path(tmp) / "e.toml"
            spec.write_text('piles = 1\nprotocols = []\n')
            p = unjam("ensemble", spec, "-o", f"{tmp}/e", check=False)
            self.assertEqual(p.returncode, 2)
            self.assertIn(f"{spec}:2: protocols: is empty", p.stderr)
            self.assertFalse(os.path.exists(f"{tmp}/e"))


if __name__ == "__main__":
    unittest.main()
