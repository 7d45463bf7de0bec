"""Long validation (label `long`, opt-in: scripts/test.sh --long): the paper's pile, 4000 disks
in a 120 d box (Deboeuf et al. 2005, Sec. II), deposited and tilted to the avalanche at the
paper's rate. About 5 minutes on one core. Checks invariants at full size and prints our numbers
beside the paper's (C ≈ 0.785, Z ≈ 3.46, thickness ≈ 35 d, θ_r ≈ 15°, θ_a ≈ 21°)."""
import json
import pathlib
import tempfile
import unittest

import h5py
import numpy as np

from unjam_cli import read_series, unjam


class PaperSizePile(unittest.TestCase):
    def test_deposit_and_tilt_4000_disks(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            (root / "pile.toml").write_text('preset = "paper"\nname = "pile"\n')
            unjam("deposit", root / "pile.toml", "-o", root / "pile", "-q")
            pile = json.loads((root / "pile" / "summary.json").read_text())
            last = read_series(root / "pile")[-1]
            with h5py.File(root / "pile" / "pile.h5") as f:
                weight = float(np.sum(f["disks"]["m"][:])) * f.attrs["gravity"]
            # At rest (SPEC §3) without overlap above 1e-3 d; the walls carry the weight to the
            # solver tolerance (QM/16: relative residuals below ~3e-3).
            self.assertLess(last["ek"], 1e-8)
            self.assertLess(pile["max_overlap"], 1e-3)
            walls_y = last["wall_bottom_fy"] + last["wall_left_fy"] + last["wall_right_fy"]
            self.assertAlmostEqual(-walls_y / weight, 1.0, delta=3e-3)
            # Geometry: N = 4000 disks of mean area 0.796 d² in L = 120 d give a thickness of
            # 26.5 d / C, so the thickness and C must agree: this checks the surface and V.
            self.assertAlmostEqual(pile["thickness"] * pile["solid_fraction"],
                                   4000 * np.pi / 4 * (1 + 1 / 75) / 120, delta=0.3)
            (root / "tilt.toml").write_text(
                'preset = "paper"\nname = "tilt"\n[pile]\nfile = "%s"\n[protocol]\npreset = "tilt"\n'
                % (root / "pile" / "pile.h5"))
            unjam("run", root / "tilt.toml", "-o", root / "tilt", "-q")
            tilt = json.loads((root / "tilt" / "summary.json").read_text())
        print(f"\n4000 disks: C = {pile['solid_fraction']:.4f} (paper 0.785), "
              f"Z = {pile['coordination']:.3f} (3.46), thickness = {pile['thickness']:.1f} d (35), "
              f"theta_a = {tilt['theta_a']:.2f} (21), theta_r = {tilt['theta_r']:.2f} (15)")
        # A 4000-disk pile with mu = 0.5 avalanches between the paper's extremes of its 50
        # piles (theta_rev = 18 lies below all of them, 21 is the mean) widened by the
        # detector's definition: an onset between 12 and 30 degrees, repose below it.
        self.assertTrue(12 < tilt["theta_a"] < 30, tilt)
        self.assertLess(tilt["theta_r"], tilt["theta_a"] + 0.5)
        self.assertEqual(tilt["unconverged_steps"], 0)


if __name__ == "__main__":
    unittest.main()
