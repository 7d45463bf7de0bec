"""Checks a .vtp and a .pvd written by unjam against the snapshot of the same World.

usage: check_vtk.py VTP PVD SNAPSHOT_H5   (exit status 0 when every check holds)
The XML is parsed by Python's ElementTree, the reference values come from h5py: neither uses
the C++ code under test.
"""
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def arrays(node):
    out = {}
    for a in node.findall("DataArray"):
        comps = int(a.get("NumberOfComponents", "1"))
        values = np.array([float(v) for v in a.text.split()])
        out[a.get("Name")] = values.reshape(-1, comps) if comps > 1 else values
    return out


def check_vtp(path, snap):
    root = ET.parse(path).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "PolyData"
    piece = root.find("PolyData/Piece")
    d, c = snap["disks"], snap["contacts"]
    n, nc = d["x"].shape[0], c["a"].shape[0]
    a, b = c["a"][()], c["b"][()]
    wall = a >= n
    points = n + int(wall.sum())
    assert int(piece.get("NumberOfPoints")) == points
    assert int(piece.get("NumberOfLines")) == nc
    pd = arrays(piece.find("PointData"))
    assert pd["radius"].shape == (points,) and pd["velocity"].shape == (points, 3)
    assert pd["angular_velocity"].shape == (points,) and pd["body"].shape == (points,)
    assert np.array_equal(pd["radius"][:n], d["r"][()])  # round-trip text: exact
    assert np.array_equal(pd["velocity"][:n, 0], d["vx"][()])
    assert np.array_equal(pd["angular_velocity"][:n], d["w"][()])
    cd = arrays(piece.find("CellData"))
    for name in ("N", "T", "mobilisation", "status"):
        assert cd[name].shape == (nc,), name
    h = snap.attrs["h"]
    assert np.array_equal(cd["N"], c["rn"][()] / h)
    assert np.array_equal(cd["T"], c["rt"][()] / h)
    assert np.array_equal(cd["status"], c["status"][()])
    xyz = arrays(piece.find("Points"))["Points"]
    assert xyz.shape == (points, 3)
    assert np.array_equal(xyz[:n, 0], d["x"][()]) and np.array_equal(xyz[:n, 1], d["y"][()])
    lines = arrays(piece.find("Lines"))
    conn = lines["connectivity"].astype(int).reshape(-1, 2)
    assert np.array_equal(lines["offsets"], 2 * np.arange(1, nc + 1))
    assert np.array_equal(conn[~wall, 0], a[~wall]) and np.array_equal(conn[:, 1], b)
    check_feet(xyz, conn[wall], a[wall] - n, snap.attrs["box_length"])


def check_feet(xyz, conn, walls, length):
    """A wall line runs from the foot of the perpendicular on the wall to the disk centre."""
    for (foot, centre), w in zip(conn, walls):
        f, p = xyz[foot], xyz[centre]
        if w == 0:  # bottom y = 0
            assert f[1] == 0 and f[0] == p[0]
        else:  # left x = 0 or right x = L
            assert f[0] == (0 if w == 1 else length) and f[1] == p[1]


def check_pvd(path, expected):
    root = ET.parse(path).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "Collection"
    sets = root.findall("Collection/DataSet")
    assert [(float(s.get("timestep")), s.get("file")) for s in sets] == expected


if __name__ == "__main__":
    with h5py.File(sys.argv[3], "r") as snapshot:
        check_vtp(sys.argv[1], snapshot)
    check_pvd(sys.argv[2], [(0.0, "pile_0.vtp"), (0.1, "pile_1.vtp"), (22.5, "a&b.vtp")])
