"""tremor.Model: loading, the parameters as arrays, and the core computations against the command's
JSON and against an independent NumPy evaluation of G."""

from __future__ import annotations

import io
import json
import threading

import numpy as np
import pytest

import tremor
from conftest import DEFAULT_MODEL, SHIPPED_MODELS, SOURCE, cli_json, run_cli

BAND = np.arange(0.0, 12.0 + 1e-9, 0.5)


def cli_response(model_path, *extra):
    d = cli_json("response", "--model", model_path, "--band", "0:12:0.5", *extra)
    return np.array(d["real"]) + 1j * np.array(d["imag"]), d


@pytest.mark.parametrize("path", SHIPPED_MODELS, ids=lambda p: p.stem)
def test_response_equals_the_commands_json_on_every_shipped_model(path):
    model = tremor.load_model(path)
    expected, d = cli_response(path)
    got = model.response(BAND)
    assert got.shape == (len(BAND), len(model.dofs), len(model.muscles)) == expected.shape
    assert model.output_names() == d["dofs"] and model.input_names() == d["muscles"]
    scale = np.abs(expected).max()
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * scale)


@pytest.mark.parametrize("submodel", ["excitation", "geometry", "impedance", "force", "loop", "sensitivity"])
def test_every_submodel_equals_the_commands_json(submodel):
    path = SOURCE / "problems/models/corie2019_default_reflex.json"
    expected, d = cli_response(path, "--submodel", submodel)
    got = tremor.load_model(path).response(BAND, submodel)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())


def test_closed_loop_response_equals_the_commands_json():
    path = SOURCE / "problems/models/lab_posture_1.json"
    expected, _ = cli_response(path, "--loop", "closed", "--margin-fraction", "0.5")
    model = tremor.load_model(path)
    got = model.response(BAND, loop="closed", margin_fraction=0.5)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())
    # The same loop closed once, then used as the model's own.
    closed = model.with_loop("closed", margin_fraction=0.5)
    assert closed.closed_loop and not model.closed_loop
    np.testing.assert_array_equal(closed.response(BAND), got)
    # The open loop differs (the reflexes change G).
    assert np.abs(model.response(BAND) - got).max() > 1e-3 * np.abs(got).max()


def test_G_equals_a_numpy_evaluation_of_the_published_chain(default_model):
    """G(jw) = (K - w^2 I + j w D)^-1 M diag(C_k / ((1 + j w t1_k)(1 + j w t2_k))), from the model's arrays."""
    m = default_model
    t = m.activation_time_constants
    f = np.linspace(0.0, 12.0, 49)
    got = m.response(f)
    for k, hz in enumerate(f):
        w = 2 * np.pi * hz
        z = m.stiffness - w ** 2 * m.inertia + 1j * w * m.damping
        g1 = m.peak_forces / ((1 + 1j * w * t[:, 0]) * (1 + 1j * w * t[:, 1]))
        reference = np.linalg.solve(z, m.moment_arms * g1[np.newaxis, :])
        np.testing.assert_allclose(got[k], reference, rtol=1e-12, atol=1e-12 * np.abs(reference).max())


def test_model_arrays_are_named_read_only_views(default_model):
    m = default_model
    assert m.dofs == ["SFE", "SAA", "SIER", "EFE", "FPS", "WFE", "WRUD"]
    assert len(m.muscles) == 15 and m.muscles[12] == "FCU"
    for name in ("inertia", "damping", "stiffness", "moment_arms", "peak_forces", "activation_time_constants", "hand_jacobian"):
        a = getattr(m, name)
        assert not a.flags.writeable, name
        with pytest.raises(ValueError):
            a[0] = 1.0
    assert m.inertia.shape == (7, 7) and m.moment_arms.shape == (7, 15) and m.hand_jacobian.shape == (6, 7)
    np.testing.assert_array_equal(m.inertia, m.inertia.T)
    # A view outlives the name it was reached by.
    inertia = tremor.load_model(DEFAULT_MODEL).inertia
    assert inertia[0, 0] == m.inertia[0, 0]


def test_from_dict_round_trips_and_validates_as_a_file(default_model):
    d = default_model.to_dict()
    again = tremor.Model.from_dict(d)
    np.testing.assert_array_equal(again.response(BAND), default_model.response(BAND))
    d["inertia_kg_m2"][0][1] += 1.0  # asymmetric
    with pytest.raises(tremor.InputError) as e:
        tremor.Model.from_dict(d, source="my arm")
    assert e.value.file == "my arm" and e.value.pointer.startswith("/inertia_kg_m2")
    assert "symmetric" in e.value.expected


