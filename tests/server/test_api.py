"""The server's API over real HTTP: the records against the command line's, and every error
status of FORMATS.md "Server API" (400, 404, 405, 413), on 127.0.0.1 only."""
import json
import os
import select
import socket
import tempfile
import time
import unittest

from serverproc import PAPER_MAP, Server, run_cli, without_time

BAD_SCENARIO = """{"region": {"min": [0, 0], "max": [10, 10]},
  "lander": [[[0, 0], [1, 0], [1, 1]]],
  "hazards": [[[0, 0], [2, 2], [2, 0], [0, 2]]]}"""


class ApiTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = Server(PAPER_MAP, "--time-limit", "20")

    @classmethod
    def tearDownClass(cls):
        code, err = cls.server.stop()
        assert code == 0, f"landsite serve exited with {code}: {err}"

    def assert_error(self, status, method, path, body=None, headers=None, contains=""):
        got, ctype, text = self.server.request(method, path, body, headers)
        self.assertEqual(got, status, f"{method} {path} {body!r:.80}: {text}")
        self.assertEqual(ctype, "application/json; charset=utf-8")
        message = json.loads(text)["error"]
        self.assertIn(contains, message)
        return message

    def test_page_and_scenario(self):
        status, ctype, text = self.server.request("GET", "/")
        self.assertEqual(status, 200)
        self.assertTrue(ctype.startswith("text/html"))
        self.assertIn("app.js", text)
        for path in ("/app.js", "/style.css", "/index.html"):
            self.assertEqual(self.server.request("GET", path)[0], 200, path)
        status, _, text = self.server.request("GET", "/api/scenario")
        self.assertEqual(status, 200)
        with open(PAPER_MAP) as f:
            original = json.load(f)
        served = json.loads(text)
        self.assertEqual(len(served["hazards"]), len(original["hazards"]))
        self.assertEqual(served["region"], original["region"])

    def test_solve_is_the_command_lines_record(self):
        for method, extra in (("exact", {"alternatives": 2, "margin": 0.1}), ("sweep", {}),
                              ("circle", {}), ("fine", {"reference-angles": 6})):
            body = {"target": [4, 12.5], "method": method, **extra}
            record, _ = self.server.post_json("/api/solve", body)
            args = ["solve", PAPER_MAP, "--target", "4,12.5", "--method", method, "--json"]
            for key, value in extra.items():
                args += [f"--{key}", str(value)]
            code, out, err = run_cli(*args)
            self.assertIn(code, (0, 1), err)
            self.assertEqual(without_time(record), without_time(json.loads(out)), method)

    def test_verify_is_the_command_lines_record(self):
        for pose in ((6.2, 8.4, 1.38), (4.0, 12.5, 0.0)):
            record, text = self.server.post_json("/api/verify", {"pose": list(pose)})
            code, out, _ = run_cli("verify", PAPER_MAP, "--pose", ",".join(map(repr, pose)), "--json")
            self.assertEqual(code, 0 if record["safe"] else 1)
            self.assertEqual(text, out.strip())

    def test_bad_requests_are_400(self):
        json_header = {"Content-Type": "application/json"}
        cases = [
            ("/api/solve", "{", "malformed JSON"),
            ("/api/solve", "", "is empty (expected a JSON object)"),
            ("/api/solve", "[1]", "expected a JSON object"),
            ("/api/solve", '{"target": [1, 2], "speed": 3}', "speed: unknown option"),
            ("/api/solve", '{"target": "1,2"}', "target: expected an array of 2 numbers"),
            ("/api/solve", '{"target": [1, 2], "margin": "wide"}', "margin: 'wide' is not"),
            ("/api/solve", '{"target": [1, 2], "alternatives": true}', "alternatives:"),
            ("/api/solve", '{"target": [1e999, 2]}', "target[0]: must be a finite number"),
            ("/api/solve", '{"target": [1, 2], "target": [3, 4]}', "target: this key appears twice"),
            ("/api/solve", '{"target": [1, 2], "margin": NaN}', "malformed JSON"),
            ("/api/solve", '{"target": [1, 2], "time-limit": 21}', "time-limit: more than"),
            ("/api/solve", '{"target": [1, 2], "time-limit": 1e300}', "time-limit: more than"),
            ("/api/verify", '{"pose": [1, 2]}', "pose: expected an array of 3 numbers"),
            ("/api/verify", '{"pose": [1, 2, 3], "extra": 0}', "extra: unknown field"),
            ("/api/scenario", "not json", ""),
        ]
        for path, body, message in cases:
            self.assert_error(400, "POST", path, body, json_header, message)

    def test_bad_scenario_is_the_command_lines_message_and_the_old_one_stays(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "bad.json")
            with open(path, "w") as f:
                f.write(BAD_SCENARIO)
            code, _, err = run_cli("solve", path)
            self.assertEqual(code, 2)
        prefix = f"landsite: error: {path}: "
        self.assertTrue(err.startswith(prefix), err)
        message = self.assert_error(400, "POST", "/api/scenario", BAD_SCENARIO)
        self.assertEqual(message, err[len(prefix):].strip())
        served = json.loads(self.server.request("GET", "/api/scenario")[2])
        with open(PAPER_MAP) as f:
            self.assertEqual(len(served["hazards"]), len(json.load(f)["hazards"]))

    def test_unknown_paths_are_404_and_wrong_methods_405(self):
        self.assert_error(404, "GET", "/api/nothing", contains="no such path: /api/nothing")
        self.assert_error(404, "GET", "/missing.html")
        self.assert_error(404, "GET", "/../../etc/passwd")
        self.assert_error(404, "POST", "/")
        self.assert_error(405, "GET", "/api/solve", contains="takes POST")
        self.assert_error(405, "PUT", "/api/verify", "{}")
        self.assert_error(405, "DELETE", "/api/scenario")

    def test_a_body_over_32_mib_is_413(self):
        # Announced: refused from the header, before any of it is read.
        self.assert_error(413, "POST", "/api/scenario", "x" * 16,
                          {"Content-Length": str(32 * 1024 * 1024 + 1)}, "32 MiB")
        # Sent in full.
        self.assert_error(413, "POST", "/api/scenario", " " * (32 * 1024 * 1024 + 1),
                          None, "32 MiB")
        # httplib caps form-encoded bodies (curl -d) at 8 KiB; the message says what to do.
        self.assert_error(413, "POST", "/api/scenario", " " * 9000,
                          {"Content-Type": "application/x-www-form-urlencoded"},
                          "send it as application/json")
        # Exactly at the limit is read (and then found not to be a scenario).
        self.assert_error(400, "POST", "/api/scenario", " " * (32 * 1024 * 1024))

    def test_the_server_still_answers_after_the_errors(self):
        record, _ = self.server.post_json("/api/solve", {"target": [4, 12.5]})
        self.assertEqual(record["status"], "optimal")


