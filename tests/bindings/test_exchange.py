"""Piles to and from other codes (issue 11): CSV and LAMMPS round trips give the same bytes,
from Python and from `unjam convert`; bad files give one-line errors; HDF5 units."""
import pathlib
import unittest

import numpy as np

from engine_support import engine, pile, tmpdir, unjam

import unjam.io as uio


def read(path):
    return pathlib.Path(path).read_bytes()


class RoundTrips(unittest.TestCase):
    def test_csv_python_and_cli(self):
        with tmpdir() as tmp:
            engine.load(pile()).export_csv(f"{tmp}/a.csv")
            engine.load(f"{tmp}/a.csv").export_csv(f"{tmp}/b.csv")
            self.assertEqual(read(f"{tmp}/a.csv"), read(f"{tmp}/b.csv"))
            unjam("convert", pile(), f"{tmp}/c.csv")
            unjam("convert", f"{tmp}/c.csv", f"{tmp}/c.h5")
            unjam("convert", f"{tmp}/c.h5", f"{tmp}/d.csv")
            self.assertEqual(read(f"{tmp}/a.csv"), read(f"{tmp}/c.csv"))
            self.assertEqual(read(f"{tmp}/c.csv"), read(f"{tmp}/d.csv"))
            # The disks survive exactly (the contacts are not in a CSV pile).
            a, b = engine.load(pile()).disks, engine.load(f"{tmp}/c.h5").disks
            for name in a:
                np.testing.assert_array_equal(a[name], b[name], name)

    def test_minimal_csv_from_another_code(self):
        with tmpdir() as tmp:
            pathlib.Path(f"{tmp}/o.csv").write_text(
                "x,y,r\n0.001,0.001,0.001\n0.0031,0.00105,0.00105\n")
            w = engine.load(f"{tmp}/o.csv", box_length=0.01, density=2500.0)
            self.assertEqual(w.disks["m"][0], 2500.0 * np.pi * 0.001 * 0.001)
            w.export_csv(f"{tmp}/a.csv")
            engine.load(f"{tmp}/a.csv").export_csv(f"{tmp}/b.csv")
            self.assertEqual(read(f"{tmp}/a.csv"), read(f"{tmp}/b.csv"))
            unjam("convert", f"{tmp}/o.csv", f"{tmp}/c.csv", "--box-length", "0.01",
                  "--density", "2500")
            self.assertEqual(read(f"{tmp}/a.csv"), read(f"{tmp}/c.csv"))

    def test_lammps_python_and_cli(self):
        with tmpdir() as tmp:
            engine.load(pile()).export_lammps(f"{tmp}/a.data")
            text = read(f"{tmp}/a.data").decode()
            self.assertIn("Atoms # sphere", text)
            self.assertIn("80 atoms", text)
            w = engine.load(f"{tmp}/a.data")
            w.export_lammps(f"{tmp}/b.data")
            engine.load(f"{tmp}/b.data").export_lammps(f"{tmp}/c.data")
            self.assertEqual(read(f"{tmp}/b.data"), read(f"{tmp}/c.data"))
            self.assertEqual(read(f"{tmp}/a.data"), read(f"{tmp}/b.data"))
            unjam("convert", f"{tmp}/a.data", f"{tmp}/d.lmp")
            self.assertEqual(read(f"{tmp}/a.data"), read(f"{tmp}/d.lmp"))
            np.testing.assert_array_equal(w.disks["x"], engine.load(pile()).disks["x"])
            np.testing.assert_array_equal(w.disks["vx"], engine.load(pile()).disks["vx"])

    def test_lammps_with_offset_box(self):
        with tmpdir() as tmp:
            pathlib.Path(f"{tmp}/o.data").write_text(
                "from elsewhere\n\n2 atoms\n1 atom types\n\n-0.005 0.005 xlo xhi\n"
                "-0.001 0.01 ylo yhi\n-0.001 0.001 zlo zhi\n\nAtoms # sphere\n\n"
                "1 1 0.002 2600 -0.003 0.0 0\n2 1 0.002 2600 0.003 0.0 0\n")
            w = engine.load(f"{tmp}/o.data")
            self.assertEqual(w.box_length, 0.01)
            np.testing.assert_allclose(w.disks["x"], [0.002, 0.008], rtol=1e-15)
            np.testing.assert_allclose(w.disks["y"], [0.001, 0.001], rtol=1e-15)

    def test_contact_network_csv(self):
        with tmpdir() as tmp:
            w = engine.load(pile())
            w.export_contacts(f"{tmp}/c.csv")
            lines = read(f"{tmp}/c.csv").decode().splitlines()
            self.assertEqual(lines[0], "a,b,nx,ny,gap,mu,rn,rt,N,T,mobilisation,status")
            self.assertEqual(len(lines) - 1, len(w.contacts["a"]))
            unjam("convert", pile(), "--contacts", f"{tmp}/d.csv")
            self.assertEqual(read(f"{tmp}/c.csv"), read(f"{tmp}/d.csv"))
            col = np.loadtxt(f"{tmp}/c.csv", delimiter=",", skiprows=1)
            np.testing.assert_array_equal(col[:, 8], w.contacts["N"])


