"""Load: 500 solve requests from 16 concurrent clients on 127.0.0.1. None may be lost, each must
be the command line's record for its target and method (time_ms aside), and the server must
shut down cleanly afterwards. The latencies are written to LANDSITE_TEST_OUTPUT/server_load.json
(the numbers in docs/serve.md come from there); they are reported, never asserted."""
import json
import os
import random
import tempfile
import threading
import time
import unittest

from serverproc import OUTPUT_DIR, PAPER_MAP, Server, run_cli, without_time

REQUESTS = 500
CLIENTS = 16
METHODS = ("exact", "sweep", "circle")


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


class LoadTest(unittest.TestCase):
    def test_500_requests_from_16_clients(self):
        with open(PAPER_MAP) as f:
            region = json.load(f)["region"]
        rng = random.Random(12)
        targets = [(round(rng.uniform(region["min"][0], region["max"][0]), 3),
                    round(rng.uniform(region["min"][1], region["max"][1]), 3))
                   for _ in range(REQUESTS)]
        jobs = [(i, targets[i], METHODS[i % len(METHODS)]) for i in range(REQUESTS)]

        # The command line's records: one run per method over its targets (JSON Lines).
        expected = {}
        with tempfile.TemporaryDirectory() as folder:
            for method in METHODS:
                mine = [job for job in jobs if job[2] == method]
                csv = os.path.join(folder, f"{method}.csv")
                with open(csv, "w") as f:
                    f.writelines(f"{x!r},{y!r}\n" for _, (x, y), _ in mine)
                code, out, err = run_cli("solve", PAPER_MAP, "--targets", csv, "--method", method,
                                         "--json")
                self.assertIn(code, (0, 1), err)
                lines = out.splitlines()
                self.assertEqual(len(lines), len(mine))
                for (i, _, _), line in zip(mine, lines):
                    expected[i] = without_time(json.loads(line))

        server = Server(PAPER_MAP)
        answers, latencies, failures = {}, [], []
        lock = threading.Lock()
        queue = list(reversed(jobs))

        def client():
            while True:
                with lock:
                    if not queue:
                        return
                    i, target, method = queue.pop()
                start = time.perf_counter()
                try:
                    status, _, text = server.request("POST", "/api/solve",
                                                     {"target": list(target), "method": method},
                                                     {"Content-Type": "application/json"})
                except OSError as e:  # a lost request
                    with lock:
                        failures.append((i, repr(e)))
                    continue
                elapsed_ms = 1000 * (time.perf_counter() - start)
                with lock:
                    latencies.append(elapsed_ms)
                    if status == 200:
                        answers[i] = json.loads(text)
                    else:
                        failures.append((i, f"HTTP {status}: {text}"))

        wall = time.perf_counter()
        threads = [threading.Thread(target=client) for _ in range(CLIENTS)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        wall = time.perf_counter() - wall
        code, err = server.stop()

        self.assertEqual(failures, [])
        self.assertEqual(len(answers), REQUESTS)
        for i, record in answers.items():
            self.assertEqual(without_time(record), expected[i], f"request {i}: {jobs[i]}")
        self.assertEqual(code, 0, err)

        summary = {
            "requests": REQUESTS, "clients": CLIENTS, "methods": list(METHODS),
            "scenario": "examples/paper_map.json",
            "latency_ms": {"p50": round(percentile(latencies, 0.50), 2),
                           "p90": round(percentile(latencies, 0.90), 2),
                           "p99": round(percentile(latencies, 0.99), 2),
                           "max": round(max(latencies), 2)},
            "solve_time_ms_p50": round(percentile([a["time_ms"] for a in answers.values()], 0.5), 3),
            "wall_s": round(wall, 2), "requests_per_s": round(REQUESTS / wall, 1),
            "cpus": os.cpu_count(), "load_average": os.getloadavg(),
        }
        with open(os.path.join(OUTPUT_DIR, "server_load.json"), "w") as f:
            json.dump(summary, f, indent=2)
        print(json.dumps(summary))


if __name__ == "__main__":
    unittest.main()
