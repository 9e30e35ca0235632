"""dctsync from Python: the same entry points as the ``dctsync`` command, with the same numbers.

Each function takes ``config`` (a dict merged onto the thesis baseline, or a JSON file's path),
``set`` (a dict of config path -> value, applied like ``--set``) and the command's options as
keywords; it returns the command's JSON document as Python objects (the names and units of the
files), with traces and sweep results as dicts of NumPy arrays. ``out`` (a folder) also writes the
command's files there, byte for byte as the command would. Bad input raises ``InputError``.
"""

import csv
import io
import json
import os
import tempfile

import numpy as np

from . import _dctsync
from . import config
from ._errors import InputError
from ._request import config_request

__version__ = _dctsync.version
__all__ = ["InputError", "Result", "config", "design", "simulate", "reproduce", "tune", "calibrate", "sweep",
           "scenarios"]


class Result(dict):
    """A command's JSON document as a dict, with ``exit_status`` (the command's exit status: 0 ok,
    1 a result the user must see, e.g. a failed row) and ``messages`` (the lines it prints when done)."""

    def __init__(self, document, exit_status, messages):
        super().__init__(document)
        self.exit_status = exit_status
        self.messages = list(messages)


def _finish(result, out, document):
    """Writes the files into ``out`` (if given); returns ``document`` as a Result, every JSON
    document by file name, the trace."""
    status, documents, files, messages, trace = result
    if out is not None:
        _dctsync.write_outputs(os.fspath(out), list(files.items()))
    return Result(documents[document], status, messages), documents, trace


def design(config=None, set=None, *, out=None):
    """Runs ``dctsync design``: the linear analysis of the transport loop (or a user plant).

    Returns design.json as a Result (a dict).
    """
    result = _dctsync.design(config_request(config, set), None if out is None else os.fspath(out))
    return _finish(result, out, "design.json")[0]


def simulate(config=None, set=None, *, scenario=None, open_loop=False, trace=True, tooth_offsets=None, out=None):
    """Runs ``dctsync simulate``: a built-in ``scenario`` (or the configured one) in closed loop,
    or the plant alone with ``open_loop``; ``tooth_offsets=N`` also runs the closed loop at N
    dog-tooth offsets over one pitch (``--tooth-offsets N``: metrics.json's ``tooth_offsets``).

    Returns metrics.json as a dict; with ``trace`` its ``"trace"`` holds the trace.csv columns as
    NumPy arrays (``result["trace"]["t_s"]``).
    """
    offsets = 0 if tooth_offsets is None else int(tooth_offsets)
    if tooth_offsets is not None and not 1 <= offsets <= 100000:
        raise ValueError(f"tooth_offsets = {tooth_offsets}; must be in [1, 100000] (as --tooth-offsets)")
    result = _dctsync.simulate(config_request(config, set, scenario), open_loop, trace, offsets, out is not None)
    metrics, _, columns = _finish(result, out, "metrics.json")
    if columns is not None:
        metrics["trace"] = columns
    return metrics


def reproduce(config=None, set=None, *, out=None):
    """Runs ``dctsync reproduce``: every docs/reference.md row, the thesis' value beside ours.

    Returns reproduction.json as a dict.
    """
    result = _dctsync.reproduce(config_request(config, set), None if out is None else os.fspath(out))
    return _finish(result, out, "reproduction.json")[0]


def _integer(value):
    return None if value is None else int(value)


def _flags(values):
    """Returns a command's flags as the "PATH=VALUE" settings the CLI makes of them (unset ones left out)."""
    return [f"{path}={json.dumps(value)}" for path, value in values.items() if value is not None]


