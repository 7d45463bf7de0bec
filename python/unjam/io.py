"""Load the output directories of the C++ program (SPEC §8).

A run directory holds config.toml, provenance.json, log.txt, series.csv (one row per sample),
summary.json and snapshots/. An ensemble directory holds ensemble.json, listing its runs as
{"name", "pile", "protocol", "dir"} with dir relative to the ensemble directory.
"""

import csv
import io
import json
import math
import os
import struct
import tomllib
import warnings
import zlib
from dataclasses import dataclass, field

import numpy as np

# Cell texts read as booleans or missing values (the converged flag may be written either way).
_TRUE = ("true", "yes")
_FALSE = ("false", "no")
_MISSING = ("", "nan", "null", "none", "n/a")


@dataclass
class Run:
    """One run: a pile under one protocol."""

    dir: str
    series: dict  # column name -> 1-D float64 array, one entry per sample
    summary: dict  # summary.json
    config_text: str  # config.toml as written by the run
    config: dict = field(default_factory=dict)  # config.toml parsed ({} if unreadable)

    @property
    def name(self):
        return self.summary.get("name", os.path.basename(self.dir))

    @property
    def protocol(self):
        return self.summary.get("protocol", "")

    @property
    def pile(self):
        return int(self.summary.get("pile", -1))

    @property
    def status(self):
        """summary.json's status; "unfinished" for a run with samples but no summary.json,
        which the engine writes when a run completes (running or interrupted)."""
        if "status" in self.summary:
            return self.summary["status"]
        return "unfinished" if self.series else ""

    def __len__(self):
        return len(next(iter(self.series.values()))) if self.series else 0


@dataclass
class Ensemble:
    """The runs of an ensemble directory, grouped by protocol and sorted by pile."""

    dir: str
    by_protocol: dict  # protocol -> [Run], sorted by pile
    skipped: list = field(default_factory=list)  # (run name, reason) of runs left out

    def runs(self, protocol):
        return self.by_protocol.get(protocol, [])

    def piles(self):
        return sorted({run.pile for runs in self.by_protocol.values() for run in runs})


def _cell(text):
    """A series cell as a float: numbers, true/false as 1/0, empty or nan as NaN."""
    lowered = text.strip().lower()
    if lowered in _MISSING:
        return math.nan
    if lowered in _TRUE:
        return 1.0
    if lowered in _FALSE:
        return 0.0
    return float(lowered)


def read_series(path):
    """series.csv as {column: float64 array}.

    A run still being written may end on a partial line: rows with fewer cells than the header
    are dropped, so the arrays always have equal lengths. Plain numeric files go through
    numpy's C parser (a paper-size ensemble has ~10⁸ cells); anything else (true/false, empty
    cells, a partial row) through the csv module.
    """
    with open(path, newline="") as handle:
        header = [name.strip() for name in next(csv.reader(handle), [])]
    if not header:
        return {}
    try:
        with warnings.catch_warnings():  # a header-only file is a run that has just started
            warnings.simplefilter("ignore", UserWarning)
            values = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, dtype=float)
        if values.size == 0:
            values = values.reshape(0, len(header))
        if values.shape[1] != len(header):
            raise ValueError("row length differs from the header")
    except ValueError:
        values = _read_rows_slowly(path, len(header))
    return {name: values[:, j].copy() for j, name in enumerate(header)}


def _read_rows_slowly(path, width):
    """The data rows of a CSV file with `width` cells per row, cell by cell (see _cell)."""
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))[1:]
    complete = [row for row in rows if len(row) == width]
    values = np.array([[_cell(c) for c in row] for row in complete], dtype=float)
    return values.reshape(len(complete), width)


def _read_text(path):
    if not os.path.exists(path):
        return ""
    with open(path) as handle:
        return handle.read()


