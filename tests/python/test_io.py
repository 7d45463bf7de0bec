"""Reading run and ensemble directories."""

import json
import math
import os
import tempfile
import unittest

from unjam import io


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as handle:
        handle.write(text)


def write_run(directory, name, status, rows):
    """A run directory; status "unfinished" writes no summary.json, as the engine does
    before a run completes."""
    write(os.path.join(directory, name, "series.csv"), "step,theta_g,converged\n" + rows)
    if status == "unfinished":
        return
    summary = {"name": name, "protocol": "cycle18", "pile": int(name[-1]), "status": status,
               "steps": 10, "theta_a": None, "theta_r": None, "hash": ""}
    write(os.path.join(directory, name, "summary.json"), json.dumps(summary))


class ReadSeries(unittest.TestCase):
    def test_cells_and_partial_last_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "r", "series.csv")
            # a run still being written may end on half a row: it is dropped
            write(path, "step,theta,converged\n0,0.5,true\n10,nan,false\n20,0.7")
            series = io.read_series(path)
        self.assertEqual(list(series["step"]), [0.0, 10.0])
        self.assertEqual(list(series["converged"]), [1.0, 0.0])
        self.assertTrue(math.isnan(series["theta"][1]))


class LoadEnsemble(unittest.TestCase):
    def test_groups_and_skips(self):
        with tempfile.TemporaryDirectory() as tmp:
            write_run(tmp, "c_p1", "complete", "0,0,1\n10,0.01,1\n")
            write_run(tmp, "c_p0", "complete", "0,0,1\n10,0.01,1\n")
            write_run(tmp, "c_p2", "failed", "0,0,1\n")
            write_run(tmp, "c_p3", "unfinished", "0,0,1\n")
            entries = [{"name": n, "pile": int(n[-1]), "protocol": "cycle18", "dir": n}
                       for n in ("c_p1", "c_p0", "c_p2", "c_p3")]
            write(os.path.join(tmp, "ensemble.json"), json.dumps({"runs": entries}))
            ensemble = io.load_ensemble(tmp)
            with_running = io.load_ensemble(tmp, include_running=True)
            os.remove(os.path.join(tmp, "ensemble.json"))  # found by their summary.json
            scanned = io.load_ensemble(tmp)
        self.assertEqual([r.pile for r in ensemble.runs("cycle18")], [0, 1])
        self.assertEqual(sorted(n for n, _ in ensemble.skipped), ["c_p2", "c_p3"])
        self.assertEqual([r.pile for r in with_running.runs("cycle18")], [0, 1, 3])
        self.assertEqual([r.pile for r in scanned.runs("cycle18")], [0, 1])

    def test_only_complete_piles(self):
        # pile 0: a deposit and a tilt, both complete; pile 1: its deposit complete, its tilt
        # running. With only_complete_piles pile 1 is left out whole, its complete deposit too,
        # even with include_running.
        with tempfile.TemporaryDirectory() as tmp:
            entries = []
            for name, status in (("d_p0", "complete"), ("t_p0", "complete"),
                                 ("d_p1", "complete"), ("t_p1", "unfinished")):
                write_run(tmp, name, status, "0,0,1\n10,0.01,1\n")
                entries.append({"name": name, "pile": int(name[-1]), "dir": name,
                                "protocol": "deposit" if name[0] == "d" else "tilt"})
            write(os.path.join(tmp, "ensemble.json"), json.dumps({"runs": entries}))
            self.assertEqual(io.complete_piles(tmp), {0})
            everything = io.load_ensemble(tmp, include_running=True)
            complete = io.load_ensemble(tmp, include_running=True, only_complete_piles=True)
        self.assertEqual(everything.piles(), [0, 1])
        self.assertEqual(complete.piles(), [0])
        self.assertEqual(sorted(n for n, _ in complete.skipped), ["d_p1", "t_p1"])

    def test_geometry_from_config(self):
        with tempfile.TemporaryDirectory() as tmp:
            write(os.path.join(tmp, "config.toml"),
                  "[deposition]\nbox_length = 120\nd_min = 0.002\nd_max = 0.003\n")
            run = io.load_run(tmp)
        length, diameter = io.pile_geometry(run)
        self.assertEqual(length, 120.0)
        self.assertAlmostEqual(diameter, 0.0025)


if __name__ == "__main__":
    unittest.main()
