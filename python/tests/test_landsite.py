"""Tests of the Python module `landsite` (standard library unittest only).

Run by CTest with PYTHONPATH set to the module's build folder; LANDSITE_SOURCE_DIR names the
repository (for examples/) and LANDSITE_CLI the command-line executable, whose records the
module's results must match. Problems are built so that their answer is known, and every pose
the module returns is checked again by verify.
"""

import json
import math
import os
import pathlib
import subprocess
import tempfile
import threading
import unittest
import warnings

import landsite

SOURCE_DIR = pathlib.Path(
    os.environ.get("LANDSITE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
PAPER_MAP = SOURCE_DIR / "examples" / "paper_map.json"
CLI = os.environ.get("LANDSITE_CLI", "")

# A unit-square lander (half-width 0.5) and one 2 x 2 hazard centred on (5, 5) in a 10 x 10
# region. With the target at the hazard's centre, the configuration-space obstacle at theta = 0
# is the square [3.5, 6.5]^2, and any other heading widens the lander's support in some axis
# direction, so the nearest safe pose is at distance exactly 1.5, at a multiple of 90 degrees.
# An even sweep over 360 headings contains theta = 0, so it finds that optimum. The enclosing
# circle (radius sqrt(1/2)) can come no closer than 1 + sqrt(1/2), straight out of an edge.
SQUARE_OPTIMUM = 1.5
SQUARE_CIRCLE_OPTIMUM = 1.0 + math.sqrt(0.5)
SQUARE_TEXT = json.dumps({
    "name": "square on square",
    "region": {"min": [0, 0], "max": [10, 10]},
    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
    "hazards": [[[4, 4], [6, 4], [6, 6], [4, 6]]],
    "target": [5, 5],
})


def square(cx, cy, half):
    return [(cx - half, cy - half), (cx + half, cy - half), (cx + half, cy + half),
            (cx - half, cy + half)]


def run_cli(*args):
    """Runs the command line; returns (exit code, stdout, stderr)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=120,
                          check=False)
    return done.returncode, done.stdout, done.stderr


def without_time(record):
    """A result record without its wall time, the one field two identical solves differ in."""
    return {k: v for k, v in record.items() if k != "time_ms"}


class GeometryTest(unittest.TestCase):

    def test_vec2_accepts_tuples_and_lists(self):
        self.assertEqual(landsite.Vec2(1.5, -2.0), landsite.Vec2((1.5, -2.0)))
        self.assertEqual(tuple(landsite.Vec2([3, 4])), (3.0, 4.0))
        self.assertEqual(landsite.Vec2(1, 2) + (3, 4), landsite.Vec2(4, 6))
        self.assertEqual(2 * landsite.Vec2(1, -1), landsite.Vec2(2, -2))
        with self.assertRaises(ValueError):
            landsite.Vec2((1, 2, 3))
        with self.assertRaises(TypeError):
            landsite.Vec2("ab")

    def test_pose_apply_inverse_compose(self):
        # A quarter turn about the origin, then a shift: (1, 0) -> (0, 1) -> (2, 4).
        pose = landsite.Pose2((2.0, 3.0), math.pi / 2)
        p = pose.apply((1.0, 0.0))
        self.assertAlmostEqual(p.x, 2.0, places=15)
        self.assertAlmostEqual(p.y, 4.0, places=15)
        back = pose.inverse().apply(p)
        self.assertAlmostEqual(back.x, 1.0, places=14)
        self.assertAlmostEqual(back.y, 0.0, places=14)
        other = landsite.Pose2((-1.0, 0.5), -0.3)
        composed = pose.compose(other)
        for q in [(0.0, 0.0), (1.0, 2.0), (-3.5, 0.25)]:
            a = composed.apply(q)
            b = pose.apply(other.apply(q))
            self.assertAlmostEqual(a.x, b.x, places=13)
            self.assertAlmostEqual(a.y, b.y, places=13)
        identity = pose.compose(pose.inverse())
        self.assertAlmostEqual(identity.theta, 0.0, places=15)
        self.assertAlmostEqual(identity.t.x, 0.0, places=14)
        self.assertAlmostEqual(identity.t.y, 0.0, places=14)

    def test_convex_polygon_normalises(self):
        # Clockwise, with a repeated closing vertex and a collinear midpoint: stored as the
        # counter-clockwise square.
        cw = [(0, 0), (0, 2), (1, 2), (2, 2), (2, 0), (0, 0)]
        poly = landsite.ConvexPolygon.from_points(cw)
        self.assertEqual(len(poly), 4)
        self.assertAlmostEqual(poly.area(), 4.0, places=15)
        vertices = poly.vertices()
        signed = sum(a.x * b.y - a.y * b.x
                     for a, b in zip(vertices, vertices[1:] + vertices[:1]))
        self.assertGreater(signed, 0.0)  # counter-clockwise
        self.assertEqual(sorted(tuple(v) for v in vertices),
                         [(0.0, 0.0), (0.0, 2.0), (2.0, 0.0), (2.0, 2.0)])
        for i, n in enumerate(poly.normals()):
            a, b = vertices[i], vertices[(i + 1) % len(vertices)]
            self.assertAlmostEqual(math.hypot(n.x, n.y), 1.0, places=15)
            self.assertAlmostEqual(n.x * (b.x - a.x) + n.y * (b.y - a.y), 0.0, places=15)
            # Outward: the centre lies behind every edge.
            self.assertLess(n.x * (1.0 - a.x) + n.y * (1.0 - a.y), 0.0)
        box = poly.bbox()
        self.assertEqual((tuple(box.min), tuple(box.max)), ((0.0, 0.0), (2.0, 2.0)))

    def test_convex_polygon_errors_give_the_reason(self):
        cases = {
            "fewer than 3": [(0, 0), (1, 1)],
            "zero area": [(0, 0), (1, 1), (2, 2)],
            "not convex": [(0, 0), (4, 0), (1, 1), (0, 4)],
            "finite": [(0, 0), (1, 0), (float("nan"), 1)],
        }
        for words, points in cases.items():
            with self.subTest(words):
                with self.assertRaises(landsite.Error) as caught:
                    landsite.ConvexPolygon.from_points(points)
                self.assertIsInstance(caught.exception, ValueError)
                self.assertEqual(caught.exception.code, landsite.ErrorCode.invalid)
                self.assertTrue(caught.exception.detail)
                self.assertEqual(str(caught.exception), caught.exception.detail)
        with self.assertRaises(landsite.Error) as caught:
            landsite.ConvexPolygon.from_points([(0, 0), (4, 0), (1, 1), (0, 4)])
        self.assertIn("convex", caught.exception.detail)

    def test_no_polygon_without_validation(self):
        with self.assertRaises(TypeError):
            landsite.ConvexPolygon()


class ScenarioTest(unittest.TestCase):

    def test_load_paper_map(self):
        s = landsite.load_scenario(PAPER_MAP)
        self.assertEqual(len(s.hazards), 14)
        self.assertEqual(len(s.lander), 5)
        self.assertEqual(tuple(s.region.min), (0.0, 0.0))
        self.assertEqual(tuple(s.region.max), (20.0, 20.0))
        self.assertEqual(tuple(s.target), (6.0, 8.5))
        self.assertEqual(tuple(s.weights), (1.0, 1.0))
        self.assertEqual(s.d_sr(), 20.0)
        # The feet reach (0.875, 0.875): the enclosing radius about F.
        self.assertAlmostEqual(s.lander_radius(), math.hypot(0.875, 0.875), places=14)
        # str path and pathlib.Path alike.
        self.assertEqual(len(landsite.load_scenario(str(PAPER_MAP)).hazards), 14)

    def test_fields_are_values(self):
        s = landsite.parse_scenario(SQUARE_TEXT)
        s.hazards.append(s.hazards[0])  # a copy of the list: the scenario is unchanged
        self.assertEqual(len(s.hazards), 1)
        s.hazards = s.hazards * 3
        self.assertEqual(len(s.hazards), 3)
        s.target = None
        self.assertIsNone(s.target)
        s.target = (1, 2)
        self.assertEqual(s.target, landsite.Vec2(1, 2))
        s.region.max.x = 30.0  # nested plain fields change in place
        self.assertEqual(s.d_sr(), 30.0)

    def test_scenario_in_code_equals_parsed(self):
        built = landsite.Scenario(
            name="square on square",
            region=landsite.Box2((0, 0), (10, 10)),
            lander=[landsite.ConvexPolygon.from_points(square(0, 0, 0.5))],
            hazards=[landsite.ConvexPolygon.from_points(square(5, 5, 1))],
            target=(5, 5))
        landsite.validate(built)
        parsed = landsite.parse_scenario(SQUARE_TEXT)
        sweep = landsite.SolveSettings(method=landsite.Method.sweep)
        r1 = landsite.Planner(built).solve(built.target, sweep)
        r2 = landsite.Planner(parsed).solve(parsed.target, sweep)
        self.assertEqual(without_time(json.loads(landsite.result_to_json(r1, built))),
                         without_time(json.loads(landsite.result_to_json(r2, parsed))))
        with self.assertRaises(TypeError):
            landsite.Scenario(hazard=[])  # misspelt field

    def test_invalid_scenario_in_code(self):
        s = landsite.parse_scenario(SQUARE_TEXT)
        s.region = landsite.Box2((0, 0), (0, 10))
        with self.assertRaises(landsite.Error) as caught:
            landsite.validate(s)
        self.assertEqual(caught.exception.item, "region")
        with self.assertRaises(landsite.Error):
            landsite.Planner(s)
        empty = landsite.Scenario()
        with self.assertRaises(ValueError):
            landsite.Planner(empty)

    def test_parse_errors_name_the_item(self):
        base = json.loads(SQUARE_TEXT)
        # A self-crossing outline (any simple outline, convex or not, is a hazard).
        bad_hazards = dict(base, hazards=base["hazards"] + [[[0, 0], [4, 4], [4, 0], [0, 4]]])
        bad_weight = dict(base, weights=[1, -2])
        bad_vertex = dict(base, lander=[[[0, 0], [1, 0], ["x", 1]]])
        no_region = {k: v for k, v in base.items() if k != "region"}
        cases = [
            (bad_hazards, "hazards[1]", "self-intersecting"),
            (bad_weight, "weights[1]", "> 0"),
            (bad_vertex, "lander[0][2][0]", "number"),
            (no_region, "region", "missing"),
        ]
        for doc, item, words in cases:
            with self.subTest(item):
                with self.assertRaises(ValueError) as caught:
                    landsite.parse_scenario(json.dumps(doc))
                e = caught.exception
                self.assertIsInstance(e, landsite.Error)
                self.assertEqual(e.item, item)
                self.assertIn(words, e.detail)
                self.assertEqual(str(e), item + ": " + e.detail)
        with self.assertRaises(landsite.Error) as caught:
            landsite.parse_scenario("{not json")
        self.assertEqual(caught.exception.code, landsite.ErrorCode.parse)

    def test_load_errors_name_the_file_and_item(self):
        doc = json.loads(SQUARE_TEXT)
        doc["hazards"].append([[0, 0], [4, 4], [4, 0], [0, 4]])  # self-crossing
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "bad.json"
            path.write_text(json.dumps(doc))
            with self.assertRaises(landsite.Error) as caught:
                landsite.load_scenario(path)
            e = caught.exception
            self.assertEqual(e.item, "hazards[1]")
            self.assertEqual(str(e), f"{path}: hazards[1]: {e.detail}")
            if CLI:
                # The command line reports the same file, item and reason, with exit code 2.
                code, _, err = run_cli("solve", path, "--json")
                self.assertEqual(code, 2)
                self.assertIn(str(e), err)
        with self.assertRaises(OSError):
            landsite.load_scenario(SOURCE_DIR / "examples" / "no_such_file.json")

    def test_unknown_key_warns(self):
        doc = dict(json.loads(SQUARE_TEXT), colour="red")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            s = landsite.parse_scenario(json.dumps(doc))
        self.assertEqual(len(s.hazards), 1)
        self.assertEqual(len(caught), 1)
        self.assertIn("colour", str(caught[0].message))
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            with self.assertRaises(UserWarning):
                landsite.parse_scenario(json.dumps(doc))

    def test_targets(self):
        self.assertEqual(landsite.parse_targets("# x,y\n1,2\n\n3.5, -4\n"),
                         [landsite.Vec2(1, 2), landsite.Vec2(3.5, -4)])
        with self.assertRaises(landsite.Error) as caught:
            landsite.parse_targets("1,2\n3,x\n")
        self.assertEqual(caught.exception.item, "line 2")


class EnumsAndSettingsTest(unittest.TestCase):

    def test_method_names_round_trip(self):
        members = landsite.Method.__members__
        self.assertIn("sweep", members)
        for name, value in members.items():
            self.assertEqual(value.name, name)
            self.assertEqual(landsite.parse_method(name), value)
            self.assertEqual(landsite.to_string(value), name)
        self.assertIsNone(landsite.parse_method("no-such-method"))

    def test_status_names(self):
        self.assertEqual(sorted(landsite.Status.__members__),
                         ["feasible", "infeasible", "no_solution", "optimal"])
        for name, value in landsite.Status.__members__.items():
            self.assertEqual(landsite.to_string(value), name)

    def test_settings_defaults_and_keywords(self):
        s = landsite.SolveSettings()
        self.assertIn(s.method, landsite.Method.__members__.values())
        # Unset means the default, stated in the docs: None, never a magic value.
        self.assertIsNone(s.headings)
        self.assertIsNone(s.time_limit_s)
        self.assertGreater(landsite.DEFAULT_TIME_LIMIT_S, 0.0)
        self.assertIsNone(s.tolerance)
        self.assertEqual(s.margin, 0.0)
        self.assertEqual((s.footprint_radius, s.separation), (None, None))
        self.assertEqual(s.alternatives, 0)
        m = s.miqp
        self.assertEqual((m.reference_angles, m.iteration_factor, m.zeta, m.tau),
                         (18, 20.0, 0.5, 1.11e-13))
        self.assertIsNone(m.reference_angle_deg)
        self.assertEqual((m.big_m, m.upper_bound, m.attitude_half_range_rad), (None, None, None))
        self.assertEqual((m.complete_axes, m.prune, m.vertex_form), (False, False, False))
        s.miqp.zeta = 0.25  # in place
        s.miqp.reference_angle_deg = 40.0
        self.assertEqual((s.miqp.zeta, s.miqp.reference_angle_deg), (0.25, 40.0))
        k = landsite.SolveSettings(headings=90, miqp=landsite.MiqpSettings(prune=True))
        self.assertEqual((k.headings, k.miqp.prune), (90, True))
        with self.assertRaises(TypeError):
            landsite.SolveSettings(heading=90)
        with self.assertRaises(TypeError):
            landsite.SolveSettings(headings="many")


class SolveTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.scenario = landsite.load_scenario(PAPER_MAP)
        cls.planner = landsite.Planner(cls.scenario)
        cls.settings = landsite.SolveSettings(method=landsite.Method.sweep)

    def check_result(self, scenario, result, target):
        """Every pose that leaves the library has passed verify: check it again here."""
        self.assertEqual(result.target, landsite.Vec2(*target))
        self.assertIsNotNone(result.pose)
        report = landsite.verify(scenario, result.pose)
        self.assertTrue(report.safe)
        self.assertTrue(report.in_region)
        self.assertTrue(report)
        self.assertEqual(report.overlaps, [])
        self.assertGreaterEqual(result.clearance, 0.0)
        self.assertEqual(result.clearance, report.clearance)
        self.assertEqual(result.offset,
                         landsite.weighted_offset(scenario.weights, result.pose.t, target))
        self.assertAlmostEqual(result.offset_pct, 100.0 * result.offset / scenario.d_sr(),
                               places=12)

    def test_sweep_on_the_paper_map(self):
        target = self.scenario.target
        r = self.planner.solve(target, self.settings)
        self.assertEqual(r.method, landsite.Method.sweep)
        self.assertIn(r.status, (landsite.Status.feasible, landsite.Status.optimal))
        self.check_result(self.scenario, r, target)
        self.assertEqual(r.counters.get("headings"), 360)
        self.assertEqual(r.counter("headings"), 360)
        self.assertIsNone(r.counter("no such counter"))
        # L lies between hazards that the lander cannot fit between: the pose moved.
        self.assertGreater(r.offset, 0.0)

    def test_known_optimum(self):
        s = landsite.parse_scenario(SQUARE_TEXT)
        r = landsite.Planner(s).solve((5, 5), landsite.SolveSettings(method=landsite.Method.sweep))
        self.check_result(s, r, (5, 5))
        tol = 1e-9 * s.d_sr()
        self.assertAlmostEqual(r.offset, SQUARE_OPTIMUM, delta=tol)
        quarter = r.pose.theta / (math.pi / 2)
        self.assertAlmostEqual(quarter, round(quarter), delta=1e-12)
        self.assertAlmostEqual(r.clearance, 0.0, delta=tol)  # touching is allowed

    def test_every_method_on_the_known_optimum(self):
        # Whatever methods this build has: a returned pose passes verify and is no closer than
        # the true optimum; a lower bound is below the optimum; "optimal" means within the
        # tolerance of it (for the circle baseline: of the circle's own optimum). A method that
        # this build does not provide returns no pose, and claims nothing.
        s = landsite.parse_scenario(SQUARE_TEXT)
        planner = landsite.Planner(s)
        slack = 1e-9 * s.d_sr()
        for name, method in landsite.Method.__members__.items():
            with self.subTest(name):
                settings = landsite.SolveSettings(method=method)
                r = planner.solve((5, 5), settings)
                self.assertEqual(r.method, method)
                optimum = SQUARE_CIRCLE_OPTIMUM if name == "circle" else SQUARE_OPTIMUM
                if r.pose is None:
                    self.assertIn(r.status, (landsite.Status.no_solution,
                                             landsite.Status.infeasible))
                    self.assertNotEqual(r.status, landsite.Status.infeasible)  # one exists
                    continue
                self.check_result(s, r, (5, 5))
                self.assertGreaterEqual(r.offset, SQUARE_OPTIMUM - slack)
                if r.status == landsite.Status.optimal:
                    self.assertLessEqual(r.offset, optimum + 1e-6 * s.d_sr() + slack)
                if not math.isnan(r.bound):
                    self.assertLessEqual(r.bound, r.offset + slack)
                    self.assertLessEqual(r.bound, optimum + slack)

    def test_an_option_the_method_ignores_is_refused(self):
        # The option layer: never silently ignored, an error naming the method and the option.
        s = landsite.parse_scenario(SQUARE_TEXT)
        planner = landsite.Planner(s)
        bad = landsite.SolveSettings(method=landsite.Method.circle, headings=12)
        with self.assertRaises(landsite.Error) as caught:
            planner.solve((5, 5), bad)
        self.assertEqual(caught.exception.code, landsite.ErrorCode.usage)
        self.assertIn("circle", str(caught.exception))
        self.assertIn("headings", str(caught.exception))
        with self.assertRaises(landsite.Error):
            landsite.check_settings(bad)
        landsite.check_settings(landsite.SolveSettings(method=landsite.Method.sweep, headings=12))

    def test_alternatives_for_every_method(self):
        s = landsite.load_scenario(PAPER_MAP)
        planner = landsite.Planner(s)
        for name, method in landsite.Method.__members__.items():
            with self.subTest(name):
                r = planner.solve(s.target, landsite.SolveSettings(method=method, alternatives=2))
                self.assertEqual(len(r.alternatives), 2)
                for a in r.alternatives:
                    self.assertTrue(landsite.verify(s, a.pose).safe)

    def test_no_pose(self):
        # A hazard over the whole region: no safe pose, and the result says so.
        s = landsite.parse_scenario(SQUARE_TEXT)
        s.hazards = [landsite.ConvexPolygon.from_points(square(5, 5, 20))]
        r = landsite.Planner(s).solve((5, 5), landsite.SolveSettings(method=landsite.Method.sweep,
                                                                     headings=8))
        self.assertIsNone(r.pose)
        self.assertIn(r.status, (landsite.Status.infeasible, landsite.Status.no_solution))
        self.assertEqual(r.offset, math.inf)
        record = json.loads(landsite.result_to_json(r, s))
        self.assertIsNone(record["pose"])
        self.assertEqual(record["status"], r.status.name)

    def test_verify_reports_overlaps(self):
        # The lander at the hazard's centre overlaps it by the whole half-width plus the
        # lander's: penetration depth 1 + 0.5.
        s = landsite.parse_scenario(SQUARE_TEXT)
        report = landsite.verify(s, landsite.Pose2((5, 5), 0.0))
        self.assertFalse(report.safe)
        self.assertTrue(report.in_region)
        self.assertFalse(report)
        self.assertEqual(len(report.overlaps), 1)
        o = report.overlaps[0]
        self.assertEqual((o.lander_piece, o.hazard), (0, 0))
        self.assertAlmostEqual(o.depth, 1.5, places=12)
        self.assertAlmostEqual(report.clearance, -1.5, places=12)
        outside = landsite.verify(s, landsite.Pose2((-1, 5), 0.0))
        self.assertFalse(outside.in_region)
        self.assertTrue(outside.safe)

    def test_planner_keeps_its_own_scenario(self):
        s = landsite.parse_scenario(SQUARE_TEXT)
        planner = landsite.Planner(s)
        before = landsite.result_to_json(planner.solve((5, 5)), s)
        s.hazards = []  # changes the caller's scenario only
        copy = planner.scenario()
        self.assertEqual(len(copy.hazards), 1)
        after = landsite.result_to_json(planner.solve((5, 5)), copy)
        self.assertEqual(without_time(json.loads(before)), without_time(json.loads(after)))

    def test_threads_give_the_same_results(self):
        # solve() runs without the GIL; calls on one Planner are serialised by its lock, and
        # one Planner per thread runs in parallel. Either way the results are those of a
        # sequential run.
        targets = [(6.0, 8.5), (4.0, 12.5), (10.0, 2.0), (15.0, 13.0), (3.0, 7.0), (9.0, 12.0)]
        settings = landsite.SolveSettings(method=landsite.Method.sweep, headings=90)
        expected = [without_time(json.loads(landsite.result_to_json(
            self.planner.solve(t, settings), self.scenario))) for t in targets]
        own = [landsite.Planner(self.scenario) for _ in range(2)]
        results = {}

        def work(key, planner):
            for i, t in enumerate(targets):
                results[(key, i)] = planner.solve(t, settings)

        threads = [threading.Thread(target=work, args=("shared-a", self.planner)),
                   threading.Thread(target=work, args=("shared-b", self.planner)),
                   threading.Thread(target=work, args=("own-0", own[0])),
                   threading.Thread(target=work, args=("own-1", own[1]))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for key in ("shared-a", "shared-b", "own-0", "own-1"):
            for i in range(len(targets)):
                got = without_time(json.loads(landsite.result_to_json(results[(key, i)],
                                                                      self.scenario)))
                self.assertEqual(got, expected[i], msg=f"{key} target {targets[i]}")


@unittest.skipUnless(CLI, "LANDSITE_CLI (set by CTest) names the command line")
class CliRecordTest(unittest.TestCase):
    """The module and `landsite solve --json` run the same library: the same records."""

    @classmethod
    def setUpClass(cls):
        cls.scenario = landsite.load_scenario(PAPER_MAP)
        cls.planner = landsite.Planner(cls.scenario)

    def test_default_target(self):
        code, out, _ = run_cli("solve", PAPER_MAP, "--json", "--method", "sweep")
        self.assertEqual(code, 0)
        cli = json.loads(out)
        r = self.planner.solve(self.scenario.target,
                               landsite.SolveSettings(method=landsite.Method.sweep))
        mine = json.loads(landsite.result_to_json(r, self.scenario))
        self.assertEqual(without_time(cli), without_time(mine))
        # And field by field against the result object itself.
        self.assertEqual(cli["method"], r.method.name)
        self.assertEqual(cli["status"], r.status.name)
        self.assertEqual((cli["pose"]["x"], cli["pose"]["y"], cli["pose"]["theta"]),
                         (r.pose.t.x, r.pose.t.y, r.pose.theta))
        self.assertEqual(cli["offset"], r.offset)
        self.assertEqual(cli["clearance"], r.clearance)
        # The command line's own verify agrees with the module's.
        pose = f'{r.pose.t.x!r},{r.pose.t.y!r},{r.pose.theta!r}'
        code, _, _ = run_cli("verify", PAPER_MAP, "--pose", pose)
        self.assertEqual(code, 0)

    def test_targets_file_and_headings(self):
        targets = [(4.0, 12.5), (10.0, 2.0), (15.0, 13.0)]
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "targets.csv"
            path.write_text("".join(f"{x},{y}\n" for x, y in targets))
            code, out, _ = run_cli("solve", PAPER_MAP, "--targets", path, "--json",
                                   "--method", "sweep", "--headings", "72")
            file_targets = landsite.load_targets(path)
        self.assertIn(code, (0, 1))
        lines = out.splitlines()
        self.assertEqual(len(lines), len(targets))
        self.assertEqual(file_targets, [landsite.Vec2(*t) for t in targets])
        settings = landsite.SolveSettings(method=landsite.Method.sweep, headings=72)
        for line, target in zip(lines, targets):
            r = self.planner.solve(target, settings)
            self.assertEqual(without_time(json.loads(line)),
                             without_time(json.loads(landsite.result_to_json(r,
                                                                             self.scenario))))
            if r.pose is not None:
                self.assertTrue(landsite.verify(self.scenario, r.pose))

    def test_every_method_and_option_set_on_decomposed_shapes(self):
        # The front-end layer builds one record for every way in (docs/design.md "Front
        # ends"): a map of decomposed shapes, whose records carry hazard_shapes/hazard_pieces.
        crater = SOURCE_DIR / "examples" / "crater_field.json"
        scenario = landsite.load_scenario(crater)
        planner = landsite.Planner(scenario)
        every = ["exact", "sweep", "circle", "fine", "coarse"]
        option_sets = [
            (every, {}),
            (every, {"margin": "0.2"}),
            (["exact", "sweep", "circle"], {"margin": "0.1", "alternatives": "2"}),
            (every, {"dispersion": "0.1,0.05,30", "heading-error": "1"}),
        ]
        for methods, options in option_sets:
            for method in methods:
                for target in [(12.0, 9.0), (30.5, 21.0)]:
                    args = ["solve", crater, "--json", "--method", method,
                            "--target", f"{target[0]!r},{target[1]!r}"]
                    settings = landsite.SolveSettings(method=landsite.Method.__members__[method])
                    for key, text in options.items():
                        args += [f"--{key}", text]
                        landsite.apply_option(settings, key, text)
                    code, out, err = run_cli(*args)
                    self.assertIn(code, (0, 1), msg=err)
                    mine = json.loads(landsite.result_to_json(planner.solve(target, settings),
                                                              scenario))
                    self.assertIn("hazard_shapes", mine)
                    self.assertEqual(without_time(json.loads(out)), without_time(mine),
                                     msg=f"{method} {options} at {target}")

    def test_apply_option_refuses_what_the_command_line_refuses(self):
        settings = landsite.SolveSettings()
        with self.assertRaises(landsite.Error) as caught:
            landsite.apply_option(settings, "margn", "0.2")
        self.assertIn("unknown option", str(caught.exception))
        with self.assertRaises(landsite.Error) as caught:
            landsite.apply_option(settings, "margin", "-1")
        self.assertEqual(caught.exception.item, "--margin")
        landsite.apply_option(settings, "margin", "0.25")
        self.assertEqual(settings.margin, 0.25)

    def test_known_optimum_through_the_cli(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "square.json"
            path.write_text(SQUARE_TEXT)
            code, out, _ = run_cli("solve", path, "--json", "--target", "5,5", "--method",
                                   "sweep")
            s = landsite.load_scenario(path)
        self.assertEqual(code, 0)
        r = landsite.Planner(s).solve((5, 5), landsite.SolveSettings(method=landsite.Method.sweep))
        self.assertEqual(without_time(json.loads(out)),
                         without_time(json.loads(landsite.result_to_json(r, s))))
        self.assertAlmostEqual(r.offset, SQUARE_OPTIMUM, delta=1e-9 * s.d_sr())

    def test_every_method(self):
        # Each method the module knows, by the name the command line takes: the same record.
        for name, method in landsite.Method.__members__.items():
            with self.subTest(name):
                code, out, err = run_cli("solve", PAPER_MAP, "--json", "--method", name)
                self.assertIn(code, (0, 1), msg=err)
                r = self.planner.solve(self.scenario.target,
                                       landsite.SolveSettings(method=method))
                self.assertEqual(code, 0 if r.pose is not None else 1)
                self.assertEqual(without_time(json.loads(out)),
                                 without_time(json.loads(landsite.result_to_json(
                                     r, self.scenario))))


class RenderTest(unittest.TestCase):

    def test_svg_and_png(self):
        s = landsite.load_scenario(PAPER_MAP)
        sweep = landsite.SolveSettings(method=landsite.Method.sweep)
        r = landsite.Planner(s).solve(s.target, sweep)
        options = landsite.RenderOptions(
            target=s.target, poses=[landsite.DrawnPose(pose=r.pose, label="sweep")])
        self.assertEqual(len(options.poses), 1)
        with tempfile.TemporaryDirectory() as tmp:
            svg = pathlib.Path(tmp) / "landing.svg"
            png = pathlib.Path(tmp) / "landing.png"
            landsite.render_to_file(s, options, svg)
            landsite.render_to_file(s, options, png)
            self.assertIn("<svg", svg.read_text())
            self.assertEqual(png.read_bytes()[:8], b"\x89PNG\r\n\x1a\n")
            with self.assertRaises(landsite.Error):
                landsite.render_to_file(s, options, pathlib.Path(tmp) / "landing.bmp")
            with self.assertRaises(OSError):
                landsite.render_to_file(s, options, pathlib.Path(tmp) / "no" / "dir.svg")
            self.assertFalse((pathlib.Path(tmp) / "landing.bmp").exists())


class TerrainTest(unittest.TestCase):
    """landsite.terrain: the bundled DEM to the same scenario text as `landsite terrain`."""

    DEM = SOURCE_DIR / "examples" / "terrain_small.tif"

    def test_report_and_scenario_match_the_command_line(self):
        report = landsite.terrain(str(self.DEM), name="t")
        self.assertGreater(report["hazard_cells"], 0)
        self.assertLessEqual(report["added_pct"], 10.0)
        self.assertGreaterEqual(report["polygon_area"], report["hazard_cell_area"])
        scenario = json.loads(report["scenario"])
        self.assertEqual(len(scenario["hazards"]), report["polygons"])
        self.assertGreaterEqual(report["pieces"], report["polygons"])
        self.assertIn("decompose", report["seconds"])
        if CLI:
            with tempfile.TemporaryDirectory() as tmp:
                out = pathlib.Path(tmp) / "t.json"
                subprocess.run([CLI, "terrain", str(self.DEM), "-o", str(out), "--name", "t"],
                               check=True, capture_output=True)
                self.assertEqual(out.read_text(), report["scenario"])

    def test_bad_settings_raise(self):
        with self.assertRaises(landsite.Error) as caught:
            landsite.terrain(str(self.DEM), max_slope=-1.0)
        self.assertEqual(caught.exception.item, "max_slope")
        with self.assertRaises(landsite.Error):
            landsite.terrain(str(self.DEM), window=1000.0)
        with self.assertRaises(OSError):
            landsite.terrain(str(SOURCE_DIR / "examples" / "missing.tif"))


if __name__ == "__main__":
    unittest.main()