def load_run(directory):
    """Load a run directory; missing optional files give empty values."""
    summary_path = os.path.join(directory, "summary.json")
    summary = {}
    if os.path.exists(summary_path):
        with open(summary_path) as handle:
            summary = json.load(handle)
    series_path = os.path.join(directory, "series.csv")
    series = read_series(series_path) if os.path.exists(series_path) else {}
    config_text = _read_text(os.path.join(directory, "config.toml"))
    try:
        config = tomllib.loads(config_text)
    except tomllib.TOMLDecodeError:
        config = {}
    return Run(dir=directory, series=series, summary=summary, config_text=config_text,
               config=config)


def _listed_runs(directory):
    """(entry, run directory) of the runs listed in ensemble.json, or found by their
    summary.json one level down when there is no ensemble.json."""
    listing = os.path.join(directory, "ensemble.json")
    if os.path.exists(listing):
        with open(listing) as handle:
            entries = json.load(handle)["runs"]
        return [(e, os.path.join(directory, e["dir"])) for e in entries]
    found = []
    for name in sorted(os.listdir(directory)):
        if os.path.exists(os.path.join(directory, name, "summary.json")):
            found.append(({}, os.path.join(directory, name)))
    return found


def _status(run_dir):
    try:
        with open(os.path.join(run_dir, "summary.json")) as handle:
            return json.load(handle).get("status", "")
    except (OSError, ValueError):
        return ""


def complete_piles(directory):
    """The piles of ensemble.json all of whose listed runs are complete (their deposition
    included): a consistent subset of an ensemble that is still running."""
    done = {}
    for entry, run_dir in _listed_runs(directory):
        if "pile" in entry:
            done[entry["pile"]] = done.get(entry["pile"], True) and _status(run_dir) == "complete"
    return {pile for pile, ok in done.items() if ok}


def load_ensemble(directory, include_running=False, only_complete_piles=False):
    """Load an ensemble directory, grouped by protocol.

    Failed runs are always left out; unfinished runs (running or interrupted, Run.status)
    are left out unless include_running, since a shorter run truncates the ensemble curves
    (aggregate.align).
    With only_complete_piles, so are all the runs of a pile with a run not complete
    (complete_piles), so that every row of a report counts the same piles.
    ensemble.json's protocol and pile override the run's summary.
    """
    keep = complete_piles(directory) if only_complete_piles else None
    by_protocol, skipped = {}, []
    for entry, run_dir in _listed_runs(directory):
        if keep is not None and entry.get("pile") not in keep:
            skipped.append((entry.get("name", run_dir), "its pile has runs not complete"))
            continue
        run = load_run(run_dir)
        for key in ("name", "pile", "protocol"):
            if key in entry:
                run.summary[key] = entry[key]
        allowed = ("complete", "unfinished") if include_running else ("complete",)
        if run.status not in allowed:
            skipped.append((run.name, f"status {run.status or 'missing'}"))
        elif len(run) == 0:
            skipped.append((run.name, "empty series"))
        else:
            by_protocol.setdefault(run.protocol, []).append(run)
    for runs in by_protocol.values():
        runs.sort(key=lambda r: r.pile)
    return Ensemble(dir=directory, by_protocol=by_protocol, skipped=skipped)


def _find_key(table, key):
    """The value of `key` in a parsed TOML table or any of its sub-tables (first found)."""
    if key in table and not isinstance(table[key], dict):
        return table[key]
    for value in table.values():
        if isinstance(value, dict):
            found = _find_key(value, key)
            if found is not None:
                return found
    return None


def pile_geometry(run):
    """(box length L [d̄], mean diameter d̄ [m]) from the run's config, or None if absent.

    Reads the deposition settings: box_length [d̄], d_min and d_max [m] (SPEC §2), in whatever
    table of config.toml they are written.
    """
    length = _find_key(run.config, "box_length")
    d_min = _find_key(run.config, "d_min")
    d_max = _find_key(run.config, "d_max")
    if None in (length, d_min, d_max):
        return None
    return float(length), 0.5 * (float(d_min) + float(d_max))


