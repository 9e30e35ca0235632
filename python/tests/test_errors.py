"""Bad input raises dctsync.InputError naming the field, value, unit and rule, as the CLI reports it."""

import pytest

import dctsync
from conftest import run_cli


def test_a_rejected_value_names_field_value_unit_and_rule():
    with pytest.raises(dctsync.InputError) as caught:
        dctsync.simulate(set={"plant.fork.mass_kg": -0.4})
    e = caught.value
    assert isinstance(e, ValueError)
    assert (e.field, e.value, e.unit, e.rule) == ("plant.fork.mass_kg", "-0.4", "kg", "must be > 0")
    cli = run_cli("simulate", "--set", "plant.fork.mass_kg=-0.4", check=False)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"dctsync: error: {e}"


def test_an_unknown_key_in_a_dict_config_is_named_with_a_suggestion():
    with pytest.raises(dctsync.InputError) as caught:
        dctsync.design({"plant": {"fork": {"mass_kgg": 0.4}}})
    assert caught.value.field == "plant.fork.mass_kgg"
    assert "did you mean 'mass_kg'" in str(caught.value)
    assert str(caught.value).startswith("config: ")


def test_a_wrong_type_names_the_field_and_the_json_value():
    with pytest.raises(dctsync.InputError) as caught:
        dctsync.config.dump(set={"controller.sample_time_s": "fast"})
    assert caught.value.field == "controller.sample_time_s"
    assert caught.value.value == '"fast"'


def test_tune_options_are_checked_by_the_config_rules(tmp_path):
    with pytest.raises(dctsync.InputError) as caught:
        dctsync.tune(max_evals=0, out=tmp_path)
    assert caught.value.field == "tune.max_evaluations"
    assert list(tmp_path.iterdir()) == []


def test_an_unknown_scenario_is_an_input_error():
    with pytest.raises(dctsync.InputError, match="unknown scenario"):
        dctsync.simulate(scenario="nromal")


def test_a_config_that_is_neither_dict_nor_path_is_a_type_error():
    with pytest.raises(TypeError):
        dctsync.design(42)
