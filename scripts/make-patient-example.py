#!/usr/bin/env python3
"""Makes the example patient measurements of `tremor fit-input` from a synthetic patient of the
published model: problems/measurements/patient_example.json (amplitudes and phases per DOF at
6 Hz) and patient_series.csv (20 s of joint angles at 100 Hz, the same tremor on a slow voluntary
drift, with measurement noise), named by patient_series.json.

Usage: scripts/make-patient-example.py [TREMOR_EXECUTABLE]   (default build/tremor)

The patient: a wrist-dominant tremor, the inputs below in %MVC (1 a.u. = 100 %MVC), all muscles
in phase (a common drive). G(jw) at the tremor frequency comes from `tremor response`; the tremor
at DOF r is sum_k G_rk a_k. The noise is deterministic (Python's Mersenne Twister, seeded), so
the files are reproduced exactly. Run once when the model changes; the files are committed.
"""
import cmath
import json
import math
import random
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MODEL = "problems/models/corie2019_default.json"
FREQUENCY_HZ = 6.0
INPUT_PCT_MVC = {"PT": 0.6, "FCR": 2.0, "FCU": 1.5, "ECR": 1.0, "ECU": 0.8, "BRD": 0.4}
OTHERS_PCT_MVC = 0.15
MEASURED = ["SFE", "EFE", "FPS", "WFE", "WRUD"]  # what a wrist-and-forearm motion capture sees


def main():
    tremor = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build" / "tremor")
    out = subprocess.run([tremor, "response", "--model", str(ROOT / MODEL), "--freq", str(FREQUENCY_HZ), "--format", "json"],
                         check=True, capture_output=True, text=True).stdout
    g = json.loads(out)
    dofs, muscles = g["dofs"], g["muscles"]
    a = [INPUT_PCT_MVC.get(m, OTHERS_PCT_MVC) / 100.0 for m in muscles]
    q = {d: sum(complex(g["real"][0][r][k], g["imag"][0][r][k]) * a[k] for k in range(len(muscles))) for r, d in enumerate(dofs)}
    rng = random.Random(20250101)
    reference = "WFE"
    measured = {}
    for d in MEASURED:
        amp = abs(q[d]) * 180 / math.pi * (1 + rng.uniform(-0.02, 0.02))
        phase = math.degrees(cmath.phase(q[d]) - cmath.phase(q[reference]))
        phase = (phase + 180) % 360 - 180 + rng.uniform(-2, 2)
        measured[d] = {"amplitude_deg": round(amp, 4), "phase_deg": round(phase, 1)}
    doc = {
        "format": "tremor-measurement/1",
        "name": "patient_example",
        "description": "A synthetic patient of the published default model (scripts/make-patient-example.py): a wrist-dominant "
                       "tremor at 6 Hz, inputs FCR 2, FCU 1.5, ECR 1, ECU 0.8, PT 0.6, BRD 0.4 and 0.15 %MVC in every other muscle, "
                       "in phase; measured at five DOF with 2% noise on the amplitudes and 2 degrees on the phases.",
        "phases": "sum",
        "tolerance_deg": round(0.02 * max(v["amplitude_deg"] for v in measured.values()), 4),
        "frequency_hz": FREQUENCY_HZ,
        "dofs": measured,
        "reference_dof": reference,
    }
    folder = ROOT / "problems" / "measurements"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "patient_example.json").write_text(json.dumps(doc, indent=2) + "\n")

    # The time series: the same tremor (a sinusoid per DOF) on a slow drift, with white noise.
    fs, seconds = 100.0, 20.0
    lines = ["# A synthetic patient's joint angles (degrees): scripts/make-patient-example.py", "time_s," + ",".join(MEASURED)]
    drift = {d: (rng.uniform(5, 20), rng.uniform(0.1, 0.3), rng.uniform(0, 2 * math.pi)) for d in MEASURED}
    for i in range(int(fs * seconds)):
        t = i / fs
        row = [f"{t:.2f}"]
        for d in MEASURED:
            mean, f_drift, p_drift = drift[d]
            value = mean + 3.0 * math.sin(2 * math.pi * f_drift * t + p_drift)
            value += math.degrees(abs(q[d])) * math.cos(2 * math.pi * FREQUENCY_HZ * t + cmath.phase(q[d]))
            value += rng.gauss(0, 0.01)
            row.append(f"{value:.5f}")
        lines.append(",".join(row))
    (folder / "patient_series.csv").write_text("\n".join(lines) + "\n")
    series = {
        "format": "tremor-measurement/1",
        "name": "patient_series",
        "description": "The synthetic patient of patient_example.json as 20 s of joint angles at 100 Hz (patient_series.csv): "
                       "the tremor on a slow voluntary drift of 3 degrees, with 0.01 degrees of white noise.",
        "phases": "sum",
        "time_series": "patient_series.csv",
    }
    (folder / "patient_series.json").write_text(json.dumps(series, indent=2) + "\n")
    print("wrote", folder / "patient_example.json", folder / "patient_series.csv", folder / "patient_series.json")


if __name__ == "__main__":
    main()
