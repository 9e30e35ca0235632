"""The examples in examples/python run headless and produce what they say."""

import json
import os
import subprocess
import sys

from conftest import SOURCE_DIR, run_cli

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


def test_sweep_arrays_prints_the_table(tmp_path):
    done = run_example("sweep_arrays.py", "--values", 2)
    lines = done.stdout.splitlines()
    with open(os.path.join(SOURCE_DIR, "examples", "sweeps", "temperature_slip.json"), encoding="utf-8") as f:
        config = json.load(f)
    for axis in config["sweep"]["axes"]:
        axis["values"] = axis["values"][:2]
    (tmp_path / "grid.json").write_text(json.dumps(config))
    run_cli("sweep", "--config", tmp_path / "grid.json", "--out", tmp_path / "cli")
    failed = json.loads((tmp_path / "cli" / "summary.json").read_text())["failed"]  # the cold cases do not engage
    assert lines[0].startswith(f"4 cases, {failed} failed")
    assert len(lines) == 2 + 4 + 1


def test_tune_progress_shows_a_bar_and_the_tuned_parameters(tmp_path):
    done = run_example("tune_progress.py", "--max-evals", 30, "--out", tmp_path)
    assert "[" in done.stderr and "/30 evaluations" in done.stderr
    assert " evaluations, objective " in done.stdout
    assert (tmp_path / "gain_table.h").exists()
