"""Shared fixtures of the Python package's tests (run by ctest: tests/CMakeLists.txt sets
PYTHONPATH to the built package and COOPT to the command line they are compared with)."""
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    """Runs the coopt program; returns (exit status, stdout, stderr)."""
    program = os.environ["COOPT"]

    def run(*args):
        done = subprocess.run([program, *map(str, args)], capture_output=True, text=True)
        return done.returncode, done.stdout, done.stderr

    return run


def without_timing(document):
    """A solution.json's dict without what differs between two runs of the same solve."""
    d = json.loads(document) if isinstance(document, str) else dict(document)
    d.pop("timing", None)
    d["refinement"] = [{k: v for k, v in p.items() if k != "wall_time"} for p in d.get("refinement", [])]
    return d


@pytest.fixture(scope="session")
def example_plugin():
    return os.environ["COOPT_EXAMPLE_PLUGIN"]
