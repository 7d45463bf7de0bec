"""Pictures, movies and ParaView time values (issue 12): `unjam movie` through the CLI on a tiny
run (the file exists, ffprobe counts one frame per snapshot, ffmpeg missing or failing is one
line and leaves no file), snapshots_theta.pvd parsed back against the snapshots, and
output.include_deposition = false leaving the deposition out of series.csv."""
import os
import pathlib
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

import h5py

from unjam_cli import read_series, tiny_pile, unjam, write_config


def ffprobe(path, entries):
    """{entry: value} of the first video stream, frames counted by decoding."""
    p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                        "-show_entries", "stream=" + ",".join(entries), "-of",
                        "default=noprint_wrappers=1", str(path)],
                       capture_output=True, text=True, check=True)
    return dict(line.split("=", 1) for line in p.stdout.splitlines())


class Movie(unittest.TestCase):
    """A deposition with a snapshot every 600 steps: a few snapshots, a few frames."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        config = write_config(cls.tmp.name, subs=[("snapshot_angles = [2.0]",
                                                   "snapshot_angles = []\nsnapshot_every = 600")])
        cls.run_dir = pathlib.Path(cls.tmp.name) / "deposit"
        unjam("deposit", config, "-o", cls.run_dir, "-q")
        cls.snapshots = sorted((cls.run_dir / "snapshots").glob("*.h5"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def leftovers(self, directory):
        return [p.name for p in pathlib.Path(directory).iterdir() if ".frames-" in p.name]

    def test_one_frame_per_snapshot(self):
        self.assertGreaterEqual(len(self.snapshots), 3)
        p = unjam("movie", self.run_dir)
        movie = self.run_dir / "movie_forces.mp4"
        self.assertIn(f"{movie}: {len(self.snapshots)} frames at 10 fps", p.stdout)
        info = ffprobe(movie, ["nb_read_frames", "width", "r_frame_rate", "codec_name"])
        self.assertEqual(int(info["nb_read_frames"]), len(self.snapshots))
        self.assertEqual(info["width"], "1280")
        self.assertEqual(info["r_frame_rate"], "10/1")
        self.assertEqual(info["codec_name"], "h264")
        self.assertEqual(self.leftovers(self.run_dir), [])

    def test_speeds_at_a_chosen_rate_and_place(self):
        out = pathlib.Path(self.tmp.name) / "speeds.mp4"
        unjam("movie", self.run_dir, "--what", "speeds", "--fps", "4", "--width", "641", "-o", out)
        info = ffprobe(out, ["nb_read_frames", "width", "height", "r_frame_rate"])
        self.assertEqual(int(info["nb_read_frames"]), len(self.snapshots))
        self.assertEqual(info["r_frame_rate"], "4/1")
        self.assertEqual(info["width"], "642")  # padded to even sizes for H.264
        self.assertEqual(int(info["height"]) % 2, 0)
        self.assertEqual(self.leftovers(self.tmp.name), [])

    def test_missing_ffmpeg_is_one_line_and_leaves_nothing(self):
        out = pathlib.Path(self.tmp.name) / "none.mp4"
        p = unjam("movie", self.run_dir, "-o", out, check=False,
                  env={**os.environ, "PATH": "/nonexistent"})
        self.assertEqual(p.returncode, 1)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        self.assertIn("ffmpeg not found", p.stderr)
        self.assertFalse(out.exists())

    def test_failing_ffmpeg_is_one_line_and_leaves_nothing(self):
        out = pathlib.Path(self.tmp.name) / "failed.mp4"
        p = unjam("movie", self.run_dir, "-o", out, "--ffmpeg", "/bin/false", check=False)
        self.assertEqual(p.returncode, 1)
        self.assertEqual(p.stderr.strip().splitlines(),
                         ["error: ffmpeg failed (exit 1): no message"])
        self.assertFalse(out.exists())
        self.assertEqual(self.leftovers(self.tmp.name), [])

    def test_usage_errors_exit_2(self):
        for args in (["--what", "colours"], ["--fps", "0"]):
            p = unjam("movie", self.run_dir, *args, check=False)
            self.assertEqual(p.returncode, 2, args)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)

    def test_a_directory_without_snapshots_is_an_error(self):
        empty = pathlib.Path(self.tmp.name) / "empty"
        empty.mkdir()
        (empty / "config.toml").write_text((self.run_dir / "config.toml").read_text())
        p = unjam("movie", empty, check=False)
        self.assertEqual(p.returncode, 1)
        self.assertIn("no snapshots", p.stderr)


def collection(pvd):
    """[(timestep, file)] of a .pvd."""
    root = ET.parse(pvd).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


class ThetaAsTime(unittest.TestCase):
    """snapshots_theta.pvd lists the snapshots of snapshots.pvd with θ_g as their time value."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        _, pile = tiny_pile(1)
        config = write_config(cls.tmp.name, pile, [("snapshot_angles = [2.0]",
                                                    "snapshot_angles = [1.0, 2.0, -1.5]")])
        cls.run_dir = pathlib.Path(cls.tmp.name) / "cycle"
        unjam("run", config, "-o", cls.run_dir, "-q")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_same_files_with_theta_g_and_time(self):
        by_time = collection(self.run_dir / "snapshots.pvd")
        by_angle = collection(self.run_dir / "snapshots_theta.pvd")
        self.assertGreater(len(by_angle), 5)
        self.assertEqual([f for _, f in by_time], [f for _, f in by_angle])
        for (t, vtm), (theta, _) in zip(by_time, by_angle):
            with h5py.File(self.run_dir / vtm.replace(".vtm", ".h5")) as f:
                self.assertEqual(theta, f.attrs["tilt_deg"])
                self.assertEqual(t, f.attrs["time"])
            blocks = ET.parse(self.run_dir / vtm).getroot()
            self.assertEqual(len(list(blocks.iter("DataSet"))), 3)

    def test_the_angles_of_the_snapshots(self):
        angles = sorted({theta for theta, _ in collection(self.run_dir / "snapshots_theta.pvd")})
        for a in (0.0, 1.0, 2.0, -1.5):
            self.assertTrue(any(abs(theta - a) < 0.0100001 for theta in angles), (a, angles))


