"""examples/quickstart.py runs as documented (Matplotlib's non-interactive backend), and the
module installs with its CMake component and imports from where it was installed."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import SOURCE


def test_quickstart_runs_and_answers_the_default_question(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    result = subprocess.run([sys.executable, str(SOURCE / "examples/quickstart.py"), "--out", str(tmp_path)],
                            capture_output=True, text=True, cwd=tmp_path, env=env)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "fcu_magnitude.png").stat().st_size > 10000
    out = result.stdout
    assert "best of 128 placements: orthosis@WRUD, distal tremor reduced by 16.5%" in out
    assert "evaluated: objective" in out and "(16.5% less), feasible: True" in out
    assert "toxin@FCU,ECR" in out and "FCU reduction 50%" in out
    # The peak it prints (on its 0.05 Hz grid) is the model's resonance of the pair (a 0.02 Hz search).
    import re

    import tremor
    printed = float(re.search(r"FCU -> WFE peaks at ([0-9.]+) Hz", out).group(1))
    model = tremor.load_model(SOURCE / "problems/models/corie2019_default.json")
    assert printed == pytest.approx(model.resonance()[model.dofs.index("WFE"), model.muscles.index("FCU")], abs=0.05)


@pytest.mark.skipif("TREMOR_BUILD_DIR" not in os.environ, reason="run by CTest, which names the build folder")
def test_the_python_component_installs_and_imports_from_there(tmp_path):
    build = os.environ["TREMOR_BUILD_DIR"]
    cmake = os.environ.get("TREMOR_CMAKE", "cmake")
    subprocess.run([cmake, "--install", build, "--component", "python"], check=True, capture_output=True,
                   env=dict(os.environ, DESTDIR=str(tmp_path)))
    packages = [p.parent for p in tmp_path.rglob("tremor/__init__.py")]
    assert len(packages) == 1
    installed = packages[0]
    assert {p.name for p in installed.iterdir()} >= {"__init__.py", "errors.py", "_core.pyi", "py.typed"}
    assert any(p.name.startswith("_core.") and p.suffix == ".so" for p in installed.iterdir())
    env = dict(os.environ, PYTHONPATH=str(installed.parent))
    code = ("import tremor, numpy; m = tremor.load_model(%r); g = m.response([6.0]); "
            "assert tremor.__file__.startswith(%r), tremor.__file__; print(g.shape)") % (
        str(SOURCE / "problems/models/corie2019_default.json"), str(installed))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "(1, 7, 15)"