@dataclass
class SnapshotFile:
    """An HDF5 snapshot or pile file read with h5py (layout: docs/hdf5.md)."""

    path: str
    attrs: dict  # root attributes: format, version, h [s], box_length [m], gravity, tilt_deg, ...
    disks: dict  # name -> float64 array: x, y, phi, vx, vy, w, r, m, inv_m, inv_i
    contacts: dict  # name -> array: a, b, nx, ny, ra, rb, ca, cb, gap, mu, inv_w_nn, ..., slip,
    #                 slip_total [m] (0 for a file written before the slips)
    forces: dict  # N, T [N/m], mobilisation
    units: dict  # "disks/x" -> "m", ... (each dataset's `unit` attribute)
    run_state: bytes = b""  # /run/state of a run's snapshot (opaque), else empty


HDF5_HEADER_SIZE = 512  # unjam's header in the HDF5 user block (src/io/hdf5/hdf5_header.hpp)
_HDF5_MAGIC = b"unjam hdf5 file\n"
_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


def check_hdf5_header(data, name):
    """Raises ValueError (one line naming `name`) unless the bytes `data` of a whole file carry
    unjam's valid header: magic, version 1, size 512, the file's length, the CRC-32 of the bytes
    after the header (docs/hdf5.md). The same check as the C++ readers, before h5py parses."""
    def bad(reason):
        raise ValueError(f"{name}: {reason}")
    if data.startswith(_HDF5_SIGNATURE):
        bad("an HDF5 file without unjam's checksum header (written by an older unjam or another "
            f"program): check it and add the header with `unjam convert --rehash {name}`")
    if not data.startswith(_HDF5_MAGIC):
        bad("not an unjam HDF5 file (no \"unjam hdf5 file\" header)")
    if len(data) < HDF5_HEADER_SIZE:
        bad(f"truncated: {len(data)} bytes, not even unjam's {HDF5_HEADER_SIZE}-byte header")
    version, size, length, crc = struct.unpack_from("<IIQI", data, 16)
    if version != 1:
        bad(f"header version {version}, this unjam reads version 1")
    if size != HDF5_HEADER_SIZE:
        bad(f"header size {size}, expected {HDF5_HEADER_SIZE}: the header is corrupted")
    if length != len(data):
        bad(f"{'truncated' if len(data) < length else 'extended'}: {len(data)} bytes, "
            f"the header says {length}")
    if any(data[36:HDF5_HEADER_SIZE]):
        bad("the header's padding is not zero: the header is corrupted")
    actual = zlib.crc32(memoryview(data)[HDF5_HEADER_SIZE:])
    if crc != actual:
        bad(f"checksum mismatch (header crc32 {crc:08x}, contents {actual:08x}): "
            "the file is corrupted")


def load_snapshot(path):
    """Reads a snapshot or pile file (h5py; no compiled module needed) into a SnapshotFile.

    The file's header is checked first (check_hdf5_header), and h5py parses exactly the bytes
    checked. For a World to step, use unjam.load(path) instead."""
    import h5py

    def text(v):
        return v.decode() if isinstance(v, bytes) else v

    with open(path, "rb") as raw:
        data = raw.read()
    check_hdf5_header(data, str(path))
    with h5py.File(io.BytesIO(data), "r") as f:
        if text(f.attrs.get("format", "")) != "unjam-snapshot":
            raise ValueError(f"{path}: not an unjam snapshot (no format = unjam-snapshot)")
        attrs = {k: text(v) if isinstance(v, (bytes, str)) else v.item() for k, v in f.attrs.items()}
        groups, units = {}, {}
        for g in ("disks", "contacts", "forces"):
            groups[g] = {name: np.asarray(ds[()]) for name, ds in f[g].items()}
            for name, ds in f[g].items():
                if "unit" in ds.attrs:
                    units[f"{g}/{name}"] = text(ds.attrs["unit"])
        run_state = bytes(np.asarray(f["run/state"][()])) if "run" in f else b""
    # The accumulated slips [m] (docs/hdf5.md): files written before them read as 0, as in C++.
    for name in ("slip", "slip_total"):
        groups["contacts"].setdefault(name, np.zeros(len(groups["contacts"]["status"])))
    return SnapshotFile(str(path), attrs, groups["disks"], groups["contacts"], groups["forces"],
                        units, run_state)
