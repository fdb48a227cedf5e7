"""The page in headless Chromium (Selenium): click a point and check that the drawn footprint
is where /api/solve puts it; upload a bad file and see the message; drag the lander onto a
hazard and see it flagged; compare methods; download the picture; a 12,000-hazard map. A
screenshot is saved into LANDSITE_TEST_OUTPUT (serve_screenshot.png)."""
import json
import math
import os
import subprocess
import tempfile
import time
import unittest

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

from serverproc import CLI, OUTPUT_DIR, PAPER_MAP, Server

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
WAIT_S = 30

# Client coordinates of world points, from the browser's own transform of #world.
TO_SCREEN = """
const m = document.getElementById('world').getScreenCTM();
return arguments[0].map(([x, y]) => [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f]);
"""


def placed(piece, pose):
    c, s = math.cos(pose["theta"]), math.sin(pose["theta"])
    return [(c * x - s * y + pose["x"], s * x + c * y + pose["y"]) for x, y in piece]


def start_browser():
    options = Options()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1200,800", "--force-device-scale-factor=1"):
        options.add_argument(arg)
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)


class BrowserTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        for path in (CHROMIUM, CHROMEDRIVER):
            if not os.path.exists(path):
                raise RuntimeError(f"{path} is missing: run scripts/install-deps")
        cls.server = Server(PAPER_MAP)
        cls.browser = start_browser()
        with open(PAPER_MAP) as f:
            cls.scenario = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.browser.quit()
        code, err = cls.server.stop()
        assert code == 0, f"landsite serve exited with {code}: {err}"

    def setUp(self):
        with open(PAPER_MAP) as f:
            self.server.post_json("/api/scenario", f.read())
        self.browser.get(self.server.url)
        self.wait_for(lambda b: b.find_element(By.TAG_NAME, "body").get_attribute("data-ready"))

    def wait_for(self, condition):
        return WebDriverWait(self.browser, WAIT_S).until(condition)

    def to_screen(self, points):
        return self.browser.execute_script(TO_SCREEN, [list(p) for p in points])

    def click_world(self, x, y):
        """Clicks the map at world point (x, y)."""
        (sx, sy), = self.to_screen([(x, y)])
        svg = self.browser.find_element(By.ID, "map")
        rect = self.browser.execute_script("return arguments[0].getBoundingClientRect();", svg)
        dx = sx - (rect["left"] + rect["width"] / 2)
        dy = sy - (rect["top"] + rect["height"] / 2)
        ActionChains(self.browser).move_to_element_with_offset(svg, int(round(dx)),
                                                               int(round(dy))).click().perform()

    def solve_by_click(self, x, y):
        self.click_world(x, y)
        self.wait_for(lambda b: b.find_elements(By.CSS_SELECTOR, "#results g.result"))
        return json.loads(self.browser.find_element(By.ID, "record").text.splitlines()[0])

    def test_click_draws_the_footprint_where_the_api_puts_it(self):
        shown = self.solve_by_click(4.0, 12.5)
        # The page's target is the clicked point in world units, within a pixel.
        self.assertAlmostEqual(shown["target"][0], 4.0, delta=0.1)
        self.assertAlmostEqual(shown["target"][1], 12.5, delta=0.1)
        record, _ = self.server.post_json("/api/solve", {"target": shown["target"]})
        pose = record["pose"]
        self.assertIsNotNone(pose)
        for key in ("x", "y", "theta"):
            self.assertAlmostEqual(shown["pose"][key], pose[key], places=9)
        # The drawn footprint's box on screen is the box of the lander placed at the API's pose.
        corners = [p for piece in self.scenario["lander"] for p in placed(piece, pose)]
        screen = self.to_screen(corners)
        footprint = self.browser.find_element(By.CSS_SELECTOR, "#results g.result path.footprint")
        box = self.browser.execute_script("return arguments[0].getBoundingClientRect();", footprint)
        self.assertAlmostEqual(box["left"], min(p[0] for p in screen), delta=1.5)
        self.assertAlmostEqual(box["right"], max(p[0] for p in screen), delta=1.5)
        self.assertAlmostEqual(box["top"], min(p[1] for p in screen), delta=1.5)
        self.assertAlmostEqual(box["bottom"], max(p[1] for p in screen), delta=1.5)
        # The record is shown: status in the table.
        table = self.browser.find_element(By.ID, "record-table").text
        self.assertIn(record["status"], table)
        # The proposed lander starts at the solved pose, and verify calls it safe.
        self.wait_for(lambda b: b.find_element(By.ID, "verify-status").get_attribute("data-safe") == "true")
        self.browser.save_screenshot(os.path.join(OUTPUT_DIR, "serve_screenshot.png"))

    def test_a_bad_file_shows_the_message(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "broken.json")
            with open(path, "w") as f:
                f.write('{"region": {"min": [0, 0], "max": [10, 10]}, "lander": [], "hazards": []}')
            self.browser.find_element(By.ID, "upload").send_keys(path)
            message = self.wait_for(lambda b: b.find_element(By.CSS_SELECTOR, "#message.error"))
            text = message.text
        self.assertTrue(text.startswith("broken.json: "), text)
        self.assertIn("lander", text)
        # The old scenario stays, on the server and on the page.
        served = json.loads(self.server.request("GET", "/api/scenario")[2])
        self.assertEqual(len(served["hazards"]), len(self.scenario["hazards"]))
        self.assertIn(f"{len(self.scenario['hazards'])} hazards",
                      self.browser.find_element(By.ID, "scenario-name").text)

    def test_dragging_the_lander_onto_a_hazard_flags_it(self):
        record = self.solve_by_click(4.0, 12.5)
        pose = record["pose"]
        self.wait_for(lambda b: b.find_element(By.ID, "verify-status").get_attribute("data-safe") == "true")
        hazard = self.scenario["hazards"][0]
        cx = sum(p[0] for p in hazard) / len(hazard)
        cy = sum(p[1] for p in hazard) / len(hazard)
        (fx, fy), (hx, hy) = self.to_screen([(pose["x"], pose["y"]), (cx, cy)])
        pieces = self.browser.find_elements(By.CSS_SELECTOR, "#proposal path.piece")
        self.assertEqual(len(pieces), len(self.scenario["lander"]))
        # Grab the largest piece (the body) at its box centre and move F onto the hazard's centre
        # in steps, as a hand would.
        body = max(pieces, key=lambda e: e.size["width"] * e.size["height"])
        steps = 5
        chain = ActionChains(self.browser).click_and_hold(body)
        for _ in range(steps):
            chain.move_by_offset(int(round((hx - fx) / steps)), int(round((hy - fy) / steps)))
        chain.release().perform()
        status = self.browser.find_element(By.ID, "verify-status")
        self.wait_for(lambda b: status.get_attribute("data-safe") == "false")
        self.assertIn("OVERLAPS", status.text)
        self.assertTrue(self.browser.find_elements(By.CSS_SELECTOR, "#proposal path.piece.overlap"))
        self.assertTrue(self.browser.find_element(By.ID, "hazards-hit").get_attribute("d"))
        # The flagged pose is what verify says of it.
        proposal = self.browser.find_element(By.ID, "proposal")
        moved = [float(proposal.get_attribute(f"data-{k}")) for k in ("x", "y", "theta")]
        self.assertLess(math.hypot(moved[0] - cx, moved[1] - cy), 0.5)
        report, _ = self.server.post_json("/api/verify", {"pose": moved})
        self.assertFalse(report["safe"])
        # Turning it: the heading box sets theta, and verify answers for the turned pose.
        self.browser.execute_script("""
            const h = document.getElementById('heading');
            h.value = '90';
            h.dispatchEvent(new Event('change'));""")
        self.wait_for(lambda b: abs(float(proposal.get_attribute("data-theta")) - math.pi / 2) < 1e-9)
        turned = [float(proposal.get_attribute(f"data-{k}")) for k in ("x", "y", "theta")]
        self.assertEqual(turned[:2], moved[:2])
        expected = self.server.post_json("/api/verify", {"pose": turned})[0]["safe"]
        self.wait_for(lambda b: status.get_attribute("data-safe") == str(expected).lower())

    def test_an_overlapped_shape_is_outlined_as_given_and_holes_stay_open(self):
        # An L-shaped hazard (cut into convex pieces by the loader) and a square with a hole:
        # verify names hazard 1, the page outlines hazards[1] of GET /api/scenario, which must
        # be the L as given, not one of its pieces.
        ell = [[10, 10], [14, 10], [14, 11], [11, 11], [11, 14], [10, 14]]
        holed = {"outer": [[15, 15], [19, 15], [19, 19], [15, 19]],
                 "holes": [[[16, 16], [18, 16], [18, 18], [16, 18]]]}
        scenario = {"region": {"min": [0, 0], "max": [20, 20]},
                    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
                    "hazards": [[[2, 2], [4, 2], [3, 4]], ell, holed]}
        self.server.post_json("/api/scenario", json.dumps(scenario))
        self.browser.get(self.server.url)
        self.wait_for(lambda b: b.find_element(By.TAG_NAME, "body").get_attribute("data-ready"))
        hazards = self.browser.find_element(By.ID, "hazards")
        self.assertEqual(hazards.get_attribute("d").count("M"), 4)  # four rings in all
        inside = self.browser.execute_script("""
            const path = document.getElementById('hazards');
            return arguments[0].map(([x, y]) => path.isPointInFill(new DOMPoint(x, y)));""",
                                             [[17, 17], [15.5, 17], [10.5, 13], [12, 12]])
        self.assertEqual(inside, [False, True, True, False])  # the hole, the ring, the L, the notch
        self.browser.execute_async_script("""
            const done = arguments[arguments.length - 1];
            api('/api/verify', { pose: [10.5, 13, 0] }).then(({ json }) => {
              showVerify(json);
              done(true);
            });""")
        outline = self.browser.find_element(By.ID, "hazards-hit").get_attribute("d")
        self.assertEqual(outline.count("M"), 1, outline)
        numbers = [float(v) for v in outline.replace("M", " ").replace("L", " ")
                   .replace("Z", " ").split()]
        drawn = {(numbers[i], numbers[i + 1]) for i in range(0, len(numbers), 2)}
        self.assertEqual(drawn, {(float(x), float(y)) for x, y in ell})

    def test_compare_draws_every_method_and_the_picture_downloads(self):
        self.browser.find_element(By.CSS_SELECTOR, "#method option[value=compare]").click()
        self.click_world(4.0, 12.5)
        methods = json.loads(self.server.request("GET", "/api/methods")[2])["methods"]
        self.wait_for(lambda b: len(b.find_elements(By.CSS_SELECTOR, "#record-table tr")) ==
                      len(methods) + 1)
        drawn = {e.get_attribute("data-method")
                 for e in self.browser.find_elements(By.CSS_SELECTOR, "#results g.result")}
        self.assertTrue(drawn <= {m["name"] for m in methods})
        self.assertGreaterEqual(len(drawn), 3)
        # The SVG download: capture what the page would save.
        svg = self.browser.execute_script("""
            let saved = null;
            window.download = (name, type, text) => { saved = {name, type, text}; };
            document.getElementById('download-svg').click();
            return saved;""")
        self.assertEqual(svg["name"], "landing.svg")
        self.assertIn("<svg", svg["text"])
        self.assertIn('id="hazards"', svg["text"])
        self.assertEqual(svg["text"].count('class="result"'), len(drawn))
        # The record download: one line per method, each a record of that method.
        saved = self.browser.execute_script("""
            let saved = null;
            window.download = (name, type, text) => { saved = {name, type, text}; };
            document.getElementById('download-record').click();
            return saved;""")
        self.assertEqual(saved["name"], "record.json")
        lines = [json.loads(line) for line in saved["text"].splitlines() if line]
        self.assertEqual([r["method"] for r in lines], [m["name"] for m in methods])

    def test_a_map_of_12000_hazards_stays_usable(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "field.json")
            subprocess.run([CLI, "generate", path, "--count", "12000", "--seed", "3"],
                           check=True, capture_output=True, timeout=120)
            start = time.perf_counter()
            self.browser.find_element(By.ID, "upload").send_keys(path)
            self.wait_for(lambda b: "12000 hazards" in b.find_element(By.ID, "scenario-name").text)
            loaded_s = time.perf_counter() - start
        region = json.loads(self.server.request("GET", "/api/scenario")[2])["region"]
        start = time.perf_counter()
        record = self.solve_by_click((region["min"][0] + region["max"][0]) / 2,
                                     (region["min"][1] + region["max"][1]) / 2)
        solved_s = time.perf_counter() - start
        self.assertIn(record["status"], ("optimal", "feasible", "infeasible", "no_solution"))
        print(f"12000 hazards: upload and draw {loaded_s:.2f} s, click to pose {solved_s:.2f} s")


if __name__ == "__main__":
    unittest.main()
