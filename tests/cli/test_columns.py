"""The interface between the program and python/unjam has one source, the C++ tables: the
checked-in python/unjam/columns.json is `unjam columns --json`, and a run's series.csv header is
the columns python/unjam reads."""
import json
import pathlib
import sys
import unittest

from unjam_cli import read_series, tiny_pile, unjam

PYTHON = pathlib.Path(__file__).resolve().parents[2] / "python"
sys.path.insert(0, str(PYTHON))
from unjam import columns  # noqa: E402


class Columns(unittest.TestCase):
    def test_checked_in_table_is_the_programs(self):
        printed = unjam("columns", "--json").stdout
        self.assertEqual(printed, (PYTHON / "unjam" / "columns.json").read_text(),
                         "regenerate: unjam columns --json > python/unjam/columns.json")

    def test_series_header_is_the_python_columns(self):
        run, _ = tiny_pile(1)
        header = list(read_series(run)[0].keys())
        expected = columns.INDEX_COLUMNS + columns.OBSERVABLE_COLUMNS + columns.SOLVER_COLUMNS
        self.assertEqual(tuple(header), expected)

    def test_catalogue_angles_are_the_papers(self):
        # Deboeuf et al. 2005: cycles at θ_rev = 10° and 18° (Fig. 2); relaxations at 3, 11,
        # 16, 18 and 20° (Fig. 4).
        self.assertEqual(columns.CYCLE_PROTOCOLS, {"cycle10": 10.0, "cycle18": 18.0})
        self.assertEqual(sorted(columns.RELAX_PROTOCOLS.values()), [3.0, 11.0, 16.0, 18.0, 20.0])
        table = json.loads(unjam("columns", "--json").stdout)
        self.assertEqual(len(table["columns"]), 6 + 49 + 6)  # index, observables (window, slips), solver


if __name__ == "__main__":
    unittest.main()
