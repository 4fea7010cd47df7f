"""tremor.evaluate, sweep and optimise: the command's JSON documents, from a path or a dict, with
progress and a clean stop on Ctrl-C."""

from __future__ import annotations

import json
import os
import signal
import threading

import pytest

import tremor
from conftest import SOURCE, run_cli

PROBLEMS = SOURCE / "problems"


def cli_document(command, problem, tmp_path, name):
    out = tmp_path / f"cli-{problem.stem}"
    run_cli(command, problem, "--out", out, "--no-plots", "--quiet")
    return json.loads((out / name).read_text())


@pytest.mark.parametrize("problem", ["robust_postures.json", "population_small.json", "patient_example.json"])
def test_optimise_equals_the_commands_ranking_json(problem, tmp_path):
    """The same study behind both: the parsed documents are equal, number for number. The problems:
    postures, a virtual population, and a patient's input fitted to a measurement."""
    path = PROBLEMS / problem
    if problem == "patient_example.json":
        # The whole default question for one patient: 128 placements (its committed ranking.json
        # is the command's, written by the optimised build).
        committed = json.loads((SOURCE / "results/patient_example/ranking.json").read_text())
        got = tremor.optimise(path)
        assert [p["label"] for p in got["placements"][:10]] == [p["label"] for p in committed["placements"][:10]]
        for a, b in zip(got["placements"], committed["placements"]):
            assert a["label"] == b["label"]
            assert a["reduction_percent"] == pytest.approx(b["reduction_percent"], abs=1e-6)
        return
    got = tremor.optimise(path)
    assert got == cli_document("optimise", path, tmp_path, "ranking.json")


def test_the_default_question_equals_the_committed_ranking():
    """problems/default.json through the module against results/default/ranking.json (the command's,
    written by the optimised build): the same placements in the same order, the same amounts."""
    committed = json.loads((SOURCE / "results/default/ranking.json").read_text())
    got = tremor.optimise(PROBLEMS / "default.json")
    assert got["best"] == committed["best"] == "orthosis@WRUD"
    assert got.best["label"] == "orthosis@WRUD"
    assert [p["label"] for p in got["placements"]] == [p["label"] for p in committed["placements"]]
    for a, b in zip(got["placements"], committed["placements"]):
        assert a["rank"] == b["rank"]
        assert a["reduction_percent"] == pytest.approx(b["reduction_percent"], abs=1e-6)
    table = got.to_dataframe()
    assert list(table["label"][:3]) == [p["label"] for p in committed["placements"][:3]]
    assert table["reduction_percent"].iloc[0] == pytest.approx(committed["placements"][0]["reduction_percent"], abs=1e-6)


def test_evaluate_and_sweep_equal_the_commands_json(tmp_path):
    path = PROBLEMS / "evaluate_example.json"
    assert tremor.evaluate(path) == cli_document("evaluate", path, tmp_path, "evaluation.json")
    path = PROBLEMS / "principles56.json"
    got = tremor.sweep(path)
    assert got == cli_document("sweep", path, tmp_path, "sweep.json")
    table = got.to_dataframe()
    assert len(table) == sum(len(w) for w in got["where"]) * len(got["scales"])


def test_a_dict_is_the_same_problem_as_its_file():
    text = json.loads((PROBLEMS / "evaluate_example.json").read_text())
    from_dict = tremor.evaluate(text, base_dir=PROBLEMS)
    from_file = tremor.evaluate(PROBLEMS / "evaluate_example.json")
    assert from_dict["designs"] == from_file["designs"] and from_dict["baseline"] == from_file["baseline"]
    assert from_dict["problem"]["file"] == "<dict>"
    frame = from_dict.to_dataframe()
    assert list(frame["label"]) == [d["label"] for d in from_file["designs"]]