class StartupTest(unittest.TestCase):
    def test_another_host_warns(self):
        # 192.0.2.1 (TEST-NET-1) is no address of this machine: the warning, then the bind fails,
        # so no port is ever opened beyond loopback.
        code, _, err = run_cli("serve", PAPER_MAP, "--host", "192.0.2.1", "--port", "0")
        self.assertEqual(code, 2)
        self.assertIn("landsite: warning: --host 192.0.2.1: the server can be reached", err)
        self.assertIn("landsite: error: 192.0.2.1:0: cannot listen there", err)

    def assert_port_in_use(self, port):
        # A server that did start would serve until stopped: the timeout fails the test.
        code, _, err = run_cli("serve", PAPER_MAP, "--port", str(port), timeout=20)
        self.assertEqual(code, 2, err)
        self.assertIn(f"landsite: error: 127.0.0.1:{port}: cannot listen there: address in use "
                      f"(another program listens on port {port})", err)

    def test_a_port_in_use_is_an_error(self):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            s.listen()
            self.assert_port_in_use(s.getsockname()[1])

    def test_a_port_shared_with_so_reuseport_is_an_error(self):
        # Two sockets that both ask for SO_REUSEPORT may listen on one port, and the kernel
        # splits the connections between them: the server must not ask for it.
        with socket.socket() as s:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
            s.bind(("127.0.0.1", 0))
            s.listen()
            self.assert_port_in_use(s.getsockname()[1])

    def test_a_second_server_on_the_same_port_is_an_error(self):
        first = Server(PAPER_MAP)
        try:
            self.assert_port_in_use(first.port)
            record, _ = first.post_json("/api/solve", {"target": [4, 12.5]})
            self.assertEqual(record["status"], "optimal")
        finally:
            code, err = first.stop()
        self.assertEqual(code, 0, err)

    def test_the_time_limit_must_be_finite_and_positive(self):
        # NaN refused every request and let a request's own limit (1e300) pass the cap.
        for value, reason in (("nan", "'nan' is not a finite number"),
                              ("inf", "'inf' is not a finite number"),
                              ("1e999", "'1e999' is not a finite number"),
                              ("0", "must be positive, not 0"), ("-1", "must be positive")):
            code, _, err = run_cli("serve", PAPER_MAP, "--port", "0", "--time-limit", value,
                                   timeout=20)
            self.assertEqual(code, 2, value)
            self.assertIn("--time-limit", err)
            self.assertIn(reason, err)

    def test_a_bad_scenario_file_is_an_error(self):
        code, _, err = run_cli("serve", os.path.join(tempfile.gettempdir(), "no-such-map.json"))
        self.assertEqual(code, 2)
        self.assertIn("landsite: error: ", err)


