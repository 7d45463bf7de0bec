"""Checks an unjam snapshot with h5py, independently of the C++ reader.

usage: check_snapshot.py FILE N_DISKS N_CONTACTS H   (exit status 0 when every check holds)
"""
import sys

import h5py
import numpy as np


def main(path, n_disks, n_contacts, h):
    with h5py.File(path, "r") as f:
        assert f.attrs["format"] == b"unjam-snapshot", f.attrs["format"]
        assert f.attrs["h"] == h
        for key in ("box_length", "gravity", "tilt_deg", "step", "time", "version"):
            assert key in f.attrs, key
        for name in ("x", "y", "phi", "vx", "vy", "w", "r", "m", "inv_m", "inv_i"):
            assert f["disks"][name].shape == (n_disks,), name
            assert f["disks"][name].dtype == np.dtype("<f8"), name
        c = f["contacts"]
        for name in ("a", "b", "nx", "ny", "ra", "rb", "ca", "cb", "gap", "mu", "inv_w_nn",
                     "inv_w_tt", "rn", "rt", "status"):
            assert c[name].shape == (n_contacts,), name
        rn, rt, mu, status = c["rn"][()], c["rt"][()], c["mu"][()], c["status"][()]
        a, b = c["a"][()], c["b"][()]
        disk = a < n_disks  # disk-disk pairs have a < b; wall contacts a = N + wall, b a disk
        assert np.all(a[disk] < b[disk]) and np.all(a[~disk] < n_disks + 3) and np.all(b < n_disks)
        fo = f["forces"]
        # IEEE division is correctly rounded in numpy and C++ alike: equality is exact.
        assert np.array_equal(fo["N"][()], rn / h)
        assert np.array_equal(fo["T"][()], rt / h)
        slide = status == 2
        assert slide.any() and (status == 1).any() and (status == 0).any()
        # |T|/(μN) of a sliding contact is 1 up to the rounding of three operations.
        assert np.allclose(fo["mobilisation"][()][slide], 1.0, rtol=1e-14, atol=0)
        assert np.all(fo["mobilisation"][()][rn == 0] == 0)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]))