def test_a_dict_naming_a_measurement_resolves_it_in_base_dir_and_the_report_says_so(tmp_path):
    """problems/patient_example.json (its input fitted to a measured tremor) as a dict, with the
    best device of its ranking as an intervention: the measurement is found relative to base_dir,
    and the evaluation report says the input is the fitted one."""
    problem = json.loads((PROBLEMS / "patient_example.json").read_text())
    problem["interventions"] = [{"kind": "joint_impedance", "dof": "WFE", "damping": 0.02}]
    got = tremor.evaluate(problem, base_dir=PROBLEMS, out=tmp_path / "patient")
    assert got["designs"][0]["reduction_percent"] > 0
    report = (tmp_path / "patient" / "report.md").read_text()
    assert "The input is fitted to the patient's measured tremor (`" in report
    assert "measurements/patient_example.json" in report


def test_results_folder_written_as_the_command_writes_it(tmp_path):
    out = tmp_path / "results" / "example"
    got = tremor.evaluate(PROBLEMS / "evaluate_example.json", out=out)
    assert json.loads((out / "evaluation.json").read_text()) == got
    assert (out / "report.md").exists() and (out / "tremor.csv").exists()
    with pytest.raises(tremor.OutputError):
        tremor.evaluate(PROBLEMS / "evaluate_example.json", out=out)
    tremor.evaluate(PROBLEMS / "evaluate_example.json", out=out, force=True)
    assert sorted(p.name for p in out.parent.iterdir()) == ["example"]


def test_progress_reaches_the_callback_from_the_calling_thread():
    calls = []
    caller = threading.get_ident()

    def progress(done, total):
        calls.append((done, total, threading.get_ident()))

    tremor.optimise(PROBLEMS / "robust_postures.json", threads=2, progress=progress)
    assert calls, "no progress"
    assert all(t == caller for _, _, t in calls)
    assert calls[-1][:2] == (8, 8)
    assert [d for d, _, _ in calls] == sorted(d for d, _, _ in calls)


def test_an_exception_in_the_progress_callback_stops_the_search_and_is_raised(tmp_path):
    class Stop(Exception):
        pass

    def progress(done, total):
        raise Stop(f"{done} of {total}")

    out = tmp_path / "stopped"
    with pytest.raises(Stop):
        tremor.optimise(PROBLEMS / "default.json", progress=progress, out=out)
    assert not out.exists() and list(tmp_path.iterdir()) == []


def slow_default_problem():
    """The default question with 200 starts per placement instead of 3 (a search of seconds even
    in the optimised build)."""
    problem = json.loads((PROBLEMS / "default.json").read_text())
    problem["search"]["multistart"] = 200
    return problem


def test_ctrl_c_raises_keyboard_interrupt_and_writes_nothing(tmp_path):
    """SIGINT while the search runs (sent from another thread 50 ms after the first placement is
    done, while the caller waits in C++): KeyboardInterrupt once the placements in flight are done,
    and no results folder (nor its staging folder) left behind."""
    out = tmp_path / "interrupted"
    done = []
    timer = threading.Timer(0.05, lambda: os.kill(os.getpid(), signal.SIGINT))

    def progress(d, total):  # reports may be coalesced: the first one seen starts the timer
        if not done:
            timer.start()
        done.append(d)

    try:
        with pytest.raises(KeyboardInterrupt):
            tremor.optimise(slow_default_problem(), base_dir=PROBLEMS, threads=1, out=out, progress=progress)
    finally:
        timer.cancel()
    assert 1 <= done[-1] < 128, "the search ended before the interrupt"
    assert list(tmp_path.iterdir()) == []
    # The module is usable afterwards.
    assert tremor.evaluate(PROBLEMS / "evaluate_example.json")["designs"]


def test_an_interrupt_raised_in_the_progress_callback_stops_the_search(tmp_path):
    out = tmp_path / "interrupted"
    seen = []

    def progress(done, total):  # reports may be coalesced: the first seen at 5 or more sends it
        seen.append(done)
        if done >= 5 and seen.count(done) == 1 and all(d < 5 for d in seen[:-1]):
            os.kill(os.getpid(), signal.SIGINT)  # the handler may raise here, in the callback

    with pytest.raises(KeyboardInterrupt):
        tremor.optimise(slow_default_problem(), base_dir=PROBLEMS, threads=2, out=out, progress=progress)
    assert 5 <= seen[-1] < 128, "the search ended before the interrupt"
    assert list(tmp_path.iterdir()) == []
