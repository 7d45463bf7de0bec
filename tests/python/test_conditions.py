"""The report's conditions of an ensemble and its flags on rows outside the paper's band, on a
small ensemble directory written here by hand (the numbers in the checks are the ones written)."""

import contextlib
import io
import json
import math
import os
import tempfile
import unittest

from unjam import conditions, paper, report

QUICK_CONFIG = """name = "tilt_pile000"
[pile]
disks = 1000
box_length = 60.0
[contact]
mu_grain = 0.5
[time]
h = 0.0002
[solver]
tol = 0.0001666
[protocol]
preset = "tilt"
rate = 0.01
"""


def write_ensemble(root, piles=2, seconds=(1800.0, 900.0)):
    """ensemble.json and .toml, and per pile a deposit and a tilt run with a config, a
    provenance and a timing.csv whose last wall_seconds is seconds[kind]."""
    entries = []
    for k in range(piles):
        for protocol, wall in zip(("deposit", "tilt"), seconds):
            rel = f"{protocol}/pile{k:03d}"
            run = os.path.join(root, rel)
            os.makedirs(run)
            with open(os.path.join(run, "config.toml"), "w") as f:
                f.write(QUICK_CONFIG)
            with open(os.path.join(run, "provenance.json"), "w") as f:
                json.dump({"git_revision": "0123abcd", "version": "9.9"}, f)
            if k == 0:  # pile 1 unfinished: the engine writes summary.json at completion
                with open(os.path.join(run, "summary.json"), "w") as f:
                    json.dump({"status": "complete"}, f)
            with open(os.path.join(run, "timing.csv"), "w") as f:
                f.write(f"step,wall_seconds,step_ms\n10,1.5,0.1\n20,{wall},0.1\n")
            entries.append({"name": f"{protocol}_pile{k:03d}", "pile": k, "protocol": protocol,
                            "dir": rel})
    with open(os.path.join(root, "ensemble.json"), "w") as f:
        json.dump({"runs": entries}, f)
    with open(os.path.join(root, "ensemble.toml"), "w") as f:
        f.write('base = "quick"\npiles = 2\nmaster_seed = 0\nprotocols = ["tilt"]\n')


def quantity(label):
    return next(q for q in paper.QUANTITIES if q.label == label)


def row(label, value, spread):
    return paper.Row(quantity(label), paper.Measurement(value, spread, 8, "tilt"))


