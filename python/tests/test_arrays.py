"""Tests of the module's numpy side: points given as arrays, and Planner.solve_many.

Run by CTest like test_landsite.py (PYTHONPATH names the module's build folder). Every column
solve_many returns is compared with Planner.solve on the same target, which the other tests
check against known optima and the command line's records.
"""

import json
import math
import os
import pathlib
import threading
import unittest

import numpy as np

import landsite

SOURCE_DIR = pathlib.Path(
    os.environ.get("LANDSITE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
PAPER_MAP = SOURCE_DIR / "examples" / "paper_map.json"

COLUMNS = ("status", "x", "y", "theta", "offset", "bound", "clearance")


def columns_of(result):
    """The solve_many columns of one SolveResult, as solve_many documents them."""
    pose = result.pose
    nan = math.nan
    return {"status": int(result.status.value), "x": pose.t.x if pose else nan,
            "y": pose.t.y if pose else nan, "theta": pose.theta if pose else nan,
            "offset": result.offset, "bound": result.bound, "clearance": result.clearance}


def random_targets(scenario, count, seed):
    rng = np.random.default_rng(seed)
    lo = np.array([scenario.region.min.x, scenario.region.min.y])
    hi = np.array([scenario.region.max.x, scenario.region.max.y])
    return lo + rng.random((count, 2)) * (hi - lo)


class ArrayPointTest(unittest.TestCase):
    def test_vec2_from_arrays_of_any_numeric_dtype(self):
        self.assertEqual(landsite.Vec2(np.array([1.5, -2.0])), landsite.Vec2(1.5, -2.0))
        self.assertEqual(landsite.Vec2(np.array([3, 4], dtype=np.int32)), landsite.Vec2(3, 4))
        self.assertEqual(landsite.Vec2(np.float32(0.5) * np.ones(2, dtype=np.float32)),
                         landsite.Vec2(0.5, 0.5))

    def test_vec2_from_an_array_of_another_shape_is_an_error(self):
        for bad in (np.zeros(3), np.zeros((2, 1)), np.zeros((1, 2)), np.zeros(0)):
            with self.assertRaises(ValueError, msg=str(bad.shape)):
                landsite.Vec2(bad)

    def test_arrays_are_accepted_wherever_a_vec2_is(self):
        pose = landsite.Pose2(np.array([1.0, 2.0]), 0.0)
        self.assertEqual(pose.t, landsite.Vec2(1, 2))
        self.assertEqual(pose.apply(np.array([1.0, 0.0])), landsite.Vec2(2, 2))
        points = np.array([[0, 0], [2, 0], [2, 1], [0, 1]], dtype=float)
        self.assertEqual(landsite.ConvexPolygon.from_points(points).vertices(),
                         landsite.ConvexPolygon.from_points([tuple(p) for p in points]).vertices())

    def test_solve_takes_an_array_target_and_a_tuple_alike(self):
        scenario = landsite.load_scenario(PAPER_MAP)
        planner = landsite.Planner(scenario)
        target = np.array([scenario.target.x, scenario.target.y])
        by_array = planner.solve(target)
        by_tuple = planner.solve((scenario.target.x, scenario.target.y))
        self.assertEqual(by_array.pose.t, by_tuple.pose.t)
        self.assertEqual(by_array.pose.theta, by_tuple.pose.theta)
        self.assertEqual(by_array.offset, by_tuple.offset)


class SolveManyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scenario = landsite.load_scenario(PAPER_MAP)
        cls.planner = landsite.Planner(cls.scenario)
        cls.targets = random_targets(cls.scenario, 24, seed=8)
        cls.settings = landsite.SolveSettings(method=landsite.Method.sweep, headings=72)

    def assert_columns_match_solve(self, got, targets, settings):
        self.assertIsInstance(got, landsite.SolveManyResult)
        self.assertEqual(got._fields, COLUMNS)
        self.assertEqual(got.status.dtype, np.uint8)
        for name in COLUMNS[1:]:
            self.assertEqual(getattr(got, name).dtype, np.float64, msg=name)
        for name in COLUMNS:
            self.assertEqual(getattr(got, name).shape, (len(targets),), msg=name)
        reference = landsite.Planner(self.scenario)
        for i, target in enumerate(targets):
            expected = columns_of(reference.solve(tuple(target), settings))
            for name in COLUMNS:
                value = getattr(got, name)[i]
                if math.isnan(expected[name]):
                    self.assertTrue(math.isnan(value), msg=f"{name} of target {i}")
                else:
                    self.assertEqual(value, expected[name], msg=f"{name} of target {i}")

    def test_columns_equal_solve_target_by_target(self):
        got = self.planner.solve_many(self.targets, self.settings)
        self.assert_columns_match_solve(got, self.targets, self.settings)
        # Every pose is safe by verify (solve_many returns only verified poses).
        for i in np.flatnonzero(~np.isnan(got.x)):
            pose = landsite.Pose2((got.x[i], got.y[i]), got.theta[i])
            self.assertTrue(landsite.verify(self.scenario, pose).safe, msg=f"target {i}")

    def test_the_default_method_and_status_values(self):
        targets = self.targets[:4]
        got = self.planner.solve_many(targets)
        self.assert_columns_match_solve(got, targets, landsite.SolveSettings())
        for code in got.status:
            self.assertIn(landsite.Status(int(code)), (landsite.Status.optimal,
                                                       landsite.Status.feasible))

    def test_threads_give_the_same_columns(self):
        one = self.planner.solve_many(self.targets, self.settings, threads=1)
        for threads in (2, 3, 64):
            many = self.planner.solve_many(self.targets, self.settings, threads=threads)
            for name in COLUMNS:
                np.testing.assert_array_equal(getattr(many, name), getattr(one, name),
                                              err_msg=f"{name}, threads={threads}")

    def test_targets_as_a_list_of_tuples_or_integers(self):
        as_list = [tuple(t) for t in self.targets[:5]]
        got = self.planner.solve_many(as_list, self.settings)
        self.assert_columns_match_solve(got, self.targets[:5], self.settings)
        ints = np.array([[6, 8], [12, 3]], dtype=np.int64)
        self.assert_columns_match_solve(self.planner.solve_many(ints, self.settings),
                                        ints.astype(float), self.settings)

    def test_no_targets_give_empty_columns(self):
        got = self.planner.solve_many(np.zeros((0, 2)), self.settings, threads=4)
        for name in COLUMNS:
            self.assertEqual(getattr(got, name).shape, (0,), msg=name)

    def test_a_target_without_a_pose(self):
        # One hazard covering the whole region: no safe pose anywhere.
        text = json.dumps({
            "name": "covered", "region": {"min": [0, 0], "max": [10, 10]},
            "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
            "hazards": [[[-5, -5], [15, -5], [15, 15], [-5, 15]]]})
        scenario = landsite.parse_scenario(text)
        got = landsite.Planner(scenario).solve_many([(5, 5), (1, 9)])
        for i in range(2):
            self.assertEqual(landsite.Status(int(got.status[i])), landsite.Status.infeasible)
            self.assertTrue(math.isnan(got.x[i]) and math.isnan(got.y[i]))
            self.assertTrue(math.isnan(got.theta[i]))
            self.assertEqual(got.offset[i], math.inf)

    def test_bad_calls_are_errors(self):
        with self.assertRaises(ValueError):
            self.planner.solve_many(np.zeros((3, 3)))
        with self.assertRaises(ValueError):
            self.planner.solve_many(np.zeros(4))
        with self.assertRaises(ValueError):
            self.planner.solve_many([(1.0, math.nan)])
        with self.assertRaises(ValueError):
            self.planner.solve_many(self.targets, threads=0)
        with self.assertRaises(TypeError):
            self.planner.solve_many([("a", "b")])
        with self.assertRaises(ValueError):
            self.planner.solve_many(self.targets, landsite.SolveSettings(alternatives=2))

    def test_python_threads_run_solve_many_side_by_side(self):
        # solve_many releases the GIL; two Python threads on two Planners, and a third on the
        # first Planner (it waits its turn), all get the single-threaded answer.
        expected = self.planner.solve_many(self.targets, self.settings)
        other = landsite.Planner(self.scenario)
        results = {}

        def work(key, planner, threads):
            results[key] = planner.solve_many(self.targets, self.settings, threads=threads)

        workers = [threading.Thread(target=work, args=("a", self.planner, 2)),
                   threading.Thread(target=work, args=("b", other, 1)),
                   threading.Thread(target=work, args=("c", self.planner, 1))]
        for t in workers:
            t.start()
        for t in workers:
            t.join()
        for key in "abc":
            for name in COLUMNS:
                np.testing.assert_array_equal(getattr(results[key], name),
                                              getattr(expected, name), err_msg=f"{key} {name}")


if __name__ == "__main__":
    unittest.main()
