# Shared fixtures of the Python module's tests. They run with Debian's /usr/bin/python3 and the
# module from the build tree (PYTHONPATH=BUILD/python, set by CTest; python/CMakeLists.txt).
import os
import pathlib
import subprocess

import pytest

import wbtune

SOURCE_DIR = pathlib.Path(os.environ.get("WBTUNE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
OBSTACLE = SOURCE_DIR / "scenarios" / "obstacle_avoidance.yaml"


def wbtune_binary():
    binary = os.environ.get("WBTUNE_BINARY")
    if not binary:
        pytest.skip("WBTUNE_BINARY is not set (CTest sets it to the wbtune executable)")
    return binary


def run_cli(*args, cwd=None, env=None):
    """The wbtune executable with args: (exit code, stdout, stderr)."""
    done = subprocess.run([wbtune_binary(), *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env)
    return done.returncode, done.stdout, done.stderr


@pytest.fixture(scope="session")
def obstacle():
    return wbtune.Scenario.load(OBSTACLE)


@pytest.fixture(scope="session")
def nominal_rollout(obstacle, tmp_path_factory):
    return obstacle.rollout(out=tmp_path_factory.mktemp("nominal"))
