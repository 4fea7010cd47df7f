"""Shared set-up of the Python module's tests, run by CTest (tests/CMakeLists.txt) with
TREMOR_CLI (the command built beside the module), TREMOR_SOURCE_DIR and PYTHONPATH set."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("TREMOR_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("TREMOR_CLI", "tremor")
DEFAULT_MODEL = SOURCE / "problems/models/corie2019_default.json"
SHIPPED_MODELS = sorted((SOURCE / "problems/models").glob("*.json"))


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Runs the command built beside the module; its output as text."""
    result = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"tremor {' '.join(map(str, args))} exited {result.returncode}: {result.stderr}")
    return result


def cli_json(*args: str):
    return json.loads(run_cli(*args).stdout)


@pytest.fixture(scope="session")
def default_model():
    import tremor
    return tremor.load_model(DEFAULT_MODEL)
