"""Each function gives what the command gives for the same input: byte-equal files, equal numbers."""

import json

import numpy as np

import dctsync
from conftest import SMALL_TUNE, csv_columns, read_bytes, run_cli, set_args, without_timing

DELAY = {"plant.hydraulics.delay_s": 0.008}


def test_config_dump_is_the_cli_dump_and_defaults_are_the_baseline():
    assert dctsync.config.dump_text(set=DELAY) == run_cli("config", "--dump", *set_args(DELAY)).stdout
    assert dctsync.config.defaults() == json.loads(run_cli("config", "--dump").stdout)
    assert dctsync.config.dump(set=DELAY)["plant"]["hydraulics"]["delay_s"] == 0.008


def test_a_config_dict_merges_like_a_config_file(tmp_path):
    patch = {"plant": {"fork": {"mass_kg": 0.45}}, "scenario": {"oil_temperature_C": 40.0}}
    path = tmp_path / "patch.json"
    path.write_text(json.dumps(patch))
    assert dctsync.config.dump(patch) == json.loads(run_cli("config", "--dump", "--config", path).stdout)
    assert dctsync.config.dump(path) == dctsync.config.dump(patch)


def test_scenarios_are_the_cli_list():
    names = [line.split()[0] for line in run_cli("scenarios").stdout.splitlines()]
    assert list(dctsync.scenarios()) == names
    assert "normal" in names


def test_design_writes_the_cli_bytes(folder):
    cli, py = folder("cli"), folder("py")
    run_cli("design", "--out", cli, *set_args(DELAY))
    result = dctsync.design(set=DELAY, out=py)
    for name in ("design.json", "design.md", "design.html"):
        assert read_bytes(py / name) == read_bytes(cli / name), name
    assert result == json.loads(read_bytes(cli / "design.json"))
    assert result.exit_status == 0


def metrics_lines(path):
    """metrics.json's lines but its wall-clock time."""
    return [line for line in read_bytes(path).splitlines() if not line.lstrip().startswith(b'"wall_s"')]


def test_simulate_gives_the_cli_metrics_and_trace(folder):
    cli, py = folder("cli"), folder("py")
    run_cli("simulate", "--scenario", "cold_positive_slip", "--out", cli, *set_args(DELAY))
    result = dctsync.simulate(scenario="cold_positive_slip", set=DELAY, out=py)
    assert metrics_lines(py / "metrics.json") == metrics_lines(cli / "metrics.json")
    assert read_bytes(py / "trace.csv") == read_bytes(cli / "trace.csv")
    trace = result.pop("trace")
    assert without_timing(result) == without_timing(json.loads(read_bytes(cli / "metrics.json")))
    expected = csv_columns(cli / "trace.csv")
    assert list(trace) == list(expected)
    for name, column in expected.items():
        np.testing.assert_array_equal(trace[name], column, err_msg=name)
    assert len(trace["t_s"]) > 100


def test_simulate_without_trace_has_the_same_metrics():
    with_trace = dctsync.simulate(scenario="normal")
    without = dctsync.simulate(scenario="normal", trace=False)
    with_trace.pop("trace")
    assert "trace" not in without
    assert without_timing(without) == without_timing(with_trace)


def test_simulate_over_tooth_offsets_gives_the_cli_probabilities(folder):
    cli, py = folder("cli"), folder("py")
    run_cli("simulate", "--tooth-offsets", 4, "--out", cli)
    result = dctsync.simulate(tooth_offsets=4, trace=False, out=py)
    assert metrics_lines(py / "metrics.json") == metrics_lines(cli / "metrics.json")
    offsets = result["tooth_offsets"]
    assert offsets == json.loads(read_bytes(cli / "metrics.json"))["tooth_offsets"]
    assert offsets["n"] == 4 and all(g["offsets"] == 4 for g in offsets["per_gear"].values())


def test_open_loop_simulate_gives_the_cli_metrics(folder):
    cli = folder("cli")
    run_cli("simulate", "--open-loop", "--out", cli)
    result = dctsync.simulate(open_loop=True)
    result.pop("trace")
    assert without_timing(result) == without_timing(json.loads(read_bytes(cli / "metrics.json")))
    assert result["open_loop"] is True


def test_reproduce_writes_the_cli_bytes(folder):
    cli, py = folder("cli"), folder("py")
    run_cli("reproduce", "--out", cli)
    result = dctsync.reproduce(out=py)
    for name in ("reproduction.json", "reproduction.md"):
        assert read_bytes(py / name) == read_bytes(cli / name), name
    assert [row["id"] for row in result["rows"]][:1] == ["T1"]


def test_tune_gives_the_cli_gains_whatever_the_thread_count(folder):
    cli, py = folder("cli"), folder("py")
    run_cli("tune", "--max-evals", 30, "--seed", 5, "--out", cli, *set_args(SMALL_TUNE))
    result = dctsync.tune(set={**SMALL_TUNE, "tune.threads": 1}, max_evals=30, seed=5, out=py)
    for name in ("gain_table.csv", "gain_table.md", "gain_table.h", "tuned_config.json"):
        assert read_bytes(py / name) == read_bytes(cli / name), name

    def same_run(document):  # the run's numbers: the thread count it was given and its wall time aside
        document = without_timing(document)
        document["config"]["tune"].pop("threads")
        return document

    cli_tune, cli_gains = (json.loads(read_bytes(cli / name)) for name in ("tune.json", "gain_table.json"))
    assert same_run(json.loads(read_bytes(py / "tune.json"))) == same_run(cli_tune)
    assert same_run(json.loads(read_bytes(py / "gain_table.json"))) == same_run(cli_gains)
    gains, tuned = result.pop("gain_table"), result.pop("tuned_config")
    assert same_run(dict(result)) == same_run(cli_tune)
    assert same_run(gains) == same_run(cli_gains)
    assert tuned == json.loads(read_bytes(cli / "tuned_config.json"))
    assert result["seed"] == 5 and result["evaluations"] == cli_tune["evaluations"]


SWEEP = {"seed": 3, "sweep": {"mode": "grid", "analysis": "both", "scenarios": ["normal"],
                              "axes": [{"path": "plant.hydraulics.delay_s", "values": [0.005, 0.0065, 0.008]},
                                       {"path": "plant.synchronizer.cone_friction", "values": [0.08, 0.1]}]}}


def test_sweep_gives_the_cli_results(folder, tmp_path):
    cli, py = folder("cli"), folder("py")
    config = tmp_path / "sweep.json"
    config.write_text(json.dumps(SWEEP))
    run_cli("sweep", "--config", config, "--jobs", 2, "--out", cli)
    result = dctsync.sweep(SWEEP, jobs=1, out=py)
    assert read_bytes(py / "results.csv") == read_bytes(cli / "results.csv")
    results = result.pop("results")
    summary = json.loads(read_bytes(cli / "summary.json"))
    assert without_timing(result) == without_timing(summary)
    header = read_bytes(cli / "results.csv").decode().splitlines()[0].split(",")
    assert list(results) == header
    grid = {(d, f) for d in (0.005, 0.0065, 0.008) for f in (0.08, 0.1)}
    assert set(zip(results["plant.hydraulics.delay_s"], results["plant.synchronizer.cone_friction"])) == grid
    assert set(results["status"]) == {"ok"}
    assert np.all(np.isfinite(results["positive.sync_time_s"]))