class Conditions(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        write_ensemble(self.tmp.name)
        self.c = conditions.read_conditions(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_values_from_the_files(self):
        c = self.c
        self.assertEqual((c.disks, c.box_length, c.mu, c.rate, c.h, c.tol),
                         (1000, 60.0, 0.5, 0.01, 0.0002, 0.0001666))
        self.assertEqual((c.revision, c.version, c.base), ("0123abcd", "9.9", "quick"))
        self.assertEqual((c.piles, c.runs, c.complete), (2, 4, 2))
        self.assertEqual(c.wall_seconds, 2 * (1800.0 + 900.0))  # the last rows, summed
        self.assertEqual(c.protocols, ["tilt"])

    def test_lines_name_what_differs_from_the_paper(self):
        text = "\n".join(self.c.lines())
        self.assertIn("N            1000 (paper: 4000) disks", text)
        self.assertIn("rate         0.01 (paper: 0.001) °/step", text)
        self.assertIn("μ            0.5\n", text)  # the paper's: no remark
        self.assertIn("wall time    1.50 h", text)  # 5400 s
        self.c.wall_seconds = 90.0
        self.assertIn("wall time    1.5 min", "\n".join(self.c.lines()))

    def test_only_the_complete_piles(self):
        # write_ensemble: pile 0's deposit and tilt complete, pile 1's both running
        c = conditions.read_conditions(self.tmp.name, only_complete_piles=True)
        self.assertEqual((c.piles, c.listed_piles, c.runs, c.complete), (1, 2, 2, 2))
        self.assertEqual(c.wall_seconds, 1800.0 + 900.0)
        self.assertIn("piles        1 (paper: 50), the complete ones of 2 listed",
                      "\n".join(c.lines()))
        self.assertNotIn("the complete ones", "\n".join(self.c.lines()))  # all piles counted

    def test_times_are_summed_over_the_processes_of_a_resumed_run(self):
        # The first process of a run wrote rows up to 15 s of wall time (12.5 s of CPU) and was
        # killed; its resumption counts from 0 again and wrote rows up to 30 s (25 s), the last
        # row cut short: the run took 15 + 30 s of wall time and 12.5 + 25 s of CPU.
        path = os.path.join(self.tmp.name, "resumed.csv")
        with open(path, "w") as f:
            f.write("step,wall_seconds,cpu_seconds,step_ms\n10,4,3,1\n20,12,10,1\n"
                    "30,15,12.5,1\n30,5,4,1\n40,30,25,1\n50,3")
        wall, cpu = conditions._timing_seconds(path)
        self.assertEqual((wall, cpu), (15.0 + 30.0, 12.5 + 25.0))
        self.assertEqual(self.c.cpu_seconds, 0.0)  # timing.csv without the column
        self.assertIn("CPU time     0.0 s summed over the runs (not recorded by this program)",
                      "\n".join(self.c.lines()))
        self.c.cpu_seconds = 7200.0
        self.assertIn("CPU time     2.00 h summed over the runs\n", "\n".join(self.c.lines()) + "\n")

    def test_flags_with_the_known_reason(self):
        rows = [row("avalanche angle θ_a", 25.0, 1.0),  # 24 > 22.5: outside
                row("repose angle θ_r", 17.0, 0.6),  # 16.4 <= 16.5: touches the band
                row("maximal density of critical contacts ν_c", 0.20, 0.02),  # 18 % > 10 %
                row("a in σ_T/σ_N ≈ a tanθ (first loading)", 0.5, math.nan)]  # < 0.7
        notes = conditions.flag_rows(rows, self.c)
        self.assertEqual(sorted(notes), sorted(["avalanche angle θ_a",
                                                "maximal density of critical contacts ν_c",
                                                "a in σ_T/σ_N ≈ a tanθ (first loading)"]))
        self.assertIn("[19.5, 22.5]°", notes["avalanche angle θ_a"])
        self.assertIn("10× the paper's 0.001:", notes["avalanche angle θ_a"])
        self.assertIn("N = 1000 disks in L = 60 d", notes["avalanche angle θ_a"])
        self.assertIn("[6, 10] %", notes["maximal density of critical contacts ν_c"])
        self.assertIn("tilt rate 0.01°/step", notes["maximal density of critical contacts ν_c"])
        # neither the rate nor N is known to move a, but the window study measured where it
        # comes from: that finding alone
        note = notes["a in σ_T/σ_N ≈ a tanθ (first loading)"]
        self.assertIn("measured (docs/results/window)", note)
        self.assertNotIn("× the paper's", note)  # no rate reason
        self.assertNotIn("no known reason", note)

    def test_the_papers_conditions_give_no_reason(self):
        c = self.c
        c.rate, c.disks, c.box_length = 0.001, 4000, 120.0
        notes = conditions.flag_rows([row("avalanche angle θ_a", 25.0, 1.0)], c)
        self.assertIn("no known reason", notes["avalanche angle θ_a"])

    def test_the_papers_conditions_give_the_measured_findings(self):
        # At the paper's conditions only MEASURED can explain a row: each flagged row below has
        # its study's finding and nothing about the conditions; a row inside the band has no note.
        c = self.c
        c.rate, c.disks, c.box_length = 0.001, 4000, 120.0
        rows = [row("initial coordination number Z", 3.25, 0.01),  # < 3.36
                row("maximal inertial number I_max", 5e-4, 3e-5),  # > 2e-5
                row("densification −ε_V after the cycles, θ_rev = 18°", 0.014, 0.002),  # > 2e-3
                row("compaction rate dε_V/dt, θ_rev = 10°", -1.4e-4, 5e-5),  # < −4e-5
                row("fabric anisotropy Λ, small cycles", 0.06, 0.01)]  # inside [0.03, 0.07]
        notes = conditions.flag_rows(rows, c)
        self.assertEqual(len(notes), 4)
        self.assertNotIn("fabric anisotropy Λ, small cycles", notes)
        where = {"initial coordination number Z": "docs/deposition.md",
                 "maximal inertial number I_max": "docs/results/inertial",
                 "densification −ε_V after the cycles, θ_rev = 18°": "cycle18_compaction.py",
                 "compaction rate dε_V/dt, θ_rev = 10°": "docs/results/rates"}
        for label, study in where.items():
            self.assertIn(study, notes[label])
            self.assertEqual(notes[label].count("measured ("), 1, label)  # one finding each
            self.assertNotIn("× the paper's", notes[label])  # no rate reason
            self.assertNotIn("N = ", notes[label])


class Refusal(unittest.TestCase):
    def test_a_directory_without_ensemble_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            os.makedirs(os.path.join(tmp, "some_run"))
            err = io.StringIO()
            with contextlib.redirect_stderr(err), self.assertRaises(SystemExit) as exit:
                report.main([tmp])
        self.assertEqual(exit.exception.code, 2)
        self.assertIn("is not an ensemble directory (no ensemble.json)", err.getvalue())
        self.assertFalse(os.path.exists(os.path.join(tmp, "report.html")))


if __name__ == "__main__":
    unittest.main()
