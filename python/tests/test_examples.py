"""The examples in examples/python run headless and produce what they say."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def run_example(name, *args, cwd=None):
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, env={**os.environ, "MPLBACKEND": "Agg"}, timeout=600)
    assert done.returncode == 0, done.stderr
    return done


def test_margin_map_draws_a_png(tmp_path):
    out = tmp_path / "margin_map.png"
    done = run_example("margin_map.py", out, "--count", 5)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "25 cases" in done.stdout


def test_sweep_arrays_prints_the_table():
    done = run_example("sweep_arrays.py", "--values", 2)
    lines = done.stdout.splitlines()
    assert lines[0].startswith("4 cases, 0 failed")
    assert len(lines) == 2 + 4 + 1


def test_tune_progress_shows_a_bar_and_the_tuned_parameters(tmp_path):
    done = run_example("tune_progress.py", "--max-evals", 30, "--out", tmp_path)
    assert "[" in done.stderr and "/30 evaluations" in done.stderr
    assert " evaluations, objective " in done.stdout
    assert (tmp_path / "gain_table.h").exists()
