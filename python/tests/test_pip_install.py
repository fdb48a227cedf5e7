"""`pip install --no-build-isolation .` from the repository root, as a user runs it.

Run by CTest (python/CMakeLists.txt): makes a virtual environment with --system-site-packages
(Debian's setuptools, wheel and numpy), pip-installs the source tree into it offline, then
imports the installed module from outside the source tree and solves with it.
LANDSITE_CMAKE_BUILD_DIR names the project's configured build folder, which setup.py reuses, so
that the module is not compiled a second time.
"""

import os
import pathlib
import subprocess
import sys
import tempfile
import textwrap
import unittest

SOURCE_DIR = pathlib.Path(
    os.environ.get("LANDSITE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))

# Run inside the environment, from a folder outside the source tree.
CHECK = textwrap.dedent("""
    import pathlib, sys
    import numpy as np
    import landsite
    assert pathlib.Path(landsite.__file__).is_relative_to(sys.prefix), landsite.__file__
    examples = pathlib.Path(sys.argv[1])
    scenario = landsite.load_scenario(examples / "paper_map.json")
    planner = landsite.Planner(scenario)
    result = planner.solve(scenario.target)
    assert result.status == landsite.Status.optimal, result
    assert landsite.verify(scenario, result.pose).safe
    many = planner.solve_many(np.array([[scenario.target.x, scenario.target.y]]), threads=2)
    assert many.x[0] == result.pose.t.x and many.offset[0] == result.offset, many
    print(landsite.__version__, landsite.__file__)
""")


def run(command, **kwargs):
    done = subprocess.run(command, capture_output=True, text=True, check=False, **kwargs)
    if done.returncode != 0:
        raise AssertionError(f"{command} exited {done.returncode}:\n{done.stdout}\n{done.stderr}")
    return done.stdout


class PipInstallTest(unittest.TestCase):
    def test_pip_install_into_a_virtual_environment(self):
        with tempfile.TemporaryDirectory(prefix="landsite-pip-") as tmp:
            venv = pathlib.Path(tmp) / "venv"
            run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)])
            python = venv / "bin" / "python"
            env = dict(os.environ, PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INPUT="1")
            env.pop("PYTHONPATH", None)  # the installed module, not the build folder's
            run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index",
                 "--no-cache-dir", "."], cwd=SOURCE_DIR, env=env)
            out = run([str(python), "-c", CHECK, str(SOURCE_DIR / "examples")], cwd=tmp, env=env)
            self.assertIn(str(venv), out)
            # The in-tree build left no build products in the source tree.
            for name in ("landsite.egg-info", "build/lib", "build/bdist.linux-x86_64"):
                self.assertFalse((SOURCE_DIR / name).exists(), msg=name)


if __name__ == "__main__":
    unittest.main()
