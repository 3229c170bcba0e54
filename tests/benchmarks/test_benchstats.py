#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""The report's statistics against hand computations on fixed inputs (run by ctest)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "benchmarks", "report"))
import benchstats as bs  # noqa: E402

INF = float("inf")


class MedianAndInterval(unittest.TestCase):
    def test_binomial_half_cdf(self):
        # P(B <= 1), n = 10: (1 + 10) / 1024
        self.assertAlmostEqual(bs.binomial_half_cdf(10, 1), 11 / 1024.0)
        self.assertEqual(bs.binomial_half_cdf(10, -1), 0.0)
        self.assertAlmostEqual(bs.binomial_half_cdf(10, 10), 1.0)

    def test_indices_n20(self):
        # n = 20: P(B <= 3) = (1 + 20 + 190 + 1140) / 2^20 = 1351 / 1048576, coverage of k = 4 is
        # 1 - 2 * 1351 / 1048576 = 0.99742 >= 0.99; P(B <= 4) = 6196 / 2^20, coverage of k = 5 is 0.98818 < 0.99.
        self.assertEqual(bs.median_ci_indices(20, 0.99), (4, 17))
        # 95 %: P(B <= 5) = 21700 / 2^20 -> k = 6 covers 0.9586; P(B <= 6) = 60460 / 2^20 -> k = 7 covers 0.8847.
        self.assertEqual(bs.median_ci_indices(20, 0.95), (6, 15))

    def test_indices_small_n(self):
        # n = 7: the widest interval [x_(1), x_(7)] covers 1 - 2 / 128 = 0.984 < 0.99: undefined.
        self.assertIsNone(bs.median_ci_indices(7, 0.99))
        # n = 8: 1 - 2 / 256 = 0.992 >= 0.99, and k = 2 covers 1 - 2 * 9 / 256 = 0.93: (1, 8).
        self.assertEqual(bs.median_ci_indices(8, 0.99), (1, 8))
        # n = 10: k = 1 covers 0.998, k = 2 covers 1 - 22 / 1024 = 0.9785.
        self.assertEqual(bs.median_ci_indices(10, 0.99), (1, 10))

    def test_median_ci_with_unsolved_runs(self):
        # 20 runs: costs 1..17 (shuffled) and 3 unsolved. Sorted: 1..17, inf, inf, inf.
        values = [5, 17, 3, INF, 9, 1, 12, 14, INF, 2, 8, 16, 4, 11, 6, INF, 13, 7, 10, 15]
        m, lo, hi = bs.median_ci(values, 0.99)
        self.assertEqual(m, 10.5)  # mean of x_(10) = 10 and x_(11) = 11
        self.assertEqual(lo, 4)  # x_(4)
        self.assertEqual(hi, 17)  # x_(17)
        # Two more unsolved (replacing 16 and 17): x_(17) is now inf, the median still finite.
        values2 = [INF if v in (16, 17) else v for v in values]
        m2, lo2, hi2 = bs.median_ci(values2, 0.99)
        self.assertEqual((m2, lo2), (10.5, 4))
        self.assertTrue(math.isinf(hi2))

    def test_median_infinite_when_most_runs_fail(self):
        m, lo, hi = bs.median_ci([1.0, INF, INF, INF, 2.0, INF, INF, INF], 0.99)
        self.assertTrue(math.isinf(m))
        self.assertEqual(lo, 1.0)
        self.assertTrue(math.isinf(hi))

    def test_median_odd_and_small(self):
        m, lo, hi = bs.median_ci([3.0, 1.0, 2.0], 0.99)
        self.assertEqual(m, 2.0)
        self.assertTrue(math.isnan(lo) and math.isnan(hi))
        self.assertTrue(math.isinf(bs.median([1.0, INF])))


class CostAndSuccessOverTime(unittest.TestCase):
    def test_cost_at_merges_progress_first_solution_and_final_cost(self):
        progress = [(0.1, None), (0.2, 5.0), (0.3, 4.0)]
        self.assertTrue(math.isinf(bs.cost_at(0.05, progress, 0.15, 6.0, 1.0, 3.0)))
        self.assertEqual(bs.cost_at(0.15, progress, 0.15, 6.0, 1.0, 3.0), 6.0)  # first solution before a sample
        self.assertEqual(bs.cost_at(0.25, progress, 0.15, 6.0, 1.0, 3.0), 5.0)
        self.assertEqual(bs.cost_at(0.5, progress, 0.15, 6.0, 1.0, 3.0), 4.0)
        self.assertEqual(bs.cost_at(1.0, progress, 0.15, 6.0, 1.0, 3.0), 3.0)  # end of the run
        # A planner without progress (RRTConnect): a step at its first (and only) solution.
        self.assertTrue(math.isinf(bs.cost_at(0.01, [], 0.02, 2.5, 0.02, 2.5)))
        self.assertEqual(bs.cost_at(0.02, [], 0.02, 2.5, 0.02, 2.5), 2.5)
        # Unsolved: infinite throughout.
        self.assertTrue(math.isinf(bs.cost_at(10.0, [], None, None, 1.0, None)))

    def test_success_rate(self):
        times = [0.1, None, 0.3, 0.2]
        self.assertEqual(bs.success_rate_at(0.05, times), 0.0)
        self.assertEqual(bs.success_rate_at(0.2, times), 0.5)
        self.assertEqual(bs.success_rate_at(1.0, times), 0.75)

    def test_ratio(self):
        self.assertEqual(bs.ratio(1.0, 4.0), 0.25)
        self.assertTrue(math.isnan(bs.ratio(INF, INF)))
        self.assertEqual(bs.ratio(1.0, INF), 0.0)
        self.assertTrue(math.isinf(bs.ratio(INF, 2.0)))


class SampledFirstSolution(unittest.TestCase):
    def test_first_exact_solution_sample_bounds_the_solve_time(self):
        # Two runs of a planner that neither calls back nor stops (time_first_solution is its solve time, 1.05 s):
        # run 1's progress shows a solution from 0.003 s on, run 2's never (its time stays). Run 1's first cost is
        # then unknown.
        import sqlite3
        import tempfile
        import report
        with tempfile.TemporaryDirectory() as work:
            path = os.path.join(work, "r.db")
            db = sqlite3.connect(path)
            db.executescript("""
                CREATE TABLE experiments (id INTEGER, name TEXT, timelimit REAL);
                CREATE TABLE plannerConfigs (id INTEGER, name TEXT);
                CREATE TABLE runs (id INTEGER, experimentid INTEGER, plannerid INTEGER, time REAL,
                                   time_first_solution REAL, first_solution_cost REAL, best_cost REAL);
                CREATE TABLE progress (runid INTEGER, time REAL, exact_solution BOOLEAN);
                INSERT INTO experiments VALUES (1, 'p', 1.0);
                INSERT INTO plannerConfigs VALUES (1, 'geometric_AORRTC');
                INSERT INTO runs VALUES (1, 1, 1, 1.05, 1.05, 2.0, 2.0), (2, 1, 1, 1.04, 1.04, 3.0, 3.0);
                INSERT INTO progress VALUES (1, 0.001, 0), (1, 0.002, 0), (1, 0.003, 1), (1, 0.004, 1),
                                            (2, 0.001, 0), (2, 0.002, 0);
            """)
            db.commit()
            db.close()
            runs = report.load(path)["p"]["planners"]["AORRTC"]
        self.assertEqual([r["tfs"] for r in runs], [0.003, 1.04])
        self.assertEqual([r["first_cost"] for r in runs], [None, 3.0])


if __name__ == "__main__":
    unittest.main()