def test_modes_and_resonance_equal_the_commands_json(default_model):
    d = cli_json("modes", "--model", DEFAULT_MODEL, "--format", "json")
    modes = default_model.modes()
    np.testing.assert_allclose(modes["natural_frequencies_hz"], d["natural_frequencies_hz"], rtol=1e-12)
    np.testing.assert_allclose(modes["damping_ratios"], d["damping_ratios"], rtol=1e-12)
    poles = np.array([p["re"] + 1j * p["im"] for p in d["poles"]])
    np.testing.assert_allclose(modes["poles"], poles, rtol=1e-12)
    np.testing.assert_allclose(default_model.resonance(), np.array(d["resonance_hz"], dtype=float), rtol=1e-12, atol=1e-12)


def test_reflex_margin_equals_the_commands(default_model):
    path = SOURCE / "problems/models/lab_posture_1.json"
    d = cli_json("modes", "--model", path, "--loop", "closed", "--margin-fraction", "0.5", "--format", "json")["reflex_loop"]
    margin = tremor.load_model(path).reflex_margin()
    assert margin["margin"] == pytest.approx(d["margin"], rel=1e-12)
    assert margin["frequency_hz"] == pytest.approx(d["margin_frequency_hz"], rel=1e-12)
    assert margin["confirmed"] is d["margin_confirmed"] is True
    closed = tremor.load_model(path).with_loop("closed", margin_fraction=0.5)
    assert closed.to_dict()["feedback"]["spindle_scale"] == pytest.approx(d["spindle_scale"], rel=1e-12)
    # The file's posture, as read.
    file_posture = json.loads(DEFAULT_MODEL.read_text())["posture_rad"]
    np.testing.assert_array_equal(default_model.posture, file_posture)


def test_impulse_and_simulate_equal_the_commands_outputs(default_model):
    d = cli_json("impulse", "--model", DEFAULT_MODEL, "--format", "json", "--duration", "2")
    imp = default_model.impulse(duration_s=2.0)
    settled = np.array(d["settling_time_s"], dtype=float)  # null (not settled within the record) as NaN
    np.testing.assert_array_equal(np.isfinite(imp["settling_time_s"]), np.isfinite(settled))
    np.testing.assert_allclose(imp["settling_time_s"][np.isfinite(settled)], settled[np.isfinite(settled)], rtol=1e-12)
    assert imp["responses"].shape == (len(imp["time_s"]), 7, 15)
    csv = run_cli("impulse", "--model", DEFAULT_MODEL, "--format", "csv", "--duration", "2").stdout
    header = csv.splitlines()[0].split(",")
    table = np.loadtxt(io.StringIO(csv), delimiter=",", skiprows=1)
    # The CSVs carry 10 significant digits (the JSON every digit).
    np.testing.assert_allclose(imp["responses"][:, 6, 12], table[:, header.index("FCU->WRUD")], rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(imp["time_s"], table[:, 0], rtol=1e-9)

    out = run_cli("simulate", "--model", DEFAULT_MODEL, "--muscle", "FCU", "--duration", "1").stdout
    table = np.genfromtxt(io.StringIO(out), delimiter=",", names=True)
    sim = default_model.simulate(muscles=["FCU"], duration_s=1.0)
    np.testing.assert_allclose(sim["time_s"], table["time_s"], rtol=1e-9)
    np.testing.assert_allclose(sim["channels"]["displacement_WFE_rad"], table["displacement_WFE_rad"], rtol=1e-9, atol=1e-14)
    np.testing.assert_array_equal(sim["channels"]["force_FCU_N"], sim["force_n"][:, 12])
    # The same activity given as an array.
    again = default_model.simulate(sim["activity"], dt_s=1e-3)
    np.testing.assert_array_equal(again["displacement_rad"], sim["displacement_rad"])


def test_two_threads_computing_responses_concurrently_agree_with_one(default_model):
    f = np.linspace(0.0, 12.0, 20001)
    reference = default_model.response(f)
    assert reference.shape[0] == len(f)
    results = [None, None]
    start = threading.Barrier(2)

    def work(i):
        start.wait()
        results[i] = default_model.response(f)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, reference)


def test_the_gil_is_released_while_a_response_is_computed(default_model):
    """Another thread runs Python in the middle of the call: with the GIL held it could run only
    before the call entered C++ or after it returned."""
    import time

    f = np.linspace(0.0, 12.0, 100000)  # the most a call takes
    stamps = []
    running = threading.Event()
    finished = threading.Event()

    def watcher():
        running.set()
        while not finished.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=watcher, daemon=True)
    t.start()
    running.wait()
    try:
        t0 = time.perf_counter()
        default_model.response(f)
        t1 = time.perf_counter()
    finally:
        finished.set()
        t.join()
    quarter = (t1 - t0) / 4
    assert any(t0 + quarter < s < t1 - quarter for s in stamps), (t1 - t0, len(stamps))
