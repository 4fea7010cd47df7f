// Principles 1-4 of the analysis study in words: each statement, and its evidence sentence built
// from the numbers the study computed (src/studies/analysis_study.cpp holds the thresholds).
#include "analysis_report_detail.hpp"

#include <stdexcept>

namespace tremor::report_detail {

namespace {

std::string statement(int id, bool torque, const std::string& in_word, const std::vector<std::string>& distal_dofs) {
  switch (id) {
    case 1: return "The distribution of tremor depends strongly on musculoskeletal dynamics: the system filters and mixes.";
    case 2:
      return torque ? "Tremor spreads mainly through inertial coupling; damping and stiffness coupling matter less."
                    : "Tremor spreads mainly through inertial coupling, secondarily through geometry (moment arms); damping and "
                      "stiffness coupling matter little, excitation-contraction not at all.";
    case 3:
      return "Tremor spreads narrowly: each " + in_word +
             " drives one or two DOF strongly (its two largest DOF carry over half of its summed tremor).";
    case 4:
      return "With uniform input, tremor increases from proximal to distal, and the largest tremor of every " + in_word +
             " lands in a distal DOF (" + join(distal_dofs) + ") throughout the band.";
  }
  throw std::logic_error("analysis report: no principle " + std::to_string(id));
}

std::string evidence(int id, const PrincipleEvidence& e, bool torque, const std::string& in_word) {
  const std::string at_ref = fixed(e.reference_hz, 1) + " Hz";
  switch (id) {
    case 1:
      return "summed magnitude falls " + fixed(e.summed_magnitude_ratio, 2) + "x from " + fixed(e.band_low_hz, 1) + " to " +
             fixed(e.band_high_hz, 1) + " Hz (filtering; threshold 2x); " + percent(e.indirect_share) + " of the tremor at " + at_ref +
             " appears in DOF where the " + in_word +
             " exerts no direct torque (mixing; threshold 1%); the distribution of tremor over DOF differs from that of "
             "the torques by a total-variation distance of " + fixed(e.torque_tremor_distance, 3) + " (threshold 0.2).";
    case 2:
      return "in " + percent(e.inertia_dominant_fraction_spread) + " of the spread pairs (a DOF other than the input's own) at " + at_ref +
             " the inertia-only model carries more tremor than the geometry-only model (median ratio " + fixed(e.median_ratio_spread, 2) +
             "; over all pairs " + percent(e.inertia_dominant_fraction) + ", median " + fixed(e.median_ratio, 2) + "; over the band " +
             percent(e.inertia_dominant_fraction_band) + ", median " + fixed(e.median_ratio_band, 2) +
             "); diagonalising D and K changes |G| by a median " + percent(e.damping_stiffness_coupling_median_change) +
             " (threshold 50%); excitation-contraction is diagonal (one filter per muscle), so it cannot spread tremor.";
    case 3: {
      std::vector<std::string> wide;
      for (const auto& [input, dofs] : e.wide_inputs) wide.push_back(input + " (" + std::to_string(dofs) + " DOF)");
      return "at " + at_ref + " the two largest DOF carry over half of the summed tremor for " + std::to_string(e.narrow_inputs) + " of " +
             std::to_string(e.inputs) + " inputs (least: " + e.least_narrow_input + ", " + percent(e.least_narrow_share) +
             "; an even spread would give " + percent(e.even_share) +
             "); inputs reaching more than two DOF with at least half of their largest magnitude: " +
             (wide.empty() ? std::string("none") : join(wide));
    }
    case 4:
      return "mean magnitude per DOF at " + at_ref + ": shoulder " + fixed(e.shoulder_mean * 1e3, 3) + ", elbow " +
             fixed(e.elbow_mean * 1e3, 3) + ", forearm and wrist " + fixed(e.distal_mean * 1e3, 3) +
             (torque ? " mrad per N m" : " mrad per a.u.") + "; distal DOF carry " + percent(e.distal_dof_share) +
             " of the summed magnitude; at " + std::to_string(e.all_distal_frequencies) + " of " + std::to_string(e.band_frequencies) +
             " band frequencies every " + in_word + "'s largest tremor is in a distal DOF.";
  }
  throw std::logic_error("analysis report: no principle " + std::to_string(id));
}

}  // namespace

std::vector<PrincipleText> principle_texts(const StudyResult& r) {
  const bool torque = r.options.input == Submodel::impedance;
  const std::string in_word = torque ? "torque input" : "muscle";
  std::vector<PrincipleText> out;
  for (const auto& p : r.principles)
    out.push_back({p.id, statement(p.id, torque, in_word, r.options.distal_dofs), p.holds,
                   evidence(p.id, r.principle_evidence, torque, in_word)});
  return out;
}

}  // namespace tremor::report_detail
