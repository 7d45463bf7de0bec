"""Interrupted runs (issue 3): killed with SIGKILL at random moments, stopped by SIGTERM, or
with a truncated newest checkpoint, a resumed run ends with the same bytes as an uninterrupted
one (every output but the log, the wall-clock timings and the checkpoints themselves)."""
import json
import os
import pathlib
import random
import signal
import subprocess
import tempfile
import time
import unittest

from unjam_cli import UNJAM, output_files, tiny_pile, unjam, write_config

from unjam.io import load_snapshot

RESUMABLE = 75


def start(*args):
    return subprocess.Popen([UNJAM, *map(str, args), "-q"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)


def wait_for_two_checkpoints(proc, run, timeout=60):
    """Waits until the run has written both checkpoint generations (it checkpoints every 30 ms),
    so a signal then lands mid-run whatever the machine's load."""
    deadline = time.monotonic() + timeout
    while not (run / "checkpoint" / "checkpoint.1").exists():
        if proc.poll() is not None or time.monotonic() > deadline:
            raise AssertionError("the run ended before its second checkpoint: make it longer")
        time.sleep(0.01)


class Resume(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        _, pile = tiny_pile(1)
        # Slower than the schedule test (0.001 deg/step, 27 000 steps): long enough to be
        # interrupted several times.
        cls.config = write_config(cls.tmp.name, pile, [("rate = 0.01", "rate = 0.001")])
        cls.reference = pathlib.Path(cls.tmp.name) / "reference"
        t0 = time.monotonic()
        unjam("run", cls.config, "-o", cls.reference, "-q")
        cls.duration = time.monotonic() - t0
        cls.expected = output_files(cls.reference)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assert_same_as_reference(self, run):
        got = output_files(run)
        self.assertEqual(sorted(got), sorted(self.expected))
        for name in self.expected:
            self.assertEqual(got[name], self.expected[name], name)

    def test_killed_at_random_moments_resumes_to_the_same_bytes(self):
        run = pathlib.Path(self.tmp.name) / "killed"
        rng = random.Random(20261213)
        proc = start("run", self.config, "-o", run)
        kills = 0
        for _ in range(4):
            time.sleep(rng.uniform(0.1, 0.8) * self.duration)
            if proc.poll() is not None:
                break
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            kills += 1
            proc = start("resume", run)
        self.assertEqual(proc.wait(), 0)
        self.assertGreater(kills, 0, "the run ended before any kill: make it longer")
        self.assert_same_as_reference(run)
        # The snapshots compared bit for bit hold the contacts' accumulated slips: the last one
        # has slid contacts (a tilted pile), so the restored slips are not trivially zero.
        last = sorted((run / "snapshots").glob("*.h5"))[-1]
        self.assertGreater(load_snapshot(last).contacts["slip"].sum(), 0.0, last.name)

    def terminate_mid_run(self, name):
        """Starts the run `name` and stops it with SIGTERM after its second checkpoint."""
        run = pathlib.Path(self.tmp.name) / name
        proc = start("run", self.config, "-o", run)
        wait_for_two_checkpoints(proc, run)
        proc.send_signal(signal.SIGTERM)
        self.assertEqual(proc.wait(), RESUMABLE)
        return run

    def test_sigterm_checkpoints_and_exits_resumable(self):
        run = self.terminate_mid_run("terminated")
        self.assertFalse((run / "summary.json").exists())
        self.assertTrue(list((run / "checkpoint").glob("checkpoint.*")))
        unjam("resume", run, "-q")
        self.assert_same_as_reference(run)

    def test_truncated_newest_checkpoint_falls_back_to_the_older(self):
        run = self.terminate_mid_run("truncated")
        files = list((run / "checkpoint").glob("checkpoint.*"))
        self.assertEqual(len(files), 2, "two generations expected")
        # The newest is the one with the larger sequence number (bytes 16..23, little-endian).
        newest = max(files, key=lambda p: int.from_bytes(p.read_bytes()[16:24], "little"))
        data = newest.read_bytes()
        newest.write_bytes(data[: len(data) // 2])
        unjam("resume", run, "-q")
        self.assertIn("warn", (run / "log.txt").read_text())
        self.assert_same_as_reference(run)

    def test_resume_of_a_complete_run_changes_nothing(self):
        before = output_files(self.reference)
        p = unjam("resume", self.reference)
        self.assertIn("already complete", p.stderr)
        self.assertEqual(output_files(self.reference), before)


if __name__ == "__main__":
    unittest.main()
