"""Checks a ParaView snapshot (.vtm and its three binary .vtp blocks) and a .pvd written by unjam
against the HDF5 snapshot of the same World.

usage: check_vtk.py VTM PVD SNAPSHOT_H5 box|lab   (exit status 0 when every check holds)
The XML head is parsed by Python's ElementTree and the appended arrays decoded here by hand
(UInt64 block headers, zlib), as the VTK XML format defines them; the reference values come from
h5py: neither uses the C++ code under test.
"""
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

import h5py
import numpy as np

TYPES = {"Float64": "<f8", "Int32": "<i4", "Int64": "<i8"}


def read_vtp(path):
    """(the XML root, {(section, name): array}) of a binary appended .vtp."""
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData")
    head = raw[:start] + b"</VTKFile>"
    root = ET.fromstring(head)
    assert root.get("header_type") == "UInt64"
    assert root.get("compressor") == "vtkZLibDataCompressor"
    data = raw[raw.index(b"_", start) + 1:raw.rindex(b"</AppendedData>")]
    arrays = {}
    for section in ("FieldData", "PointData", "CellData", "Points", "Verts", "Lines"):
        node = root.find(f".//{section}")
        if node is None:
            continue
        for a in node.findall("DataArray"):
            assert a.get("format") == "appended"
            values = decode(data, int(a.get("offset")), TYPES[a.get("type")])
            comps = int(a.get("NumberOfComponents", "1"))
            arrays[(section, a.get("Name"))] = values.reshape(-1, comps) if comps > 1 else values
    return root, arrays


def decode(data, offset, dtype):
    blocks, _, _ = struct.unpack_from("<3Q", data, offset)
    sizes = struct.unpack_from(f"<{blocks}Q", data, offset + 24)
    at = offset + 24 + 8 * blocks
    out = b""
    for size in sizes:
        out += zlib.decompress(data[at:at + size])
        at += size
    return np.frombuffer(out, dtype=dtype)


def rotate(x, y, angle_deg):
    a = math.radians(angle_deg)
    return math.cos(a) * x - math.sin(a) * y, math.sin(a) * x + math.cos(a) * y


def check_disks(path, snap, turn):
    root, arr = read_vtp(path)
    d = snap["disks"]
    n = d["x"].shape[0]
    piece = root.find("PolyData/Piece")
    assert int(piece.get("NumberOfPoints")) == n and int(piece.get("NumberOfVerts")) == n
    assert np.array_equal(arr[("PointData", "id")], np.arange(n))
    assert np.array_equal(arr[("PointData", "radius")], d["r"][()])  # binary: exact
    assert np.array_equal(arr[("PointData", "angular_velocity")], d["w"][()])
    speed = np.hypot(d["vx"][()], d["vy"][()])
    assert np.allclose(arr[("PointData", "speed")], speed, rtol=1e-15, atol=0)
    vx, vy = rotate(d["vx"][()], d["vy"][()], turn)
    x, y = rotate(d["x"][()], d["y"][()], turn)
    assert np.allclose(arr[("PointData", "velocity")][:, :2], np.column_stack([vx, vy]),
                       rtol=1e-12, atol=1e-15)
    assert np.allclose(arr[("Points", "Points")][:, :2], np.column_stack([x, y]), rtol=1e-12,
                       atol=1e-15)
    assert np.array_equal(arr[("Verts", "connectivity")], np.arange(n))
    assert np.array_equal(arr[("Verts", "offsets")], np.arange(1, n + 1))
    assert arr[("FieldData", "theta_g")][0] == snap.attrs["tilt_deg"]
    return x, y


def check_contacts(path, snap, turn, walls, centres):
    root, arr = read_vtp(path)
    d, c = snap["disks"], snap["contacts"]
    n = d["x"].shape[0]
    a, b = c["a"][()], c["b"][()]
    mine = np.nonzero((a >= n) == walls)[0]
    cd = lambda name: arr[("CellData", name)]
    piece = root.find("PolyData/Piece")
    assert int(piece.get("NumberOfLines")) == len(mine)
    assert np.array_equal(cd("id"), mine)
    assert np.array_equal(cd("a"), a[mine]) and np.array_equal(cd("b"), b[mine])
    assert np.array_equal(cd("wall"), a[mine] - n if walls else -np.ones(len(mine)))
    h = snap.attrs["h"]
    rn, rt = c["rn"][()][mine] / h, c["rt"][()][mine] / h
    assert np.array_equal(cd("N"), rn) and np.array_equal(cd("T"), rt)
    assert np.array_equal(cd("status"), c["status"][()][mine])
    for name in ("slip", "slip_total"):  # the snapshot's accumulated slips, bit for bit
        assert np.array_equal(cd(name), c[name][()][mine])
    nx, ny = c["nx"][()][mine], c["ny"][()][mine]
    rx, ry = rotate(nx, ny, turn)
    assert np.allclose(cd("normal")[:, :2], np.column_stack([rx, ry]), rtol=1e-12, atol=1e-15)
    fx, fy = rotate(rn * nx - rt * ny, rn * ny + rt * nx, turn)  # N n + T t, t = (-n_y, n_x)
    assert np.allclose(cd("force")[:, :2], np.column_stack([fx, fy]), rtol=1e-12, atol=1e-9)
    xyz = arr[("Points", "Points")]
    conn = arr[("Lines", "connectivity")].reshape(-1, 2)
    assert np.array_equal(arr[("Lines", "offsets")], 2 * np.arange(1, len(mine) + 1))
    cx, cy = centres
    if not walls:  # lines between disk centres; the points are the disks
        assert np.array_equal(conn, np.column_stack([a[mine], b[mine]]))
        assert np.allclose(xyz[:, 0], cx, rtol=1e-12, atol=1e-15)
        return
    length = snap.attrs["box_length"]
    for k, (foot, centre) in enumerate(conn):
        w, disk = a[mine][k] - n, b[mine][k]
        px, py = d["x"][disk], d["y"][disk]
        expected = {0: (px, 0.0), 1: (0.0, py), 2: (length, py)}[w]  # in the box frame
        fx, fy = rotate(*expected, turn)
        assert abs(xyz[foot, 0] - fx) < 1e-12 and abs(xyz[foot, 1] - fy) < 1e-12
        assert abs(xyz[centre, 0] - cx[disk]) < 1e-12 and abs(xyz[centre, 1] - cy[disk]) < 1e-12


def check_vtm(path, snap, frame):
    root = ET.parse(path).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "vtkMultiBlockDataSet"
    sets = root.findall("vtkMultiBlockDataSet/DataSet")
    assert [s.get("name") for s in sets] == ["disks", "contacts", "wall_contacts"]
    files = [os.path.join(os.path.dirname(path), s.get("file")) for s in sets]
    turn = -snap.attrs["tilt_deg"] if frame == "lab" else 0.0
    centres = check_disks(files[0], snap, turn)
    check_contacts(files[1], snap, turn, False, centres)
    check_contacts(files[2], snap, turn, True, centres)


def check_pvd(path, expected):
    root = ET.parse(path).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "Collection"
    sets = root.findall("Collection/DataSet")
    assert [(float(s.get("timestep")), s.get("file")) for s in sets] == expected


if __name__ == "__main__":
    with h5py.File(sys.argv[3], "r") as snapshot:
        check_vtm(sys.argv[1], snapshot, sys.argv[4])
    check_pvd(sys.argv[2], [(0.0, "pile_0.vtm"), (0.1, "pile_1.vtm"), (22.5, "a&b.vtm")])
