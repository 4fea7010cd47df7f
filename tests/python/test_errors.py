"""Every error the module raises: its type, its built-in base and its fields, with the command
line's message."""

from __future__ import annotations

import json

import numpy as np
import pytest

import tremor
from conftest import DEFAULT_MODEL, SOURCE, run_cli


def test_a_malformed_model_file_is_an_input_error_with_the_commands_message(tmp_path):
    d = json.loads(DEFAULT_MODEL.read_text())
    d["stiffness_N_m_per_rad"][2][2] = "stiff"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    with pytest.raises(tremor.InputError) as e:
        tremor.load_model(bad)
    err = e.value
    assert isinstance(err, ValueError) and isinstance(err, tremor.TremorError)
    assert err.file == str(bad)
    assert err.pointer == "/stiffness_N_m_per_rad/2/2"
    assert err.expected == "a number" and "stiff" in err.found
    cli = run_cli("response", "--model", bad, check=False)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"tremor: error: {err}"


def test_unreadable_and_unparsable_files_name_the_file(tmp_path):
    with pytest.raises(tremor.InputError) as e:
        tremor.load_model(tmp_path / "missing.json")
    assert e.value.file.endswith("missing.json") and e.value.pointer == ""
    broken = tmp_path / "broken.json"
    broken.write_text("{ \"format\": ")
    with pytest.raises(tremor.InputError) as e:
        tremor.load_model(broken)
    assert e.value.file == str(broken) and "JSON" in e.value.expected


def test_a_problem_dict_is_checked_as_a_file_is_and_named_dict():
    problem = json.loads((SOURCE / "problems/evaluate_example.json").read_text())
    problem["model"] = str(SOURCE / "problems/models/corie2019_default.json")
    problem["interventions"][0]["dof"] = "WRIST"
    with pytest.raises(tremor.InputError) as e:
        tremor.evaluate(problem)
    assert e.value.file == "<dict>"
    assert e.value.pointer == "/interventions/0/dof"
    assert "DOF name" in e.value.expected and "WRIST" in e.value.found


def test_a_problem_without_what_its_study_needs_is_refused():
    problem = json.loads((SOURCE / "problems/evaluate_example.json").read_text())
    with pytest.raises(tremor.InputError) as e:
        tremor.optimise(problem, base_dir=SOURCE / "problems")
    assert (e.value.file, e.value.pointer) == ("<dict>", "/candidates")
    del problem["interventions"]
    with pytest.raises(tremor.InputError) as e:
        tremor.evaluate(problem, base_dir=SOURCE / "problems")
    assert (e.value.file, e.value.pointer) == ("<dict>", "/interventions")


@pytest.mark.parametrize("call, argument", [
    (lambda m: m.response([6.0], "kinetics"), "submodel"),
    (lambda m: m.response([-1.0]), "frequencies_hz"),
    (lambda m: m.response(np.zeros((2, 2))), "frequencies_hz"),
    (lambda m: m.response(np.linspace(0, 1, 100001)), "frequencies_hz"),
    (lambda m: m.response([6.0], loop="shut"), "loop"),
    (lambda m: m.response([6.0], loop="closed"), "loop"),
    (lambda m: m.response([6.0], spindle_scale=1.0), "spindle_scale, margin_fraction"),
    (lambda m: m.resonance(5000.0), "max_frequency_hz"),
    (lambda m: m.impulse(dt_s=0.0), "dt_s"),
    (lambda m: m.simulate(muscles=["FCX"]), "muscles"),
    (lambda m: m.simulate(np.zeros((10, 3))), "activity"),
    (lambda m: m.simulate(muscles=["FCU"], input="sine", frequency_hz=600.0), "frequency_hz"),
    (lambda m: m.simulate(muscles=["FCU"], width_s=1.0), "width_s"),
])
def test_arguments_out_of_range_are_argument_errors_naming_the_argument(default_model, call, argument):
    with pytest.raises(tremor.ArgumentError) as e:
        call(default_model)
    assert isinstance(e.value, ValueError)
    assert e.value.argument == argument
    assert str(e.value) == f"{argument}: expected {e.value.expected}, found {e.value.found}"


def test_closing_the_loop_at_or_above_the_margin_is_refused():
    model = tremor.load_model(SOURCE / "problems/models/lab_posture_1.json")
    with pytest.raises(tremor.ArgumentError) as e:
        model.response([6.0], loop="closed", margin_fraction=1.5)
    assert e.value.argument == "margin_fraction"
    margin = model.reflex_margin()["margin"]
    with pytest.raises(tremor.ArgumentError) as e:
        model.with_loop("closed", spindle_scale=2 * margin)
    assert e.value.argument == "spindle_scale" and "margin" in e.value.expected


def test_a_model_file_whose_closed_loop_is_unstable_is_a_design_error():
    model = tremor.load_model(SOURCE / "problems/models/lab_posture_1.json")
    d = model.to_dict()
    d["feedback"]["loop"] = "closed"
    d["feedback"]["spindle_scale"] = 2 * model.reflex_margin()["margin"]
    with pytest.raises(tremor.DesignError) as e:
        tremor.Model.from_dict(d, source="unstable")
    assert isinstance(e.value, ValueError) and "unstable" in str(e.value)


def test_an_existing_folder_is_an_output_error_and_is_left_alone(tmp_path):
    keep = tmp_path / "mine"
    keep.mkdir()
    (keep / "notes.txt").write_text("mine")
    with pytest.raises(tremor.OutputError) as e:
        tremor.evaluate(SOURCE / "problems/evaluate_example.json", out=keep)
    assert isinstance(e.value, OSError)
    assert (keep / "notes.txt").read_text() == "mine" and sorted(p.name for p in keep.iterdir()) == ["notes.txt"]
    with pytest.raises(tremor.OutputError):
        tremor.evaluate(SOURCE / "problems/evaluate_example.json", out=keep, force=True)  # not a results folder
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine"]


def test_base_dir_beside_a_problem_file_is_refused():
    with pytest.raises(tremor.ArgumentError) as e:
        tremor.evaluate(SOURCE / "problems/evaluate_example.json", base_dir=".")
    assert e.value.argument == "base_dir"
