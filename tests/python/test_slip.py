"""unjam.slip against closed forms on hand-made inputs (no run needed)."""

import unittest

import numpy as np

from unjam.slip import slip_distribution, spearman, surface_height


class SlipAnalysis(unittest.TestCase):
    def test_spearman_of_monotone_and_reversed_series(self):
        # Any strictly increasing map keeps the ranks: +1; reversed: −1 (to rounding of corrcoef).
        u = np.array([0.3, 1.0, 2.5, 7.0, 7.5])
        self.assertAlmostEqual(spearman(u, np.exp(u)), 1.0, places=12)
        self.assertAlmostEqual(spearman(u, -u ** 3), -1.0, places=12)
        # Ties share their mean rank: ranks (0.5, 0.5, 2) against (0, 1, 2) give
        # corr = 0.866025... = √3/2 (the closed form of these three points).
        self.assertAlmostEqual(spearman([1, 1, 2], [0, 1, 2]), np.sqrt(3) / 2, places=12)
        self.assertTrue(np.isnan(spearman([1, 2], [3, 4])))  # fewer than 3 points

    def test_distribution_counts_every_contact_once(self):
        slip = np.array([0.0, 0.0, 1e-3, 2e-3, 0.05, 0.9, 1.0])
        rows, zero = slip_distribution(slip, bins_per_decade=5)
        self.assertEqual(zero, 2)
        self.assertEqual(rows[:, 2].sum(), 5)  # the 5 that slid, each in one bin
        self.assertAlmostEqual(rows[:, 3].sum(), 5 / 7, places=12)
        self.assertLessEqual(rows[0, 0], 1e-3)
        self.assertGreaterEqual(rows[-1, 1], 1.0)
        # Edges on the decade grid: log10 of each edge is a multiple of 1/5.
        np.testing.assert_allclose(np.log10(rows[:, 0]) * 5, np.round(np.log10(rows[:, 0]) * 5),
                                   atol=1e-9)

    def test_surface_height_is_the_highest_top_per_bin(self):
        # Bins of width 1 over L = 3: disks in bins 0 and 2, bin 1 empty (interpolated).
        x = np.array([0.5, 0.6, 2.5])
        y = np.array([1.0, 2.0, 4.0])
        r = np.array([0.5, 0.25, 0.5])
        centres, top = surface_height(x, y, r, 3.0, 1.0)
        np.testing.assert_array_equal(centres, [0.5, 1.5, 2.5])
        np.testing.assert_array_equal(top, [2.25, (2.25 + 4.5) / 2, 4.5])


if __name__ == "__main__":
    unittest.main()
