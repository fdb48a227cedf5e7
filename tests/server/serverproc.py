"""Starts `landsite serve` on a free loopback port for a test and stops it cleanly.

The executable, the sources and the output folder come from the environment CTest sets
(tests/server/CMakeLists.txt): LANDSITE_CLI, LANDSITE_SOURCE_DIR, LANDSITE_TEST_OUTPUT.
"""
import http.client
import json
import os
import re
import signal
import subprocess

CLI = os.environ.get("LANDSITE_CLI", "landsite")
SOURCE_DIR = os.environ.get("LANDSITE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
OUTPUT_DIR = os.environ.get("LANDSITE_TEST_OUTPUT", ".")
PAPER_MAP = os.path.join(SOURCE_DIR, "examples", "paper_map.json")

URL_LINE = re.compile(r"^landsite: serving .* at http://127\.0\.0\.1:(\d+)/$")


class Server:
    """`landsite serve SCENARIO --port 0` on 127.0.0.1; the port is read from the line it prints."""

    def __init__(self, scenario=PAPER_MAP, *extra):
        self.process = subprocess.Popen(
            [CLI, "serve", scenario, "--port", "0", *extra],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.process.stdout.readline().rstrip("\n")
        match = URL_LINE.match(line)
        if not match:
            self.process.kill()
            _, err = self.process.communicate()
            raise RuntimeError(f"landsite serve did not start: {line!r} {err!r}")
        self.port = int(match.group(1))
        self.url = f"http://127.0.0.1:{self.port}/"

    def request(self, method, path, body=None, headers=None):
        """One request on a fresh connection: (status, content type, body text)."""
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
        try:
            if isinstance(body, (dict, list)):
                body = json.dumps(body)
            conn.request(method, path, body=body, headers=headers or {})
            response = conn.getresponse()
            text = response.read().decode("utf-8")
            return response.status, response.getheader("Content-Type"), text
        finally:
            conn.close()

    def post_json(self, path, body):
        """POST a body, expect 200, return the parsed answer and its text."""
        status, _, text = self.request("POST", path, body, {"Content-Type": "application/json"})
        if status != 200:
            raise AssertionError(f"POST {path}: HTTP {status}: {text}")
        return json.loads(text), text

    def stop(self):
        """SIGTERM, then the exit code (0: a clean shutdown) and what it wrote to stderr."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        try:
            _, err = self.process.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            _, err = self.process.communicate()
        return self.process.returncode, err


def run_cli(*args, timeout=300):
    """The command line's exit code, stdout and stderr."""
    done = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout)
    return done.returncode, done.stdout, done.stderr


def without_time(record):
    """A record without its wall time, the one field that differs between two runs."""
    record = dict(record)
    record.pop("time_ms", None)
    return record
