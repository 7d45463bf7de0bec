"""Helpers of the engine tests: the program of the same build, a tiny deposited pile (once per
process), run configurations from tests/cli/tiny.toml."""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO / "tests" / "cli"))
from unjam_cli import read_series, tiny_pile, unjam, write_config  # noqa: E402,F401

import unjam as engine  # noqa: E402  (python/unjam, with the compiled module)

UNJAM = os.environ.get("UNJAM", str(REPO / "build" / "cli" / "unjam"))


def pile():
    """pile.h5 of the tiny deposited pile (80 disks)."""
    return tiny_pile(1)[1]


def summary(run_dir):
    return json.loads((pathlib.Path(run_dir) / "summary.json").read_text())


def tilt_config(directory, pile_file, extra="", rate=0.02, theta_max=1.0, snapshot_every=1,
                name="tilt.toml"):
    """The tiny configuration as a tilt from `pile_file` at `rate` [deg/step] that gives up at
    `theta_max` (no avalanche in so few steps), a snapshot every `snapshot_every` steps."""
    subs = [('preset = "cycle"', f'preset = "tilt"\ntheta_max = {theta_max}'),
            ("rate = 0.01", f"rate = {rate}"),
            ("snapshot_angles = [2.0]", f"snapshot_angles = []\nsnapshot_every = {snapshot_every}\n"
                                        "pictures = false"),
            ("sample_every = 5", "sample_every = 1")]
    path = write_config(directory, pile=pile_file, subs=subs, name=name)
    if extra:
        path.write_text(path.read_text().replace("[pile]\n", "[pile]\n" + extra + "\n", 1))
    return path


def snapshot_hashes(run_dir):
    """step -> state hash of every snapshot of a run, read by the engine."""
    out = {}
    for p in sorted((pathlib.Path(run_dir) / "snapshots").glob("*.h5")):
        w = engine.load(p)
        out[w.step_count] = w.hash()
    return out


def python(script, **kwargs):
    """Runs `script` (text) with this interpreter and environment."""
    return subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=dict(os.environ), **kwargs)


def tmpdir():
    return tempfile.TemporaryDirectory(prefix="unjam-engine-")