class DepositionInTheSeries(unittest.TestCase):
    """A cycle that deposits its own pile, with and without the deposition's rows."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.rows = {}
        for include in ("true", "false"):
            config = write_config(cls.tmp.name, name=f"{include}.toml", subs=[(
                "[output]\n", f"[output]\ninclude_deposition = {include}\n")])
            run_dir = pathlib.Path(cls.tmp.name) / include
            unjam("run", config, "-o", run_dir, "-q")
            cls.rows[include] = read_series(run_dir)
            cls.log = (run_dir / "log.txt").read_text()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_with_the_deposition_segment_0_is_the_settling(self):
        rows = self.rows["true"]
        self.assertEqual(rows[0]["step"], 0)
        settle = [r for r in rows if r["segment"] == 0]
        self.assertGreater(len(settle), 10)
        self.assertTrue(all(r["theta_g"] == 0 for r in settle))
        self.assertTrue(any(r["theta_g"] != 0 for r in rows if r["segment"] == 1))

    def test_without_it_the_series_starts_from_the_settled_pile(self):
        full, short = self.rows["true"], self.rows["false"]
        settled = short[0]["step"]
        last_settle_row = max(r["step"] for r in full if r["segment"] == 0)
        self.assertGreaterEqual(settled, last_settle_row)
        self.assertLess(settled, last_settle_row + 5)  # sample_every = 5
        self.assertEqual((short[0]["theta_g"], short[0]["segment"], short[0]["branch"]), (0, 0, 0))
        # The rest is the full series after the settling, its segments counted from the protocol.
        later = [dict(r, segment=r["segment"] - 1) for r in full if r["step"] > settled]
        self.assertEqual(short[1:len(later) + 1], later)
        self.assertEqual(len(short), len(later) + 1)


if __name__ == "__main__":
    unittest.main()
