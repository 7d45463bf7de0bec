"""Issue 10: nothing a user does can crash unjam, fool it or lose their data. Each test is an
attack a careless or hostile user could make; each failed on main before the fix."""
import os
import pathlib
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from unjam_cli import TINY, UNJAM, seal_hdf5, tiny_pile, unjam, write_config

# A slow run (ten times the steps of the tiny cycle): long enough to be interrupted, raced.
SLOW = (("rate = 0.01", "rate = 0.001"),)
TINY_ARG = str(TINY)


def one_line_error(test, p, code=None):
    """`p` failed with exactly one line on stderr, starting with "error"."""
    test.assertNotEqual(p.returncode, 0, p.stdout)
    if code is not None:
        test.assertEqual(p.returncode, code, p.stderr)
    lines = p.stderr.splitlines()
    test.assertEqual(len(lines), 1, p.stderr)
    test.assertTrue(lines[0].startswith("error"), p.stderr)
    return lines[0]


def start_slow_run(tmp, name="slow"):
    """An `unjam run` in the background, returned once its run directory holds series.csv."""
    config = write_config(tmp, tiny_pile(1)[1], SLOW)
    run = pathlib.Path(tmp) / name
    proc = subprocess.Popen([UNJAM, "run", str(config), "-o", str(run), "-q"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not (run / "series.csv").exists():
        if proc.poll() is not None or time.time() > deadline:
            raise AssertionError(f"slow run did not start: {proc.communicate()}")
        time.sleep(0.05)
    return proc, run


def interrupted_resume(run, *flags):
    """`unjam resume RUN` stopped by SIGTERM after a moment; its exit code."""
    p = subprocess.Popen([UNJAM, "resume", str(run), "-q", *flags], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    time.sleep(0.7)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    if p.returncode not in (0, 75):
        print(err)
    return p.returncode


class Force(unittest.TestCase):
    """--force replaces only a directory unjam created."""

    def test_force_refuses_a_plain_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            target = pathlib.Path(tmp) / "thesis.tex"
            target.write_text("years of work\n")
            p = unjam("run", write_config(tmp), "-o", target, "--force", check=False)
            self.assertIn("not a directory", one_line_error(self, p))
            self.assertEqual(target.read_text(), "years of work\n")

    def test_force_refuses_a_directory_of_other_files(self):
        with tempfile.TemporaryDirectory() as tmp:
            mine = pathlib.Path(tmp) / "data"
            mine.mkdir()
            (mine / "results.csv").write_text("1,2,3\n")
            p = unjam("run", write_config(tmp), "-o", mine, "--force", check=False)
            self.assertIn("not a directory unjam created", one_line_error(self, p))
            self.assertEqual((mine / "results.csv").read_text(), "1,2,3\n")

    def test_force_refuses_the_current_directory_and_its_parents(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp)
            (pathlib.Path(tmp) / "notes.txt").write_text("keep\n")
            sub = pathlib.Path(tmp) / "sub"
            sub.mkdir()
            for target, cwd in ((".", tmp), ("..", sub)):
                with self.subTest(target=target):
                    p = unjam("run", config, "-o", target, "--force", check=False, cwd=cwd)
                    self.assertIn("current directory", one_line_error(self, p))
            self.assertEqual((pathlib.Path(tmp) / "notes.txt").read_text(), "keep\n")

    def test_force_replaces_a_run_directory_unjam_made(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp)
            run = pathlib.Path(tmp) / "dep"
            unjam("deposit", config, "-o", run, "-q")
            (run / "stale.txt").write_text("from the old run\n")
            unjam("deposit", config, "-o", run, "-q", "--force")
            self.assertFalse((run / "stale.txt").exists())
            self.assertTrue((run / "pile.h5").exists())


class Lock(unittest.TestCase):
    """One process at a time in a run directory."""

    def test_second_process_on_a_running_directory_is_refused_naming_the_pid(self):
        with tempfile.TemporaryDirectory() as tmp:
            proc, run = start_slow_run(tmp)
            try:
                p = unjam("resume", run, "-q", check=False)
                self.assertIn(f"in use by process {proc.pid}", one_line_error(self, p))
                config = write_config(tmp, name="other.toml")
                p = unjam("run", config, "-o", run, "--force", "-q", check=False)
                self.assertIn(f"in use by process {proc.pid}", one_line_error(self, p))
            finally:
                proc.send_signal(signal.SIGTERM)
                proc.communicate(timeout=60)
            self.assertEqual(proc.returncode, 75)
            # Two resumes at once: exactly one runs, the other is refused.
            a = subprocess.Popen([UNJAM, "resume", str(run), "-q"], stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
            time.sleep(0.5)
            b = unjam("resume", run, "-q", check=False)
            a.send_signal(signal.SIGTERM)
            a.communicate(timeout=60)
            self.assertIn("in use by process", one_line_error(self, b))
            self.assertEqual(a.returncode, 75)


class ChangedConfig(unittest.TestCase):
    def test_resume_refuses_an_edited_config_unless_told(self):
        with tempfile.TemporaryDirectory() as tmp:
            proc, run = start_slow_run(tmp)
            time.sleep(0.5)
            proc.send_signal(signal.SIGTERM)
            proc.communicate(timeout=60)
            self.assertEqual(proc.returncode, 75)
            config = run / "config.toml"
            text = config.read_text()
            config.write_text(text.replace("theta_rev = 3", "theta_rev = 2", 1))
            self.assertNotEqual(config.read_text(), text)
            p = unjam("resume", run, "-q", check=False)
            self.assertIn("changed since the run was created", one_line_error(self, p, 2))
            # A comment changes nothing: the resolved configuration is the same.
            config.write_text("# a comment changes nothing\n" + text)
            self.assertIn(interrupted_resume(run), (0, 75))
            config.write_text(text.replace("theta_rev = 3", "theta_rev = 2", 1))
            self.assertIn(interrupted_resume(run, "--accept-changed-config"), (0, 75))
            # Accepted once: the new configuration is the run's now.
            self.assertIn(interrupted_resume(run), (0, 75))


class Signals(unittest.TestCase):
    def test_sighup_and_sigquit_checkpoint_and_exit_75(self):
        for sig in (signal.SIGHUP, signal.SIGQUIT):
            with self.subTest(signal=sig.name), tempfile.TemporaryDirectory() as tmp:
                proc, run = start_slow_run(tmp)
                time.sleep(0.3)
                proc.send_signal(sig)
                _, err = proc.communicate(timeout=60)
                self.assertEqual(proc.returncode, 75, err)
                self.assertTrue(any((run / "checkpoint").iterdir()))


def edited_pile(tmp, edit, name="bad.h5", keep_checksums=False):
    """A copy of the tiny pile with `edit(h5file)` applied by h5py; the dataset checksums dropped
    (a file made by another program, or crafted) unless keep_checksums. The file's header is
    sealed again, as a crafting tool would, so the contents reach unjam's validation."""
    import h5py
    path = pathlib.Path(tmp) / name
    shutil.copy(tiny_pile(1)[1], path)
    with h5py.File(path, "r+") as f:
        edit(f)
        if not keep_checksums:
            def drop(_, obj):
                if isinstance(obj, h5py.Dataset) and "checksum" in obj.attrs:
                    del obj.attrs["checksum"]
            f.visititems(drop)
    return seal_hdf5(path)


def replace(f, dataset, data):
    del f[dataset]
    f[dataset] = data


def set_value(dataset, index, value):
    def edit(f):
        data = f[dataset][...]
        data[index] = value
        replace(f, dataset, data)
    return edit


class BadFiles(unittest.TestCase):
    """Damaged or hostile HDF5 inputs: one line naming the file, the dataset and the index, in
    `measure` and in `run` with pile.file; never a crash."""

    def attack(self, edit, dataset, index=None):
        with tempfile.TemporaryDirectory() as tmp:
            bad = edited_pile(tmp, edit)
            config = write_config(tmp, bad)
            for args in (("measure", bad), ("run", config, "-o", f"{tmp}/run", "-q")):
                with self.subTest(command=args[0], dataset=dataset):
                    p = unjam(*args, check=False, timeout=120)
                    self.assertGreater(p.returncode, 0, p.stderr)  # not killed by a signal
                    line = one_line_error(self, p)
                    self.assertIn(str(bad), line)
                    self.assertIn(dataset + (f"[{index}]" if index is not None else ""), line)

    def test_contact_index_out_of_range(self):
        self.attack(set_value("contacts/b", 0, 1_000_000), "contacts/a", 0)

    def test_negative_contact_index(self):
        self.attack(set_value("contacts/a", 2, -5), "contacts/a", 2)

    def test_nan_coordinate(self):
        self.attack(set_value("disks/x", 7, float("nan")), "disks/x", 7)

    def test_negative_radius(self):
        self.attack(set_value("disks/r", 3, -0.001), "disks/r", 3)

    def test_inconsistent_mass(self):
        self.attack(set_value("disks/m", 4, 1e3), "disks/inv_m", 4)

    def test_zero_disks(self):
        import numpy as np

        def edit(f):
            for name in list(f["disks"]):
                replace(f, f"disks/{name}", np.zeros(0))
        self.attack(edit, "disks/x", 0)

    def test_one_disk(self):
        def edit(f):
            for group, keep in (("disks", 1), ("contacts", 0)):
                for name in list(f[group]):
                    replace(f, f"{group}/{name}", f[group][name][:keep])
        self.attack(edit, "disks/x", 0)

    def test_short_array(self):
        self.attack(lambda f: replace(f, "disks/vy", f["disks/vy"][:-3]), "disks/vy")

    def test_overlapping_disks(self):
        def edit(f):
            x, y = f["disks/x"][...], f["disks/y"][...]
            x[1], y[1] = x[0] + 1e-4, y[0]
            replace(f, "disks/x", x)
            replace(f, "disks/y", y)
        self.attack(edit, "disks/x", 0)

    def test_disk_outside_the_box(self):
        self.attack(set_value("disks/x", 5, -0.01), "disks/x", 5)

    def test_nan_impulse(self):
        self.attack(set_value("contacts/rn", 1, float("nan")), "contacts/rn", 1)

    def test_bit_flip_in_data_is_a_checksum_error(self):
        """Caught by the file's header before libhdf5 parses it; with the header sealed again
        over the flip (a tool that edits files), by the dataset's own checksum."""
        import h5py
        with tempfile.TemporaryDirectory() as tmp:
            bad = edited_pile(tmp, lambda f: None, keep_checksums=True)
            with h5py.File(bad, "r") as f:
                offset = 512 + f["disks/vx"].id.get_offset()  # offsets count from the superblock
            data = bytearray(bad.read_bytes())
            data[offset + 8 * 10 + 2] ^= 0x04  # disk 10's vx, a low mantissa bit
            bad.write_bytes(bytes(data))
            line = one_line_error(self, unjam("measure", bad, check=False))
            self.assertIn(f"{bad}: checksum mismatch", line)
            seal_hdf5(bad)
            line = one_line_error(self, unjam("measure", bad, check=False))
            self.assertIn("disks/vx", line)
            self.assertIn("checksum", line)


class Hdf5Header(unittest.TestCase):
    """Every HDF5 file is checked from its bytes (length, CRC-32) before libhdf5 parses it: by
    `measure`, by a run's pile.file, by Python's load_snapshot; one line naming the file."""

    def damaged(self, tmp, damage, name="damaged.h5"):
        path = pathlib.Path(tmp) / name
        data = bytearray(tiny_pile(1)[1].read_bytes())
        path.write_bytes(bytes(damage(data)))
        return path

    def check(self, damage, what):
        import unjam.io as uio
        with tempfile.TemporaryDirectory() as tmp:
            bad = self.damaged(tmp, damage)
            config = write_config(tmp, bad)
            for args in (("measure", bad), ("run", config, "-o", f"{tmp}/run", "-q")):
                with self.subTest(command=args[0], what=what):
                    line = one_line_error(self, unjam(*args, check=False, timeout=120))
                    self.assertIn(f"{bad}: ", line)
                    self.assertIn(what, line)
            with self.assertRaisesRegex(ValueError, what):
                uio.load_snapshot(bad)

    def test_a_flipped_byte(self):
        def flip(d):
            d[len(d) // 2] ^= 0x20
            return d
        self.check(flip, "checksum mismatch")

    def test_a_truncated_file(self):
        self.check(lambda d: d[: len(d) - 100], "truncated")

    def test_not_an_unjam_file(self):
        self.check(lambda d: b"x, y, r\n" + d, "not an unjam HDF5 file")

    def test_a_file_without_the_header_is_refused_until_rehashed(self):
        import unjam.io as uio
        with tempfile.TemporaryDirectory() as tmp:
            legacy = self.damaged(tmp, lambda d: d[512:])  # as unjam wrote it before the header
            line = one_line_error(self, unjam("measure", legacy, check=False))
            self.assertIn(f"unjam convert --rehash {legacy}", line)
            with self.assertRaisesRegex(ValueError, "--rehash"):
                uio.load_snapshot(legacy)
            p = unjam("convert", "--rehash", legacy)
            self.assertIn("checksum header added", p.stdout)
            self.assertEqual(legacy.read_bytes(), tiny_pile(1)[1].read_bytes())
            unjam("measure", legacy)
            self.assertEqual(uio.load_snapshot(legacy).attrs["format"], "unjam-snapshot")
            p = unjam("convert", "--rehash", legacy)
            self.assertIn("already valid", p.stdout)

    def test_rehash_refuses_a_corrupted_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            good = self.damaged(tmp, lambda d: d, "good.h5")
            flipped = self.damaged(tmp, lambda d: d[:-1] + bytes([d[-1] ^ 1]), "flipped.h5")
            p = unjam("convert", "--rehash", good, flipped, check=False)
            self.assertEqual(p.returncode, 1, p.stderr)
            self.assertIn(f"error: {flipped}: checksum mismatch", p.stderr)
            self.assertIn("1 of 2 files not rehashed", p.stderr)


class Settings(unittest.TestCase):
    """Meaningless settings: one line naming the key and the reason, exit 2."""

    def check(self, subs, key, reason):
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp, subs=subs)
            p = unjam("run", config, "-o", f"{tmp}/run", "-q", check=False, timeout=60)
            line = one_line_error(self, p, 2)
            self.assertIn(key, line)
            self.assertIn(reason, line)

    def test_time_step_longer_than_the_fall_time(self):
        self.check((("[output]", "[time]\nh = 1.0\n[output]"),), "h", "free-fall time")

    def test_one_disk(self):
        self.check((("disks = 80", "disks = 1"),), "pile.disks", "at least 2 disks")

    def test_huge_gravity(self):
        self.check((('name = "tiny"', 'name = "tiny"\ngravity = 1e300'),), "gravity", "9.81")

    def test_density(self):
        self.check((("seed = 1", "seed = 1\ndensity = 1e9"),), "pile.density", "osmium")

    def test_box(self):
        self.check((("box_length = 12.0", "box_length = 1e9"),), "pile.box_length", "1e6")

    def test_piles_beyond_32_bits_and_beyond_reason(self):
        with tempfile.TemporaryDirectory() as tmp:
            for piles in ("4294967298", "2000000000"):
                spec = pathlib.Path(tmp) / "e.toml"
                spec.write_text(f'base = "quick"\npiles = {piles}\n')
                p = unjam("ensemble", spec, "-o", f"{tmp}/e", check=False, timeout=20)
                self.assertIn("piles", one_line_error(self, p, 2))


class Inputs(unittest.TestCase):
    def test_fifo_config_and_snapshot_are_refused_not_waited_on(self):
        with tempfile.TemporaryDirectory() as tmp:
            fifo = pathlib.Path(tmp) / "fifo"
            os.mkfifo(fifo)
            for args in (("run", fifo, "-o", f"{tmp}/r"), ("measure", fifo),
                         ("config", "--check", fifo)):
                with self.subTest(args=args[0]):
                    p = unjam(*args, check=False, timeout=20)
                    self.assertIn("not a regular file", one_line_error(self, p))

    def test_deeply_nested_toml_is_refused_before_parsing(self):
        with tempfile.TemporaryDirectory() as tmp:
            for text in ("a" + ".a" * 100000 + " = 1\n", "x = " + "[" * 100000 + "]" * 100000,
                         "x = " + "{a=" * 50000 + "1" + "}" * 50000):
                path = pathlib.Path(tmp) / "deep.toml"
                path.write_text(text)
                p = unjam("config", "--check", path, check=False, timeout=20)
                self.assertIn("nested deeper", one_line_error(self, p, 2))

    def test_jobs_bounded(self):
        with tempfile.TemporaryDirectory() as tmp:
            spec = pathlib.Path(tmp) / "e.toml"
            spec.write_text('base = "quick"\npiles = 1\n')
            p = unjam("ensemble", spec, "--jobs", "1000", "-o", f"{tmp}/e", check=False,
                      timeout=20)
            self.assertIn("--jobs", one_line_error(self, p, 2))

    def test_usage_errors_exit_2_with_one_line(self):
        for args in (("run", TINY_ARG, "--bogus"), ("run",), ("frobnicate",), (),
                     ("ensemble", TINY_ARG, "--jobs", "x"), ("resume", "/nonexistent")):
            with self.subTest(args=args):
                one_line_error(self, unjam(*args, check=False, timeout=20), 2)

    def test_control_characters_are_escaped(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = pathlib.Path(tmp) / "c.toml"
            config.write_text('"ev\\u001b[31mil\\nkey" = 1\n' + TINY.read_text())
            line = one_line_error(self, unjam("run", config, "-o", f"{tmp}/r", check=False), 2)
            self.assertNotIn("\x1b", line)
            self.assertIn("ev\\x1b[31mil\\nkey", line)
            bad = pathlib.Path(tmp) / "x\ny\x1b.toml"
            bad.write_text("[pile\n")
            line = one_line_error(self, unjam("config", "--check", bad, check=False), 2)
            self.assertIn("x\\ny\\x1b.toml", line)


class FullDisk(unittest.TestCase):
    """A write that fails (a file-size limit stands for a full disk): one line, exit 1, and the
    newest complete checkpoint resumes to the end."""

    def test_every_limit_fails_cleanly_and_resumes(self):
        import resource
        _, pile = tiny_pile(1)
        for limit in (2_000, 20_000, 60_000, 200_000):
            with self.subTest(limit=limit), tempfile.TemporaryDirectory() as tmp:
                config = write_config(tmp, pile)
                run = pathlib.Path(tmp) / "run"

                def small_files():
                    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
                p = subprocess.run([UNJAM, "run", str(config), "-o", str(run), "-q"],
                                   capture_output=True, text=True, preexec_fn=small_files,
                                   timeout=300)
                if p.returncode == 0:
                    continue  # every file fits under this limit
                self.assertEqual(p.returncode, 1, p.stderr)
                one_line_error(self, p)
                if (run / "checkpoint").exists() and any((run / "checkpoint").iterdir()):
                    r = unjam("resume", run, "-q", check=False, timeout=300)
                    self.assertEqual(r.returncode, 0, r.stderr)


if __name__ == "__main__":
    unittest.main()
