"""Cost of a Python-driven step against a program step (issue 11), at 4000 disks.

    PYTHONPATH=python /usr/bin/python3 bench/python_step.py [--build build] [--steps 500]

The pile: 4000 disks of d = 2.5 mm in 40 hexagonal rows of 100, at rest on the floor (made by
World.from_arrays: no deposition needed; the overhead does not depend on the pile). Times, on the same pile and settings (the paper's, held at theta_g = 0):
  cpp     the time inside MoreauJean::step (the `seconds` statistics of world.step(n));
  step_n  world.step(n): one call, n steps in C++;
  loop    n calls of world.step(1, config) from a Python loop, tilt set before each;
  cli     `unjam run` of a hold of n steps from the same pile, minus a run of 1 step (start-up
          and final files), per step (it samples every 10 steps, as a run does).
Overhead of a Python step = loop − cpp per step, in microseconds.
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]


def lattice_pile(n=4000, rows=40, r=0.00125):
    """n equal disks in `rows` hexagonal rows, each resting on two below: a pile at rest."""
    cols = n // rows
    pitch = 2 * r * (1 + 1e-9)
    L = cols * pitch + pitch / 2 + 1e-6
    k = np.arange(n)
    row, col = k // cols, k % cols
    x = r + col * pitch + (row % 2) * pitch / 2
    y = r + row * pitch * np.sqrt(3) / 2
    return x, y, np.full(n, r), L


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(REPO / "build"))
    ap.add_argument("--steps", type=int, default=500)
    a = ap.parse_args()
    os.environ.setdefault("UNJAM_BUILD_DIR", a.build)
    import unjam

    x, y, r, L = lattice_pile()
    w0 = unjam.World.from_arrays(x, y, r, L)
    w0.step(200)  # let the lattice find its contacts and rest
    w0.start_new_protocol()
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="unjam-bench-"))
    w0.save(tmp / "pile.h5")
    cfg = unjam.Config()
    n = a.steps

    w = unjam.load(tmp / "pile.h5")
    t = time.perf_counter()
    stats = w.step(n, cfg)
    step_n = (time.perf_counter() - t) / n
    cpp = stats["seconds"].mean()

    w = unjam.load(tmp / "pile.h5")
    t = time.perf_counter()
    cpp_loop = 0.0
    for k in range(1, n + 1):
        w.tilt_deg = 0.0
        cpp_loop += w.step(1, cfg)["seconds"][0]
    loop = (time.perf_counter() - t) / n
    cpp_loop /= n

    unjam_bin = str(pathlib.Path(a.build) / "cli" / "unjam")

    def cli(steps):
        text = (f'name = "bench"\n[pile]\nfile = "{tmp / "pile.h5"}"\n[protocol]\n'
                f'preset = "custom"\n[[protocol.segments]]\nkind = "hold"\nsteps = {steps}\n'
                "[output]\nsnapshot_angles = []\npictures = false\n")
        (tmp / f"c{steps}.toml").write_text(text)
        t0 = time.perf_counter()
        subprocess.run([unjam_bin, "run", tmp / f"c{steps}.toml", "-o", tmp / f"r{steps}", "-q",
                        "--force"], check=True, capture_output=True)
        return time.perf_counter() - t0

    cli_step = (cli(n + 1) - cli(1)) / n
    print(f"4000 disks, {n} steps, paper settings, held at theta_g = 0 "
          f"({stats['contacts'].mean():.0f} contacts, {stats['sweeps'].mean():.1f} sweeps/step)")
    print(f"  inside MoreauJean::step   {1e6 * cpp:9.1f} us/step (world.step(n)), "
          f"{1e6 * cpp_loop:.1f} (loop)")
    print(f"  world.step(n), one call   {1e6 * step_n:9.1f} us/step")
    print(f"  Python loop of step(1)    {1e6 * loop:9.1f} us/step")
    print(f"  unjam run (CLI)           {1e6 * cli_step:9.1f} us/step (samples every 10 steps)")
    print(f"  overhead of a Python step: {1e6 * (loop - cpp_loop):.1f} us "
          f"(loop - its own C++ time); step(n): {1e6 * (step_n - cpp):.1f} us")


if __name__ == "__main__":
    sys.exit(main())
