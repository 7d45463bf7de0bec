"""Does the heap creep after the rest that ends θ_r's measurement? (issue 9)

A tilt ends when E_k per grain falls below detector.rest_energy (1e-6 m̄ g d̄) after the
avalanche, and θ_r = θ_g − the surface slope then. The runs given here are tilts written as a
custom protocol, the `avalanche` segment (the same steps as `tilt`) followed by a `hold` at θ_a:
the hold's rows show what the slope does after the rest. Prints, per run, θ_r at the rest, the
slope angle θ = θ_g − atan(slope) 1000 steps later and at the end of the hold, and E_k there.

    PYTHONPATH=python /usr/bin/python3 docs/results/theta_r/rest_creep.py RUN...
"""
import sys

import numpy as np

from unjam import io


def creep(directory):
    run = io.load_run(directory)
    s = run.series
    hold = np.flatnonzero(s["segment"] == 1)
    later = hold[np.searchsorted(s["step"][hold], s["step"][hold[0]] + 1000)]
    return {"theta_r": run.summary["theta_r"], "later": s["theta"][later],
            "end": s["theta"][hold[-1]], "ek_end": s["ek"][hold[-1]],
            "hold_steps": int(s["step"][hold[-1]] - s["step"][hold[0]])}


def main(runs):
    changes = []
    for directory in runs:
        c = creep(directory)
        changes.append(c["end"] - c["theta_r"])
        print(f"{directory}: θ_r {c['theta_r']:.3f}°, 1000 steps later {c['later']:.3f}°, after "
              f"{c['hold_steps']} steps {c['end']:.3f}° (E_k {c['ek_end']:.1e} m̄ g d̄)")
    print(f"change of θ_r over the hold: {np.mean(changes):+.3f}° mean, "
          f"{np.max(np.abs(changes)):.3f}° largest")


if __name__ == "__main__":
    main(sys.argv[1:])
