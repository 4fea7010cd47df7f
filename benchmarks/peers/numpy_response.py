#!/usr/bin/python3
"""The benchmark's NumPy peer: G(jw) of a limb model over a frequency grid, batched.

Reads the same model file as the C++ benchmark and the grid it exported, computes
    G(jw) = (K - w^2 I + j w D)^-1 M diag(C_k / ((1 + j w t1_k)(1 + j w t2_k)))
for every frequency at once (one numpy.linalg.solve over the stack of 7x7 systems, each with 15
right-hand sides: one LAPACK zgesv per frequency), times it, and checks it against the C++ result.

Usage: numpy_response.py MODEL.json EXPORT_DIR [--repetitions N] [--json OUT.json]
Run with /usr/bin/python3 (Debian's python3-numpy), pinned to one core by the caller.
"""
import argparse
import json
import os
import statistics
import sys
import time

import numpy as np


def load_model(path):
    with open(path) as f:
        doc = json.load(f)
    t1 = doc.get("t1_s", 0.030)
    t2 = doc.get("t2_s", 0.040)
    muscles = doc["muscles"]
    return {
        "stiffness": np.array(doc["stiffness_N_m_per_rad"], dtype=float),
        "inertia": np.array(doc["inertia_kg_m2"], dtype=float),
        "damping": np.array(doc["damping_N_m_s_per_rad"], dtype=float),
        "moment_arm": np.array(doc["moment_arm_m"], dtype=float),
        "peak_force": np.array([mu["peak_force_N"] for mu in muscles], dtype=float),
        "t1": np.array([mu.get("t1_s", t1) for mu in muscles], dtype=float),
        "t2": np.array([mu.get("t2_s", t2) for mu in muscles], dtype=float),
    }


def response(model, frequencies_hz):
    """G over the grid, shape (frequencies, dofs, muscles)."""
    w = 2.0 * np.pi * frequencies_hz
    w_col = w[:, None, None]
    z = np.empty((w.size,) + model["stiffness"].shape, dtype=complex)
    z.real = model["stiffness"] - (w_col * w_col) * model["inertia"]
    z.imag = w_col * model["damping"]
    jw = 1j * w[:, None]
    gains = model["peak_force"] / ((1.0 + jw * model["t1"]) * (1.0 + jw * model["t2"]))
    # Scaling the real M by the gains before the solve is cheaper than scaling G after it.
    rhs = model["moment_arm"][None, :, :] * gains[:, None, :]
    return np.linalg.solve(z, rhs)


def max_relative_difference(got, reference):
    """Largest |got - ref| / max(|ref|, 1e-12 max|ref| at that frequency), as the C++ side."""
    magnitude = np.abs(reference)
    floor = 1e-12 * magnitude.reshape(magnitude.shape[0], -1).max(axis=1)[:, None, None]
    return float((np.abs(got - reference) / np.maximum(magnitude, floor)).max())


def linear_algebra_libraries():
    """The BLAS/LAPACK shared objects this process has mapped (what numpy really calls)."""
    found = set()
    try:
        with open("/proc/self/maps") as maps:
            for line in maps:
                path = line.split()[-1]
                name = os.path.basename(path)
                if path.startswith("/") and ("blas" in name or "lapack" in name):
                    found.add(os.path.realpath(path))
    except OSError:
        pass
    return sorted(found)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model")
    parser.add_argument("export_dir")
    parser.add_argument("--repetitions", type=int, default=30)
    parser.add_argument("--json", dest="json_out")
    args = parser.parse_args()

    model = load_model(args.model)
    frequencies = np.fromfile(os.path.join(args.export_dir, "frequencies_hz.f64"), dtype="<f8")
    n, m = model["moment_arm"].shape
    raw = np.fromfile(os.path.join(args.export_dir, "response_full.f64"), dtype="<f8")
    reference = raw.reshape(frequencies.size, n, m, 2)
    reference = reference[..., 0] + 1j * reference[..., 1]

    g = response(model, frequencies)  # also warms up caches and numpy's dispatch
    difference = max_relative_difference(g, reference)

    per_point = []
    for _ in range(args.repetitions):
        start = time.perf_counter()
        response(model, frequencies)
        per_point.append((time.perf_counter() - start) / frequencies.size)

    result = {
        "peer": "numpy",
        "numpy_version": np.__version__,
        "python": sys.version.split()[0],
        "linear_algebra_libraries": linear_algebra_libraries(),
        "frequency_points": int(frequencies.size),
        "repetitions": args.repetitions,
        "seconds_per_point_min": min(per_point),
        "seconds_per_point_median": statistics.median(per_point),
        "max_relative_difference_vs_cpp": difference,
    }
    text = json.dumps(result, indent=2)
    if args.json_out:
        with open(args.json_out, "w") as f:
            f.write(text + "\n")
    print(text)
    return 0 if difference < 1e-9 else 1


if __name__ == "__main__":
    sys.exit(main())