class SlowClientTest(unittest.TestCase):
    """20 clients that send a header line a second (more than the 16 requests answered at once)
    keep no solve waiting, and each is dropped when the head's 5 s are up (docs/serve.md
    "Limits")."""

    def test_slow_clients_keep_no_solve_waiting_and_are_dropped(self):
        server = Server(PAPER_MAP)
        slow = []
        try:
            for _ in range(20):
                s = socket.create_connection(("127.0.0.1", server.port))
                s.sendall(b"POST /api/solve HTTP/1.1\r\n")
                slow.append(s)
            start = time.monotonic()
            time.sleep(1.0)
            for s in slow:
                s.sendall(b"X-Slow: 1\r\n")
            asked = time.monotonic()
            record, _ = server.post_json("/api/solve", {"target": [4, 12.5]})
            self.assertLess(time.monotonic() - asked, 3.0)
            self.assertEqual(record["status"], "optimal")
            answers = {}
            while time.monotonic() - start < 8.0 and len(answers) < len(slow):
                time.sleep(1.0)
                for i, s in enumerate(slow):
                    if i not in answers and not self.answered(s, answers, i):
                        s.sendall(b"X-Slow: 1\r\n")
            dropped_at = time.monotonic() - start
            self.assertEqual(sorted(answers), list(range(len(slow))), f"after {dropped_at:.1f} s")
            for answer in answers.values():
                self.assertTrue(answer.startswith(b"HTTP/1.1 408 "), answer)
        finally:
            for s in slow:
                s.close()
            code, err = server.stop()
        self.assertEqual(code, 0, err)

    @staticmethod
    def answered(s, answers, i):
        """True (and the answer kept) when the server has answered and closed `s`."""
        ready, _, _ = select.select([s], [], [], 0)
        if not ready:
            return False
        answer = b""
        s.settimeout(2.0)
        try:
            while chunk := s.recv(4096):
                answer += chunk
        except OSError:
            pass
        answers[i] = answer
        return True


if __name__ == "__main__":
    unittest.main()
