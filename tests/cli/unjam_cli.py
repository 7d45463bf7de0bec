"""Helpers of the process-level tests: run the unjam binary, deposit the test pile once."""
import os
import pathlib
import struct
import subprocess
import tempfile
import zlib

HERE = pathlib.Path(__file__).resolve().parent
UNJAM = os.environ.get("UNJAM", "unjam")
TINY = HERE / "tiny.toml"


def unjam(*args, check=True, **kwargs):
    """Runs `unjam ARGS`; returns the CompletedProcess (text output)."""
    p = subprocess.run([UNJAM, *map(str, args)], capture_output=True, text=True, **kwargs)
    if check and p.returncode != 0:
        raise AssertionError(f"unjam {' '.join(map(str, args))} exited {p.returncode}:\n{p.stderr}")
    return p


def write_config(directory, pile=None, subs=(), name="config.toml"):
    """The tiny configuration in `directory`, starting from the pile file `pile` if given, with
    each (old, new) text substitution of `subs` applied."""
    text = TINY.read_text()
    for old, new in subs:
        assert old in text, old
        text = text.replace(old, new)
    if pile is not None:
        text = text.replace("[pile]\n", f'[pile]\nfile = "{pile}"\n', 1)
    path = pathlib.Path(directory) / name
    path.write_text(text)
    return path


def read_series(run_dir):
    """series.csv as a list of dicts of floats."""
    lines = (pathlib.Path(run_dir) / "series.csv").read_text().splitlines()
    names = lines[0].split(",")
    return [dict(zip(names, map(float, line.split(",")))) for line in lines[1:]]


def output_files(run_dir):
    """Every output file of a run that must be identical between two runs of one configuration:
    all but the log, the wall-clock timings, the checkpoints and the lock (its holder's pid)."""
    root = pathlib.Path(run_dir)
    files = {}
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root).as_posix()
        if (p.is_file() and rel not in ("log.txt", "timing.csv", ".unjam-lock")
                and not rel.startswith("checkpoint/")):
            files[rel] = p.read_bytes()
    return files


_PILE = {}


# A pile twice as large as the tiny one, for the avalanche: 150 disks, 16 d long, 9 d thick.
SMALL = (("disks = 80", "disks = 150"), ("box_length = 12.0", "box_length = 16.0"))


def tiny_pile(seed=1, subs=()):
    """The deposited tiny pile of `seed` (with `subs` applied to the configuration), made once
    per test process: (run dir, pile.h5)."""
    key = (seed, tuple(subs))
    if key not in _PILE:
        root = pathlib.Path(tempfile.mkdtemp(prefix="unjam-pile-"))
        config = write_config(root, subs=[("seed = 1", f"seed = {seed}"), *subs])
        unjam("deposit", config, "-o", root / "deposit", "-q")
        _PILE[key] = (root / "deposit", root / "deposit" / "pile.h5")
    return _PILE[key]


def seal_hdf5(path):
    """Stamps unjam's header (docs/hdf5.md) on an HDF5 file with a 512-byte user block, as a
    tool that edits unjam's files would have to: the crafted contents then reach unjam's own
    validation instead of being refused as corrupted."""
    path = pathlib.Path(path)
    body = path.read_bytes()[512:]
    header = bytearray(512)
    header[:16] = b"unjam hdf5 file\n"
    struct.pack_into("<IIQI", header, 16, 1, 512, 512 + len(body), zlib.crc32(body))
    path.write_bytes(bytes(header) + body)
    return path