def tune(config=None, set=None, *, solver=None, max_evals=None, seed=None, pareto=None, progress=None, out=None):
    """Runs ``dctsync tune`` (``solver``, ``max_evals``, ``seed``, ``pareto`` as its flags).

    ``progress(info)`` is called after each evaluation with a dict (``evaluations`` and
    ``max_evaluations`` of the current tune, whose budget is ``max_evals`` shared by the
    ``members`` of the ensemble, ``best_objective``, ``elapsed_s``, ``point``, ``points``, ...); if it raises,
    the run stops and the exception propagates, as does KeyboardInterrupt (Ctrl-C), with nothing
    written. Returns tune.json as a dict, with ``"gain_table"`` (gain_table.json) and
    ``"tuned_config"`` (tuned_config.json) added.
    """
    flags = _flags({"tune.solver": solver, "tune.max_evaluations": _integer(max_evals), "seed": _integer(seed),
                    "tune.pareto_points": _integer(pareto)})
    result = _dctsync.tune(config_request(config, set, None, flags), None if out is None else os.fspath(out), progress)
    document, documents, _ = _finish(result, out, "tune.json")
    document["gain_table"] = documents["gain_table.json"]
    document["tuned_config"] = documents["tuned_config.json"]
    return document


def calibrate(config=None, set=None, *, solver=None, max_evals=None, seed=None, progress=None, out=None):
    """Runs ``dctsync calibrate`` (config section ``calibrate``; ``solver``, ``max_evals``, ``seed``
    as its flags): the plant leaves fitted to measured logs, with their uncertainty.

    ``progress(info)`` is called after each evaluation with a dict (``evaluations``,
    ``max_evaluations``, ``best_objective`` (chi2), ``elapsed_s``); if it raises, the solve stops
    at its next evaluation and the exception propagates, as does KeyboardInterrupt (Ctrl-C), with
    nothing written. Returns calibrate.json as a dict, with ``"calibrated_config"``
    (calibrated_config.json) added.
    """
    flags = _flags({"calibrate.solver.algorithm": solver, "calibrate.solver.max_evaluations": _integer(max_evals),
                    "calibrate.seed": _integer(seed)})
    result = _dctsync.calibrate(config_request(config, set, None, flags), None if out is None else os.fspath(out), progress)
    document, documents, _ = _finish(result, out, "calibrate.json")
    document["calibrated_config"] = documents["calibrated_config.json"]
    return document


def _columns(csv_text):
    """Returns a CSV table as a dict of column -> NumPy array (float where every cell is a number
    or empty, NaN for empty; str otherwise)."""
    rows = list(csv.reader(io.StringIO(csv_text)))
    header, body = rows[0], rows[1:]
    columns = {}
    for j, name in enumerate(header):
        cells = [row[j] for row in body]
        try:
            columns[name] = np.array([float(c) if c != "" else np.nan for c in cells], dtype=float)
        except ValueError:
            columns[name] = np.array(cells, dtype=str)
    return columns


def sweep(config=None, set=None, *, jobs=None, progress=None, out=None):
    """Runs ``dctsync sweep`` (config section ``sweep``) on ``jobs`` threads (default: all cores).

    ``progress(info)`` receives ``done_cases``, ``total_cases``, ``failed_rows``, ``elapsed_s``.
    Returns summary.json as a dict with ``"results"``: results.csv as a dict of NumPy arrays
    (numbers as float, NaN for empty cells; ``case`` as float too; ``scenario``, ``status`` as str).
    Without ``out`` the files go to a temporary folder that is removed afterwards.
    """
    with tempfile.TemporaryDirectory(prefix="dctsync-sweep-") as scratch:
        folder = os.fspath(out) if out is not None else scratch
        status, _, _, messages, _ = _dctsync.sweep(config_request(config, set), folder, int(jobs or 0), progress)
        with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
            summary = Result(json.load(f), status, messages)
        with open(os.path.join(folder, "results.csv"), encoding="utf-8") as f:
            summary["results"] = _columns(f.read())
    return summary


def scenarios():
    """Returns the built-in scenarios as a dict name -> one-line summary."""
    return config.scenarios()
