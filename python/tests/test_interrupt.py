"""Long runs stop cleanly: a progress callback that raises stops a tune, and so does Ctrl-C, within a
second, with nothing written."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import dctsync
from conftest import SMALL_TUNE


class Stop(Exception):
    pass


def test_a_raising_callback_stops_the_tune_and_its_exception_propagates(tmp_path):
    calls = []

    def progress(info):
        calls.append(info["evaluations"])
        if len(calls) == 3:
            raise Stop("enough")

    started = time.monotonic()
    with pytest.raises(Stop):
        dctsync.tune(set=SMALL_TUNE, max_evals=100000, progress=progress, out=tmp_path)
    assert len(calls) == 3
    assert time.monotonic() - started < 60
    assert list(tmp_path.iterdir()) == []


def test_progress_reports_each_tunes_budget_and_growing_evaluations():
    seen = []
    dctsync.tune(set=SMALL_TUNE, max_evals=30, progress=seen.append)
    members = SMALL_TUNE["tune.ensemble"]
    assert seen and all(s["max_evaluations"] == 30 // members and s["members"] == members for s in seen)
    assert {s["member"] for s in seen} == set(range(members))
    for member in range(members):
        evaluations = [s["evaluations"] for s in seen if s["member"] == member]
        assert evaluations == sorted(evaluations) and 0 < evaluations[-1] <= 30 // members


CHILD = textwrap.dedent("""
    import sys, dctsync
    def progress(info):
        if info["evaluations"] == 2:
            print("running", flush=True)
    try:
        dctsync.tune(set={"tune.scenarios": ["normal"]}, max_evals=100000, progress=progress, out=sys.argv[1])
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(130)
""")


def test_ctrl_c_during_tune_stops_it_within_a_second(tmp_path):
    out = tmp_path / "out"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(out)], stdout=subprocess.PIPE, text=True,
                             env=os.environ.copy())
    try:
        assert child.stdout.readline().strip() == "running"
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        assert child.stdout.readline().strip() == "interrupted"
        child.wait(timeout=30)
        stopped_after_s = time.monotonic() - sent
    finally:
        child.kill()
    assert child.returncode == 130
    assert stopped_after_s < 1.0, f"stopped {stopped_after_s:.2f} s after SIGINT"
    assert not out.exists() or list(out.iterdir()) == []
