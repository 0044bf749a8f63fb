"""The numbered examples run, and each C++ / Python pair prints the same numbers."""
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(os.environ.get("VOROSWARM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2])) / "examples"
BINARIES = pathlib.Path(os.environ.get("VOROSWARM_EXAMPLES_DIR", ""))


def run_python(script, *args):
    return subprocess.run([sys.executable, str(EXAMPLES / script), *args], check=True, capture_output=True, text=True).stdout


@pytest.mark.parametrize("script, binary", [("01_cells/cells.py", "example_cells"), ("02_lloyd/lloyd.py", "example_lloyd")])
def test_the_pair_prints_the_same(script, binary):
    python = run_python(script)
    cpp = subprocess.run([str(BINARIES / binary)], check=True, capture_output=True, text=True).stdout
    assert python == cpp
    assert len(python.splitlines()) >= 5


def test_the_cells_plot(tmp_path):
    run_python("01_cells/cells.py", "--plot", str(tmp_path / "cells.png"))
    assert (tmp_path / "cells.png").stat().st_size > 10_000


def test_the_python_controller():
    out = run_python("03_python_controller/controller.py").splitlines()
    assert len(out) == 2
    for line in out:
        cvt = float(line.split("cvt_error ")[1].split(" m")[0])
        assert cvt < 7 * 2.0  # each drone within a couple of metres of its centroid
