"""Shared fixtures of the Python module's tests: the tools' folder and the source tree.

ctest sets WB_BIN_DIR (build/bin) and WB_SOURCE_DIR and puts build/python on PYTHONPATH.
"""
import os
import pathlib
import subprocess

import pytest


def _path(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run the tests through ctest, or set it by hand")
    return pathlib.Path(value)


@pytest.fixture
def bin_dir():
    return _path("WB_BIN_DIR")


@pytest.fixture
def source_dir():
    return _path("WB_SOURCE_DIR")


@pytest.fixture
def run_tool(bin_dir):
    """Runs a tool of build/bin with arguments; returns the CompletedProcess (text)."""

    def run(tool, *args, cwd=None):
        return subprocess.run([str(bin_dir / tool), *map(str, args)], capture_output=True, text=True, cwd=cwd)

    return run
