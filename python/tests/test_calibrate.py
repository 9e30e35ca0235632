"""calibrate from Python: the CLI's files for the same input, the hidden plant found again from a
simulated log, and a callback that raises stops it with nothing written."""

import json

import pytest

import dctsync
from conftest import read_bytes, run_cli, without_timing

# The hidden plant: the delay and fork friction the fit must find again from the plant's own trace.
TRUTH = {"plant": {"hydraulics": {"delay_s": 0.008}, "fork": {"viscous_friction_N_s_per_m": 250}},
         "simulation": {"trace_interval_s": 0.001},
         "scenario": {"duration_s": 0.3, "gear_requests": [],
                      "pressure_profile": {"t_s": [0, 0.02, 0.04, 0.15, 0.17, 0.3],
                                           "p1_req_Pa": [0, 2.6e5, 0, 0, 0, 0], "p2_req_Pa": [0, 0, 0, 3.0e5, 0, 0]}}}


def calibrate_config(log):
    return {"calibrate": {
        "experiments": [{"file": str(log), "kind": "open_loop", "fit": ["p1_Pa", "measured_position_m"],
                         "noise": {"p1_Pa": 2000, "measured_position_m": 1e-6},
                         "resolution": {"measured_position_m": 1e-5}}],
        "parameters": [{"path": "plant.hydraulics.delay_s", "min": 0.003, "max": 0.012},
                       {"path": "plant.fork.viscous_friction_N_s_per_m", "min": 100, "max": 400, "log": True}],
        "solver": {"multi_start": 1, "max_evaluations": 400}}}


@pytest.fixture
def log(tmp_path):
    """A measured log: the hidden plant's open-loop trace.csv."""
    dctsync.simulate(TRUTH, open_loop=True, out=tmp_path / "truth")
    return tmp_path / "truth" / "trace.csv"


def test_calibrate_gives_the_cli_files_and_finds_the_hidden_plant(folder, tmp_path, log):
    cli, py = folder("cli"), folder("py")
    config = tmp_path / "calibrate.json"
    config.write_text(json.dumps(calibrate_config(log)))
    run_cli("calibrate", "--config", config, "--seed", 4, "--out", cli)
    result = dctsync.calibrate(config, seed=4, out=py)
    assert read_bytes(py / "calibrated_config.json") == read_bytes(cli / "calibrated_config.json")
    cli_document = json.loads(read_bytes(cli / "calibrate.json"))
    assert without_timing(json.loads(read_bytes(py / "calibrate.json"))) == without_timing(cli_document)
    calibrated = result.pop("calibrated_config")
    assert without_timing(result) == without_timing(cli_document)
    assert calibrated == json.loads(read_bytes(cli / "calibrated_config.json"))
    assert result.exit_status == 0 and result["seed"] == 4
    estimates = result["estimates"]
    assert estimates["plant.hydraulics.delay_s"]["value"] == pytest.approx(0.008, abs=2e-4)
    assert estimates["plant.fork.viscous_friction_N_s_per_m"]["value"] == pytest.approx(250.0, abs=10.0)


class Stop(Exception):
    pass


def test_a_raising_callback_stops_the_calibration_with_nothing_written(tmp_path, log):
    calls = []

    def progress(info):
        calls.append(info)
        if len(calls) == 3:
            raise Stop("enough")

    with pytest.raises(Stop):
        dctsync.calibrate(calibrate_config(log), progress=progress, out=tmp_path / "out")
    assert len(calls) == 3
    assert [c["evaluations"] for c in calls] == sorted(c["evaluations"] for c in calls)
    assert all(c["max_evaluations"] == 400 for c in calls)
    assert not (tmp_path / "out").exists()


def test_a_bad_calibrate_field_is_an_input_error_naming_it(log):
    config = calibrate_config(log)
    config["calibrate"]["parameters"][0]["min"] = 0.05  # above its max
    with pytest.raises(dctsync.InputError) as error:
        dctsync.calibrate(config)
    assert "calibrate.parameters" in str(error.value)
