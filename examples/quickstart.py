"""Quick start of the tremor Python module.

Loads the published default model, plots the magnitude of G for FCU (muscle activity to the
displacement of every DOF) across 0-12 Hz with Matplotlib, evaluates the best design of the
default problem, and prints the ranking as a table.

    scripts/install-python.sh                 # once: builds and installs the module
    python3 examples/quickstart.py [--out DIR] [--show]

Run from the project's root (the problem files name their models relative to problems/). Writes
DIR/fcu_magnitude.png (default: the working folder); --show opens the figure in a window.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import tremor

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("."), help="folder of the figure (default: the working folder)")
    parser.add_argument("--show", action="store_true", help="open the figure in a window")
    args = parser.parse_args()
    import matplotlib
    if not args.show:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # 1. The model, and G over the tremor band: complex, (frequency, DOF, muscle), rad per a.u.
    model = tremor.load_model(ROOT / "problems/models/corie2019_default.json")
    print(model)
    frequencies = np.linspace(0.0, 12.0, 241)
    G = model.response(frequencies)
    fcu = model.muscles.index("FCU")

    fig, ax = plt.subplots(figsize=(7, 4))
    for i, dof in enumerate(model.dofs):
        ax.semilogy(frequencies, np.abs(G[:, i, fcu]), label=dof)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("|G| from FCU activity (rad per a.u.)")
    ax.set_title(f"{model.name}: FCU to every DOF")
    ax.legend(ncol=4, fontsize="small")
    fig.tight_layout()
    args.out.mkdir(parents=True, exist_ok=True)
    figure = args.out / "fcu_magnitude.png"
    fig.savefig(figure, dpi=120)
    print(f"wrote {figure}")
    peak = int(np.argmax(np.abs(G[:, model.dofs.index("WFE"), fcu])))
    print(f"FCU -> WFE peaks at {frequencies[peak]:.2f} Hz")

    # 2. The default question: which single intervention reduces distal tremor most?
    ranking = tremor.optimise(ROOT / "problems/default.json")
    best = ranking.best
    print(f"\nbest of {ranking['placement_count']} placements: {best['label']}, "
          f"distal tremor reduced by {best['reduction_percent']:.1f}%")

    # 3. That design evaluated on its own: the default problem with its amounts as interventions.
    problem = tremor_problem_with(best)
    evaluation = tremor.evaluate(problem, base_dir=ROOT / "problems")
    design = evaluation["designs"][0]
    print(f"evaluated: objective {design['objective_before']:.4g} -> {design['objective_after']:.4g} rad "
          f"({design['reduction_percent']:.1f}% less), feasible: {design['feasible']}")

    # 4. The ranking as a table (pandas), best first.
    table = ranking.to_dataframe()
    print()
    print(table[["rank", "label", "amounts", "reduction_percent", "tightest_constraint"]].head(10).to_string(index=False))
    if args.show:
        plt.show()


def tremor_problem_with(placement: dict) -> dict:
    """The default problem with the placement's optimised amounts as fixed interventions."""
    import json

    problem = json.loads((ROOT / "problems/default.json").read_text())
    interventions = []
    for iv in placement["interventions"]:
        values = {v["name"]: v["value"] for v in iv["variables"]}
        if iv["kind"] == "joint_impedance":
            interventions.append({"kind": "joint_impedance", "dof": iv["where"], **values})
        elif iv["kind"] == "point_mass":
            interventions.append({"kind": "point_mass", "mass_kg": values["mass"], "radius_of_gyration_m": 0.03})
        elif iv["kind"] == "muscle_gain":
            interventions.append({"kind": "muscle_gain", "muscle": iv["where"], "reduction": values["reduction"]})
        else:
            raise ValueError(f"an intervention kind this example does not map: {iv['kind']}")
    problem["interventions"] = interventions
    return problem


if __name__ == "__main__":
    main()
