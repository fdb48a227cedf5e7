"""Builds the landsite Python module with the project's CMake build, for pip.

    pip install --no-build-isolation .

runs CMake (configure once, then build the `landsite_python` target) and puts the module in the
wheel; docs/python.md "Installing with pip". The CMake build folder is
build/python-<interpreter tag> under the source tree, or LANDSITE_CMAKE_BUILD_DIR when set (an
existing, configured build folder: only what changed is rebuilt). The metadata is in
pyproject.toml; the version is the one of CMakeLists.txt.
"""

import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    """The version of `project(landsite VERSION ...)` in CMakeLists.txt: one place for it."""
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"project\(\s*landsite\s+VERSION\s+([0-9][0-9.]*)", text)
    if not match:
        raise RuntimeError("CMakeLists.txt: no project(landsite VERSION ...)")
    return match.group(1)


def cmake_build_dir():
    given = os.environ.get("LANDSITE_CMAKE_BUILD_DIR")
    if given:
        return Path(given).resolve()
    return ROOT / "build" / f"python-{sys.implementation.cache_tag}"


BUILD_DIR = cmake_build_dir()


class CMakeBuild(build_ext):
    """build_ext that lets CMake build the module and copies it where the wheel expects it."""

    def build_extension(self, ext):
        if not (BUILD_DIR / "CMakeCache.txt").exists():
            self.configure()
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(BUILD_DIR), "--target", "landsite_python",
                        "--parallel", jobs], check=True)
        built = BUILD_DIR / "python" / ("landsite" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.is_file():
            raise RuntimeError(
                f"{built} was not built: the CMake build folder {BUILD_DIR} builds the module "
                f"for another Python than {sys.executable}, or not at all (see its CMake "
                "output: pybind11-dev and python3-dev are needed)")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)

    @staticmethod
    def configure():
        # The interpreter's real file, not a virtual environment's link to it: the build folder
        # outlives the environment that first configured it.
        python = os.path.realpath(sys.executable)
        command = ["cmake", "-S", str(ROOT), "-B", str(BUILD_DIR),
                   "-DCMAKE_BUILD_TYPE=Release", "-DLANDSITE_BUILD_TESTS=OFF",
                   "-DLANDSITE_BUILD_BENCH=OFF", "-DLANDSITE_BUILD_PYTHON=ON",
                   f"-DPython_EXECUTABLE={python}"]
        if shutil.which("ccache") and "CMAKE_CXX_COMPILER_LAUNCHER" not in os.environ:
            command.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(command, check=True)


# setuptools' own build and metadata folders go inside the CMake build folder, so that an
# in-tree pip build leaves the source tree as it was.
(BUILD_DIR / "setuptools").mkdir(parents=True, exist_ok=True)

setup(
    version=project_version(),
    ext_modules=[Extension("landsite", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    packages=[],
    py_modules=[],
    options={
        "build": {"build_base": str(BUILD_DIR / "setuptools")},
        "egg_info": {"egg_base": str(BUILD_DIR / "setuptools")},
    },
)
