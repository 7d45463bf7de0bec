"""The report on a synthetic ensemble: every figure file and a value in every table row."""

import contextlib
import csv
import io
import os
import tempfile
import unittest

import synthetic
from unjam import paper, report

FIGURES = [f"fig{n:02d}.{ext}" for n in range(2, 16) for ext in ("png", "pdf")]


def read_table(directory):
    with open(os.path.join(directory, "report.csv"), newline="") as handle:
        return list(csv.DictReader(handle))


class FullReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        synthetic.make_ensemble(cls.tmp.name, piles=3)
        with contextlib.redirect_stdout(io.StringIO()) as out:
            report.main([cls.tmp.name])
        cls.printed = out.getvalue().strip()
        cls.table = {row["quantity"]: row for row in read_table(cls.tmp.name)}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_prints_the_report_path(self):
        self.assertEqual(self.printed, os.path.join(self.tmp.name, "report.html"))

    def test_all_figures(self):
        for name in FIGURES:
            path = os.path.join(self.tmp.name, "figures", name)
            self.assertTrue(os.path.exists(path), name)
            self.assertGreater(os.path.getsize(path), 5000, name)  # not an empty canvas
        with open(os.path.join(self.tmp.name, "report.html")) as handle:
            page = handle.read()
        for n in range(2, 16):
            self.assertIn(f'src="figures/fig{n:02d}.png"', page)

    def test_every_row_has_a_value(self):
        self.assertEqual(len(self.table), len(paper.QUANTITIES))
        for name, row in self.table.items():
            self.assertNotEqual(row["value"], "", name)
            self.assertFalse(row["ours"].startswith("n/a"), name)

    def test_known_values(self):
        # the synthetic piles have mean θ_a = 21°, θ_r = 15° exactly, a = 0.8 (up to the
        # pile offsets, which average out), thickness 35 d̄
        def value(label):
            return float(self.table[label]["value"])
        self.assertAlmostEqual(value("avalanche angle θ_a"), synthetic.THETA_A, places=6)
        self.assertAlmostEqual(value("repose angle θ_r"), synthetic.THETA_R, places=6)
        # C, Z and the thickness come from the deposition summaries (mean offset 0)
        self.assertAlmostEqual(value("pile thickness"), synthetic.THICKNESS, places=4)
        self.assertEqual(self.table["pile thickness"]["source"], "deposit summaries")
        self.assertAlmostEqual(value("initial coordination number Z"), 3.46, places=6)
        # a: θ of pile k carries an offset of ±0.02° which biases the fit by < 0.5 %
        self.assertAlmostEqual(value("a in σ_T/σ_N ≈ a tanθ (first loading)"), synthetic.A,
                               delta=0.004)
        # the window's row fits its own column (A_WINDOW), not the whole pile's
        self.assertAlmostEqual(
            value("a in σ_T/σ_N ≈ a tanθ (first loading), interior window"),
            synthetic.A_WINDOW, delta=0.004)
        for rev, rate in synthetic.COMPACTION.items():
            label = f"compaction rate dε_V/dt, θ_rev = {rev:g}°"
            # ε_V = rate·t plus a dilation bump above θ_r (θ_rev = 18° only) that tilts the
            # least-squares line by < 2 %
            self.assertAlmostEqual(value(label) / rate, 1.0, delta=0.02)


class PartialEnsemble(unittest.TestCase):
    def test_missing_protocols_give_reasons(self):
        with tempfile.TemporaryDirectory() as tmp:
            synthetic.make_ensemble(tmp, piles=2, protocols=("cycle18",), deposit=False)
            report.build_report(tmp)
            table = read_table(tmp)
            files = sorted(os.listdir(os.path.join(tmp, "figures")))
        self.assertEqual(files, sorted(FIGURES))
        by_name = {row["quantity"]: row["ours"] for row in table}
        self.assertEqual(by_name["repose angle θ_r"], "n/a (no tilt runs)")
        self.assertTrue(by_name["fabric anisotropy Λ, small cycles"].startswith("n/a (no"))
        self.assertFalse(by_name["initial coordination number Z"].startswith("n/a"))
        # without deposition summaries the thickness is V0 / (L d̄²) from config.toml
        self.assertTrue(by_name["pile thickness"].startswith("35 ± "), by_name["pile thickness"])
        for row in table:
            self.assertNotEqual(row["ours"], "", row["quantity"])


if __name__ == "__main__":
    unittest.main()
