"""Shared helpers of the Python tests: the CLI as a user runs it, for comparison."""

import os
import subprocess

import numpy as np
import pytest

EXE = os.environ.get("DCTSYNC_EXE", "dctsync")
SOURCE_DIR = os.environ.get("DCTSYNC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))

# A tune small enough for a test (the settings of tests/apps/tune_command_test.cpp).
SMALL_TUNE = {
    "tune.scenarios": ["normal"], "tune.monte_carlo_draws": 1, "tune.screening_draws": 4,
    "tune.line_scan_points": 3, "tune.validation_draws": 3, "tune.ensemble": 2, "tune.selection_draws": 3,
}


def run_cli(*args, check=True):
    """Runs the dctsync executable; returns the CompletedProcess (text)."""
    done = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode not in (0, 1):
        raise AssertionError(f"dctsync {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
    return done


def set_args(sets):
    """Returns the --set arguments of a dict path -> value, as the CLI takes them."""
    import json
    out = []
    for path, value in sets.items():
        out += ["--set", f"{path}={json.dumps(value)}"]
    return out


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def csv_columns(path):
    """Returns a numeric CSV file as a dict of column -> float array (NaN for an empty cell), read
    independently of dctsync."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    table = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)  # an empty cell is NaN
    return {name: table[:, j] for j, name in enumerate(header)}


def without_timing(document):
    """The document without its wall-clock fields, at any depth (the only ones a rerun changes)."""
    if isinstance(document, dict):
        return {k: without_timing(v) for k, v in document.items() if k not in ("wall_s", "cases_per_s")}
    if isinstance(document, list):
        return [without_timing(v) for v in document]
    return document


@pytest.fixture
def folder(tmp_path):
    """A fresh folder for one side's outputs: folder("cli"), folder("py")."""
    def make(name):
        path = tmp_path / name
        path.mkdir()
        return path
    return make
