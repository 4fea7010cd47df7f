"""tremor: where in the arm to intervene against tremor, and how much.

The linear 15-muscle, 7-DOF model of tremor propagation of Corie & Charles (2019), its analyses
and the design of interventions, over the same C++ library as the `tremor` command:

    import tremor
    model = tremor.load_model("problems/models/corie2019_default.json")
    G = model.response(numpy.linspace(0, 12, 241))    # complex, (frequency, DOF, muscle)
    ranking = tremor.optimise("problems/default.json")  # the command's ranking.json, as a dict
    ranking.to_dataframe()                               # with pandas installed

Models and problems are read and validated as the command reads them; a bad one raises
tremor.InputError (a ValueError) with file, pointer, expected and found. Results are the command's
JSON documents as plain Python values (units in their keys: *_rad, *_hz, *_mm, *_kg, *_N). Long
calls release the GIL, report progress to an optional callback and stop cleanly on Ctrl-C.
"""

from __future__ import annotations

import os
from typing import Any, Callable, Mapping, Optional, Union

from . import errors
from ._core import Model, __version__
from ._core import evaluate as _evaluate
from ._core import load_model as _load_model
from ._core import optimise as _optimise
from ._core import sweep as _sweep
from .errors import ArgumentError, DesignError, InputError, OutputError, TremorError

PathLike = Union[str, "os.PathLike[str]"]
Problem = Union[PathLike, Mapping[str, Any]]
Progress = Callable[[int, int], Any]

__all__ = [
    "Model", "load_model", "evaluate", "sweep", "optimise", "optimize", "Evaluation", "SweepResult", "Ranking",
    "TremorError", "InputError", "DesignError", "ArgumentError", "OutputError", "errors", "__version__",
]


def load_model(path: PathLike) -> Model:
    """Reads and validates a limb-model file (format tremor-limb-model/1, problems/models/*.json).

    A malformed or unphysical model raises tremor.InputError naming the file and the JSON pointer;
    a model whose closed reflex loop is unstable at its own spindle scale raises tremor.DesignError.
    """
    return _load_model(os.fspath(path))


def _problem_arguments(problem: Problem, base_dir: Optional[PathLike]) -> tuple:
    if isinstance(problem, Mapping):
        return dict(problem), os.fspath(base_dir) if base_dir is not None else os.getcwd()
    if base_dir is not None:
        expected = "no base_dir beside a problem file (its paths resolve in its folder)"
        raise ArgumentError(f"base_dir: expected {expected}, found one", "base_dir", expected, "one")
    return os.fspath(problem), ""


def _out(out: Optional[PathLike]) -> Optional[str]:
    return None if out is None else os.fspath(out)


def _pandas():
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - pandas is installed with the module's dependencies
        raise ImportError("to_dataframe() needs pandas (Debian: apt-get install python3-pandas)") from e
    return pandas


def _amount(variable: dict) -> str:
    """A design variable as a person reads it: a fraction (unit "1") in %, else value and unit."""
    if variable["unit"] == "1":
        return f"{100 * variable['value']:.3g}%"
    return f"{variable['value']:.4g} {variable['unit']}"


class Evaluation(dict):
    """The document of `tremor evaluate` (evaluation.json, format tremor-evaluation-result/1)."""

    def to_dataframe(self):
        """One row per design: label, objective_before, objective_after, reduction_percent,
        feasible, added_mass_kg, weakness_N (the objective in rad, or mm at the hand)."""
        keys = ["label", "objective_before", "objective_after", "reduction_percent", "feasible", "added_mass_kg", "weakness_N"]
        return _pandas().DataFrame([{k: d.get(k) for k in keys} for d in self["designs"]], columns=keys)


class SweepResult(dict):
    """The document of `tremor sweep` (sweep.json, format tremor-sweep-result/1)."""

    def to_dataframe(self):
        """One row per addition: kind, where, scale, amount (in unit) and objective_ratio (with /
        without; below 1 the addition suppresses tremor)."""
        rows = []
        for k, kind in enumerate(self["kinds"]):
            for w, where in enumerate(self["where"][k]):
                for s, scale in enumerate(self["scales"]):
                    rows.append({"kind": kind, "where": where, "scale": scale, "amount": self["amounts"][k][w][s],
                                 "unit": self["units"][k], "objective_ratio": self["objective_ratio"][k][w][s]})
        return _pandas().DataFrame(rows, columns=["kind", "where", "scale", "amount", "unit", "objective_ratio"])