class BadFiles(unittest.TestCase):
    def bad(self, text, fragment, suffix=".csv", *args):
        with tmpdir() as tmp:
            path = pathlib.Path(tmp) / ("bad" + suffix)
            path.write_text(text)
            with self.assertRaises(ValueError) as cm:
                engine.load(path, *args)
            self.assertNotIn("\n", str(cm.exception))
            self.assertIn(fragment, str(cm.exception))
            p = unjam("convert", path, f"{tmp}/out.h5", check=False)
            self.assertEqual(p.returncode, 2)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
            self.assertIn(fragment, p.stderr)

    def test_bad_csv(self):
        self.bad("# box_length = 0.01\nx,y,r\n0.002,0.001,-0.001\n", "radius -0.001 m is not > 0")
        self.bad("# box_length = 0.01\nx,y,r\n0.002,0.001,nan\n", "not finite")
        self.bad("# box_length = 0.01\nx,y\n0.002,0.001\n", "no column 'r'")
        self.bad("# box_length = 0.01\nx,y,r\n0.002,0.001\n", "bad.csv:3: 2 fields for 3 columns")
        self.bad("x,y,r\n0.002,0.001,0.001\n", "no box length")
        self.bad("# box_length = 0.01\nx,y,r,m\n0.002,0.001,0.001,0\n", "mass 0 kg/m is not > 0")
        self.bad("# box_length = 0.001\nx,y,r\n0.002,0.001,0.001\n", "not inside the box")
        self.bad("# box_length = 0.01\nx,y,r\n0.002,0.001,abc\n", "'abc' is not a number")

    def test_bad_lammps(self):
        head = "t\n\n1 atoms\n1 atom types\n\n0 0.01 xlo xhi\n0 0.01 ylo yhi\n\nAtoms # sphere\n\n"
        self.bad(head + "1 1 -0.002 2600 0.005 0.001 0\n", "radius -0.001 m", ".data")
        self.bad(head + "1 1 0.002 0 0.005 0.001 0\n", "mass 0 kg/m", ".data")
        self.bad(head.replace("0 0.01 xlo", "0.01 0 xlo") + "1 1 0.002 2600 0.005 0.001 0\n",
                 "box length -0.01 m is not > 0", ".data")
        self.bad(head.replace("1 atoms", "2 atoms") + "1 1 0.002 2600 0.005 0.001 0\n",
                 "2 atoms declared, 1 in the Atoms section", ".data")


class Hdf5Layout(unittest.TestCase):
    def test_every_dataset_has_its_unit_and_load_snapshot_reads_it(self):
        s = uio.load_snapshot(pile())
        self.assertEqual(s.attrs["format"], "unjam-snapshot")
        self.assertIn("box_length: m", s.attrs["units"])
        expected = {f"disks/{n}" for n in s.disks} | {f"contacts/{n}" for n in s.contacts} | \
            {f"forces/{n}" for n in s.forces}
        self.assertEqual(set(s.units), expected)
        self.assertEqual(s.units["disks/x"], "m")
        self.assertEqual(s.units["contacts/rn"], "N s/m")
        w = engine.load(pile())
        np.testing.assert_array_equal(s.disks["x"], w.disks["x"])
        np.testing.assert_array_equal(s.contacts["rn"], w.contacts["rn"])
        self.assertEqual(s.run_state, b"")  # a pile carries no protocol position


if __name__ == "__main__":
    unittest.main()
