"""The Python module's overhead: Model.response over 1,000 frequencies from Python, beside the C++
calls behind it, timed in the same process.

    scripts/install-python.sh && taskset -c 1 python3 benchmarks/python_response.py [--frequencies 1000]

Three timings of G(jw) of the default model (7 DOF x 15 muscles) over 0.1-12 Hz, each the best
of --repeat rounds of --number calls, the rounds of the three interleaved (so that other load on
the machine, or a change of clock speed, inflates none of them more than the others):
  python  tremor.Model.response(f): the array conversion, the argument checks, the new NumPy
          array and the batch kernel writing into it;
  batch   the same kernel into one preallocated C++ buffer, timed in C++ (no Python between the
          calls): what the Python call costs without Python;
  sweep   tremor::sweep(model, f), a C++ caller's usual call (a matrix per frequency).
The overhead is python / batch - 1; the target is under 10%.
"""

from __future__ import annotations

import argparse
import timeit
from pathlib import Path

import numpy as np

import tremor
from tremor import _core

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description="Model.response from Python beside the C++ call")
    parser.add_argument("--frequencies", type=int, default=1000)
    parser.add_argument("--number", type=int, default=200, help="calls per round")
    parser.add_argument("--repeat", type=int, default=15, help="rounds (the best is kept)")
    parser.add_argument("--model", type=Path, default=ROOT / "problems/models/corie2019_default.json")
    args = parser.parse_args()

    model = tremor.load_model(args.model)
    f = np.linspace(0.1, 12.0, args.frequencies)
    listed = list(f)
    # The rounds of the three routes alternate, so that a change of clock speed or load during the
    # run reaches all three alike.
    python = batch = sweep = float("inf")
    for _ in range(args.repeat):
        python = min(python, timeit.timeit(lambda: model.response(f), number=args.number) / args.number)
        batch = min(batch, _core._time_response_cpp(model, listed, args.number, "batch"))
        sweep = min(sweep, _core._time_response_cpp(model, listed, args.number, "sweep"))
    print(f"G(jw) of {model.name} ({len(model.dofs)} x {len(model.muscles)}) at {args.frequencies} frequencies, "
          f"best of {args.repeat} rounds of {args.number} calls")
    print(f"{'route':<8}{'us per call':>14}{'us per frequency':>20}")
    for name, seconds in (("python", python), ("batch", batch), ("sweep", sweep)):
        print(f"{name:<8}{1e6 * seconds:>14.1f}{1e6 * seconds / args.frequencies:>20.3f}")
    print(f"Python overhead over the same C++ route: {100 * (python / batch - 1):+.1f}% (target: under 10%)")
    print(f"Python against tremor::sweep: {100 * (python / sweep - 1):+.1f}%")


if __name__ == "__main__":
    main()
