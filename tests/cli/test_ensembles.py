"""Ensembles and the reproduction (issue 5): a run's bytes do not depend on --jobs, on MPI ranks
or on interruptions; `reproduce` draws every figure and fills every row of the table."""
import csv
import json
import os
import pathlib
import random
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from unjam_cli import UNJAM, output_files, unjam, write_config

MPIRUN = shutil.which("mpirun")
# Open MPI refuses root unless told; CI and these machines run as root.
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")


def ensemble_outputs(directory):
    """Every run's output files, by run directory, and the aggregate tables."""
    root = pathlib.Path(directory)
    runs = json.loads((root / "ensemble.json").read_text())["runs"]
    files = {r["dir"]: output_files(root / r["dir"]) for r in runs}
    files["aggregate"] = {p.name: p.read_bytes() for p in sorted((root / "aggregate").glob("*.csv"))}
    return files


def child_pids(parent):
    """The processes whose parent is `parent` (from /proc)."""
    children = []
    for stat in pathlib.Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue  # the process ended while we looked
        if int(fields[1]) == parent:
            children.append(int(stat.parent.name))
    return children


def cmdline(pid):
    """The command line of process `pid`, arguments joined by spaces ("" once it has ended)."""
    try:
        raw = (pathlib.Path("/proc") / str(pid) / "cmdline").read_bytes()
    except OSError:
        return ""
    return raw.replace(b"\0", b" ").decode()


class Ensembles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = pathlib.Path(cls.tmp.name)
        base = write_config(root, subs=[("rate = 0.01", "rate = 0.05")], name="base.toml")
        cls.spec = root / "ensemble.toml"
        cls.spec.write_text(f'base = "{base}"\npiles = 3\nmaster_seed = 5\n'
                            'protocols = ["tilt", "cycle10"]\n')
        unjam("ensemble", cls.spec, "-o", root / "jobs1", "--jobs", "1")
        cls.reference = ensemble_outputs(root / "jobs1")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assert_same(self, directory):
        got = ensemble_outputs(directory)
        self.assertEqual(sorted(got), sorted(self.reference))
        for run, files in self.reference.items():
            self.assertEqual(sorted(got[run]), sorted(files), run)
            for name, data in files.items():
                self.assertEqual(got[run][name], data, f"{run}/{name}")

    def test_three_piles_two_protocols_are_all_there(self):
        self.assertEqual(len(self.reference), 3 * 3 + 1)  # 3 deposits + 6 runs + aggregate
        self.assertIn("tilt.csv", self.reference["aggregate"])

    def test_two_jobs_give_the_same_bytes(self):
        directory = pathlib.Path(self.tmp.name) / "jobs2"
        unjam("ensemble", self.spec, "-o", directory, "--jobs", "2")
        self.assert_same(directory)

    @unittest.skipUnless(MPIRUN, "mpirun not installed")
    def test_two_mpi_ranks_give_the_same_bytes(self):
        directory = pathlib.Path(self.tmp.name) / "mpi2"
        p = subprocess.run([MPIRUN, "-n", "2", "--oversubscribe", UNJAM, "ensemble", self.spec,
                            "-o", directory], capture_output=True, text=True, env=MPI_ENV)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("rank 1/2", p.stdout)
        self.assert_same(directory)

    def test_killed_ensemble_resubmitted_gives_the_same_bytes(self):
        directory = pathlib.Path(self.tmp.name) / "killed"
        rng = random.Random(7)
        for attempt in range(3):
            proc = subprocess.Popen([UNJAM, "ensemble", self.spec, "-o", directory, "--jobs", "2"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                    start_new_session=True)
            time.sleep(rng.uniform(0.5, 2.0))
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        unjam("ensemble", self.spec, "-o", directory, "--jobs", "2")
        self.assert_same(directory)

    def test_terminated_ensemble_stops_its_runs_and_resumes_to_the_same_bytes(self):
        # SIGTERM to the ensemble alone (as a batch system or `kill PID` sends it), not to its
        # process group: the run it waits for must receive it, checkpoint and stop (its log
        # says so), and a resubmission must end with the bytes of an uninterrupted ensemble.
        # With --jobs 2 every run is a child process; the cycle is slow enough (45 000 steps) to
        # be in flight when the signal comes.
        root = pathlib.Path(self.tmp.name)
        base = write_config(root, subs=[("rate = 0.01", "rate = 0.002")], name="slow.toml")
        spec = root / "slow_ensemble.toml"
        spec.write_text(f'base = "{base}"\npiles = 1\nprotocols = ["cycle10"]\n')
        unjam("ensemble", spec, "-o", root / "slow_reference")
        directory = root / "terminated"
        proc = subprocess.Popen([UNJAM, "ensemble", spec, "-o", directory, "--jobs", "2"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        log = directory / "runs" / "cycle10" / "pile000" / "log.txt"
        deadline = time.monotonic() + 60
        while (not (log.is_file() and "segment 1/" in log.read_text())
               and proc.poll() is None and time.monotonic() < deadline):
            time.sleep(0.01)
        self.assertTrue(any("cycle10" in cmdline(pid) for pid in child_pids(proc.pid)))
        proc.send_signal(signal.SIGTERM)
        self.assertEqual(proc.wait(), 75)  # kExitResumable
        self.assertIn("signal 15: checkpoint written", log.read_text())
        unjam("ensemble", spec, "-o", directory)
        reference = ensemble_outputs(root / "slow_reference")
        got = ensemble_outputs(directory)
        self.assertEqual(sorted(got), sorted(reference))
        for run, files in reference.items():
            self.assertEqual(got[run], files, run)

    def test_another_specification_in_the_same_directory_is_refused(self):
        other = pathlib.Path(self.tmp.name) / "other.toml"
        other.write_text(self.spec.read_text().replace("piles = 3", "piles = 2"))
        p = unjam("ensemble", other, "-o", pathlib.Path(self.tmp.name) / "jobs1", check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("ensemble.toml differs", p.stderr)


class Reproduce(unittest.TestCase):
    def test_tiny_reproduction_draws_all_figures_and_fills_the_table(self):
        with tempfile.TemporaryDirectory() as tmp:
            base = write_config(tmp, subs=[("rate = 0.01", "rate = 0.05")], name="base.toml")
            out = pathlib.Path(tmp) / "reproduce"
            unjam("reproduce", "--preset", base, "--piles", "2", "--jobs", "2", "-o", out)
            for n in range(2, 16):
                for ext in ("png", "pdf"):
                    f = out / "figures" / f"fig{n:02d}.{ext}"
                    self.assertTrue(f.is_file() and f.stat().st_size > 1000, f)
            with open(out / "report.csv") as handle:
                rows = list(csv.DictReader(handle))
            self.assertGreaterEqual(len(rows), 15)
            for row in rows:
                values = [v for k, v in row.items() if k.lower().startswith("ours")]
                self.assertTrue(values and all(v.strip() for v in values), row)
            self.assertTrue((out / "report.html").is_file())


if __name__ == "__main__":
    unittest.main()