class Ranking(dict):
    """The document of `tremor optimise` (ranking.json, format tremor-ranking/1): the placements
    ranked best first, then those outside the constraints or failed (rank None)."""

    @property
    def best(self) -> Optional[dict]:
        """The best placement's entry, or None when no placement reduces tremor within the constraints."""
        ranked = [p for p in self["placements"] if p.get("rank") == 1]
        return ranked[0] if ranked else None

    def to_dataframe(self):
        """One row per placement: rank, label, amounts (each variable's value and unit),
        reduction_percent, objective, feasible, tightest_constraint, constraint_margin,
        added_mass_kg, weakness_N, status."""
        keys = ["rank", "label", "amounts", "reduction_percent", "objective", "feasible", "tightest_constraint",
                "constraint_margin", "added_mass_kg", "weakness_N", "status"]
        rows = []
        for p in self["placements"]:
            amounts = "; ".join(f"{iv['where']} {v['name']} {_amount(v)}" for iv in p["interventions"] for v in iv["variables"])
            row = {k: p.get(k) for k in keys}
            row["amounts"] = amounts
            rows.append(row)
        return _pandas().DataFrame(rows, columns=keys)


def evaluate(problem: Problem, *, out: Optional[PathLike] = None, force: bool = False, plots: bool = False,
             gnuplot: str = "gnuplot", base_dir: Optional[PathLike] = None, progress: Optional[Progress] = None) -> Evaluation:
    """Evaluates a problem's interventions against the unmodified model, as `tremor evaluate`.

    problem: a path to a problem file (format tremor-intervention-problem/1) or a dict in that
    format; a dict's relative paths (its model) resolve in base_dir (default: the working folder).
    out: also write the command's results folder there (report.md, CSVs; figures with plots=True);
    an existing folder is replaced only with force=True. progress(done, total) is called as it runs.
    Returns evaluation.json as a dict (Evaluation, with to_dataframe()).
    """
    p, directory = _problem_arguments(problem, base_dir)
    return Evaluation(_evaluate(p, directory, _out(out), force, plots, gnuplot, progress))


def sweep(problem: Problem, *, out: Optional[PathLike] = None, force: bool = False, plots: bool = False,
          gnuplot: str = "gnuplot", base_dir: Optional[PathLike] = None, progress: Optional[Progress] = None) -> SweepResult:
    """Adds inertia, damping, stiffness at each DOF and a hand mass, as `tremor sweep`
    (principles 5 and 6). Arguments as evaluate(); returns sweep.json as a dict (SweepResult)."""
    p, directory = _problem_arguments(problem, base_dir)
    return SweepResult(_sweep(p, directory, _out(out), force, plots, gnuplot, progress))


def optimise(problem: Problem, *, threads: Optional[int] = None, progress: Optional[Progress] = None,
             library: Optional[str] = None, algorithm: Optional[str] = None, out: Optional[PathLike] = None,
             force: bool = False, plots: bool = False, gnuplot: str = "gnuplot",
             base_dir: Optional[PathLike] = None) -> Ranking:
    """Searches where to intervene and how much, as `tremor optimise`: every placement of the
    problem's candidates, its amounts optimised (NLopt or Ipopt), ranked.

    threads: placements optimised at once (default: the problem's); the result does not depend on
    it. progress(done, total): called with the placements done, from the calling thread.
    library ("nlopt" or "ipopt") and algorithm (an NLopt name) override the problem's. out, force,
    plots, base_dir: as evaluate(). The GIL is released while it runs; Ctrl-C stops it after the
    placements in flight and raises KeyboardInterrupt, writing nothing.
    Returns ranking.json as a dict (Ranking, with best and to_dataframe()).
    """
    p, directory = _problem_arguments(problem, base_dir)
    return Ranking(_optimise(p, directory, threads, library, algorithm, _out(out), force, plots, gnuplot, progress))


optimize = optimise
