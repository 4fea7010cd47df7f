#!/usr/bin/env python3
"""Converts the reference parameter file (limb-parameters.json, the digest of the published and
lab parameter sets) into the project's limb-model files under problems/models/.

Usage: scripts/convert_reference_models.py PATH/TO/limb-parameters.json [OUT_DIR]

The lab's four postures also get the reflex loop of its closed-loop model, from
feedback-parameters.json beside limb-parameters.json (its muscle order must be the models'); the
loop is left open and its scales at zero: a problem closes it and sets them.

Run once when the reference data change; the converted files are committed, each with its
provenance, so the tool itself never needs the reference file. corie2019_default.json then needs
its derived hand Jacobian again: run the `tremor derive-jacobian` command quoted in that file's
hand_jacobian_provenance.
"""
import json
import sys
from pathlib import Path


def model(name, provenance, ref, q, I, D, K, M, jac=None, jac_prov=None):
    out = {
        "format": "tremor-limb-model/1",
        "name": name,
        "provenance": provenance,
        "dofs": [d["name"] for d in ref["dofs"]],
        "t1_s": ref["excitation_contraction"]["t1_s"],
        "t2_s": ref["excitation_contraction"]["t2_s"],
        "muscles": [{"name": m["name"], "peak_force_N": m["peak_force_N"]} for m in ref["muscles"]],
        "moment_arm_m": M,
        "inertia_kg_m2": I,
        "damping_N_m_s_per_rad": D,
        "stiffness_N_m_per_rad": K,
    }
    if q is not None:
        out["posture_rad"] = q
    if jac is not None:
        out["hand_jacobian"] = jac
        out["hand_jacobian_provenance"] = jac_prov
    return out


def feedback_block(ref, path):
    fb = json.loads(path.read_text())
    if fb["muscles"] != [m["name"] for m in ref["muscles"]]:
        sys.exit(f"{path}: muscle order differs from the limb parameters'")
    return {
        "provenance": fb["about"] + " Tendon-organ gain: " + fb["gto_gain_source"] + ".",
        "spindle_gains": fb["spindle_gains"],
        "derivative_to_proportional": fb["derivative_to_proportional"],
        "efferent_ms": fb["efferent_ms"],
        "afferent_ms": fb["afferent_ms"],
        "central_delay_ms": fb["central_delay_s"] * 1000.0,
        "gto_gain_numerator": fb["gto_gain_numerator"],
        "gto_extra_delay_ms": fb["gto_extra_delay_s"] * 1000.0,
        "notes": "Scaling used by the source's scripts: kP = m c_max, m in 0, 0.25, 0.5, 0.75, with c_max = "
                 + repr(fb["published_scaling"]["c_max_in_repository"])
                 + " (posture 1, described as the largest stable scaling; procedure not documented).",
    }


def main():
    ref_path = Path(sys.argv[1])
    out_dir = Path(sys.argv[2]) if len(sys.argv) > 2 else Path(__file__).resolve().parent.parent / "problems" / "models"
    ref = json.loads(ref_path.read_text())
    sets = ref["parameter_sets"]
    common = ("Corie & Charles 2019, J Biomech Eng 141:081001, doi 10.1115/1.4043442; impedance block from "
              "Davidson & Charles 2017, Ann Biomed Eng 45:1133, doi 10.1007/s10439-016-1765-5. "
              "Excitation-contraction t1 = 30 ms, t2 = 40 ms for every muscle; peak forces of the 50th percentile male. ")
    files = {}
    pd = sets["published_default"]
    files["corie2019_default"] = model(
        "corie2019_default",
        common + pd["what"] + " Source: " + pd["source"] + ".",
        ref, pd["q_rad"], pd["I"], pd["D"], pd["K"], pd["M"])
    lab = sets["lab_4_postures"]
    feedback = feedback_block(ref, ref_path.parent / "feedback-parameters.json")
    for i in range(1, 5):
        p = lab["postures"][f"posture_{i}"]
        files[f"lab_posture_{i}"] = model(
            f"lab_posture_{i}",
            common + f"Lab posture {i} of 4. " + lab["what"] + " Source: " + lab["source"] + ".",
            ref, p.get("q_rad"), p["I"], lab["D"], lab["K"], p["M"])
        files[f"lab_posture_{i}"]["feedback"] = feedback
    avg = sets["average_7_postures"]
    for i in range(1, 8):
        p = avg["postures"][f"P{i}"]
        files[f"average_posture_{i}"] = model(
            f"average_posture_{i}",
            common + f"Averaged posture P{i} of 7. " + avg["what"] + " D and K of the published default posture. Source: " + avg["source"] + ".",
            ref, p["q_rad"], p["I"], pd["D"], pd["K"], p["M"], p["hand_jacobian"],
            "Hand Jacobian of the same source (field Jac): rows hand linear velocity x, y, z (m/s per rad/s), then angular velocity (rad/s per rad/s).")
    # The published default with the lab's reflex loop, for the closed-loop questions: its hand
    # Jacobian and segment lengths are those of the committed corie2019_default.json (derived by
    # `tremor derive-jacobian`), so it is made from that file when it is there.
    committed = out_dir / "corie2019_default.json"
    if committed.exists():
        reflex = json.loads(committed.read_text())
        reflex["name"] = "corie2019_default_reflex"
        reflex["provenance"] = (reflex["provenance"] + " With the reflex loop of the lab's closed-loop model (its posture 1 equals this "
                                "posture up to rounding, see lab_posture_1.json), for closed-loop questions.")
        reflex["feedback"] = feedback
        files["corie2019_default_reflex"] = reflex
    out_dir.mkdir(parents=True, exist_ok=True)
    for name, m in files.items():
        (out_dir / f"{name}.json").write_text(json.dumps(m, indent=2) + "\n")
        print(f"wrote {out_dir / (name + '.json')}")


if __name__ == "__main__":
    main()
