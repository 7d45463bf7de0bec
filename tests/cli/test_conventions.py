"""CLI conventions and paths (issue 12): --version, unknown subcommands and options named, the
defaults in --help, the bash completion and man page installed with the program and the Python
package, paths relative to the configuration file, config --check of the files it names, no
half-made run directory."""
import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import unittest

from unjam_cli import HERE, UNJAM, tiny_pile, unjam, write_config

ROOT = HERE.parents[1]
BUILD = pathlib.Path(UNJAM).resolve().parents[1]  # BUILD/cli/unjam


def subcommands_of_help():
    text = unjam("--help").stdout
    block = text[text.index("Subcommands:"):]
    return sorted(re.findall(r"^  (\w+)\s", block, re.M))


class Conventions(unittest.TestCase):
    def test_version_names_the_projects_version(self):
        version = re.search(r"project\(unjam VERSION (\S+)",
                            (ROOT / "CMakeLists.txt").read_text()).group(1)
        self.assertRegex(unjam("--version").stdout,
                         rf"^unjam {re.escape(version)} \(git \w+(-dirty)?\)")

    def test_unknown_subcommand_is_named_with_the_nearest(self):
        p = unjam("inspct", "x", check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertEqual(p.stderr.strip(),
                         "error: unjam: unknown subcommand 'inspct'; did you mean 'inspect'?")

    def test_unknown_option_is_named_with_the_nearest(self):
        p = unjam("run", HERE / "tiny.toml", "--forse", check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertEqual(p.stderr.strip(), "error: unjam run: unknown option '--forse' (did you "
                                            "mean '--force'?); see 'unjam run --help'")

    def test_help_shows_defaults(self):
        text = unjam("reproduce", "--help").stdout
        self.assertRegex(text, r"--preset TEXT=quick")
        self.assertRegex(text, r"-j,--jobs INT:INT in \[1 - 256\]=1")

    def test_completion_knows_every_subcommand(self):
        text = (ROOT / "share" / "unjam.bash-completion").read_text()
        listed = re.search(r'local subcommands="([^"]+)"', text).group(1).split()
        self.assertEqual(sorted(listed), subcommands_of_help())

    def test_install_puts_program_completion_man_page_and_package(self):
        with tempfile.TemporaryDirectory() as prefix:
            p = subprocess.run(["cmake", "--install", BUILD, "--prefix", prefix],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            root = pathlib.Path(prefix)
            self.assertTrue(os.access(root / "bin" / "unjam", os.X_OK))
            self.assertTrue((root / "share/bash-completion/completions/unjam").is_file())
            self.assertTrue((root / "share/man/man1/unjam.1").is_file())
            packages = list(root.glob("lib/python3*/dist-packages/unjam/report.py"))
            self.assertEqual(len(packages), 1)
            out = subprocess.run([root / "bin" / "unjam", "--version"], capture_output=True,
                                 text=True).stdout
            self.assertTrue(out.startswith("unjam "), out)


class Paths(unittest.TestCase):
    def test_pile_file_relative_to_the_configuration(self):
        _, pile = tiny_pile(1)
        with tempfile.TemporaryDirectory() as tmp:
            configs = pathlib.Path(tmp) / "configs"
            configs.mkdir()
            shutil.copy(pile, configs / "p.h5")
            config = write_config(configs, "p.h5", [('preset = "cycle"', 'preset = "relax"'),
                                                    ("hold_steps = 200", "hold_steps = 5")])
            # started from another directory: the pile is found beside the configuration
            p = subprocess.run([UNJAM, "run", config, "-o", pathlib.Path(tmp) / "r", "-q"],
                               capture_output=True, text=True, cwd="/")
            self.assertEqual(p.returncode, 0, p.stderr)
            written = (pathlib.Path(tmp) / "r" / "config.toml").read_text()
            self.assertIn(f'file = "{configs / "p.h5"}"', written)

    def test_check_names_a_missing_file_with_its_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = write_config(tmp, "nowhere.h5")
            p = unjam("config", "--check", config, check=False)
            self.assertEqual(p.returncode, 2)
            line = config.read_text().splitlines().index('file = "nowhere.h5"') + 1
            self.assertEqual(p.stderr.strip(),
                             f"error: {config}:{line}: pile.file: no such file: "
                             f"{pathlib.Path(tmp) / 'nowhere.h5'} (paths are relative to the "
                             "configuration's directory)")

    def test_a_run_failing_before_its_first_step_leaves_no_directory(self):
        with tempfile.TemporaryDirectory() as tmp:
            bad = pathlib.Path(tmp) / "bad.h5"
            bad.write_bytes(b"not an HDF5 file\n")
            config = write_config(tmp, "bad.h5")
            p = unjam("run", config, "-o", pathlib.Path(tmp) / "r", "-q", check=False)
            self.assertNotEqual(p.returncode, 0)
            self.assertFalse((pathlib.Path(tmp) / "r").exists(), p.stderr)

    def test_ensemble_base_relative_to_the_ensemble_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            sub = pathlib.Path(tmp) / "spec"
            sub.mkdir()
            write_config(sub, subs=[("rate = 0.01", "rate = 0.1")], name="base.toml")
            (sub / "e.toml").write_text('base = "base.toml"\npiles = 1\n'
                                        'protocols = ["relax02h5"]\n')
            out = pathlib.Path(tmp) / "o"
            p = subprocess.run([UNJAM, "ensemble", sub / "e.toml", "-o", out],
                               capture_output=True, text=True, cwd="/")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn(f'base = "{sub / "base.toml"}"', (out / "ensemble.toml").read_text())


if __name__ == "__main__":
    unittest.main()
