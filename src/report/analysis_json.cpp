#include "tremor/report/analysis_report.hpp"

#include "analysis_report_detail.hpp"
#include "json_writer.hpp"

namespace tremor {

using report_detail::number_json;
using report_detail::to_json;
using ojson = report_detail::Json;

namespace {

ojson variant_json(const VariantSummary& v) {
  return {{"label", v.label}, {"summed_magnitude", to_json(v.summed_magnitude)}, {"dof_ranking", v.dof_ranking},
          {"distal_dof_share", number_json(v.distal_dof_share)}};
}

ojson variants_json(const std::vector<VariantSummary>& vs) {
  ojson a = ojson::array();
  for (const auto& v : vs) a.push_back(variant_json(v));
  return a;
}

ojson pulses_json(const std::vector<PulseInputSummary>& ps) {
  ojson a = ojson::array();
  for (const auto& p : ps) {
    ojson amps = ojson::array();
    for (Eigen::Index h = 0; h < p.input_harmonics.size(); ++h) amps.push_back(2.0 * std::abs(p.input_harmonics(h)));
    a.push_back({{"label", p.label},
                 {"shape", to_string(p.train.shape)},
                 {"frequency_hz", p.train.frequency_hz},
                 {"width_s", p.train.width_s},
                 {"input_harmonic_amplitudes", amps},
                 {"fundamental_summed_magnitude", to_json(p.fundamental_summed)},
                 {"output_harmonic_ratio", to_json(p.harmonic_ratio)},
                 {"input_harmonic_ratio", p.input_harmonic_ratio.size() ? number_json(p.input_harmonic_ratio(0)) : ojson(nullptr)},
                 {"dof_ranking", p.dof_ranking}});
  }
  return a;
}

}  // namespace

std::string analysis_json(const StudyResult& r) {
  const StudyOptions& o = r.options;
  ojson j;
  j["format"] = "tremor-analysis-result/1";
  j["name"] = o.name;
  j["model"] = r.model_name;
  j["input"] = o.input == Submodel::impedance ? "torque" : "muscle";
  j["dofs"] = r.dofs;
  j["muscles"] = r.inputs;
  j["reference_frequency_hz"] = o.reference_frequency_hz;
  j["band_hz"] = std::vector<double>{o.band_low_hz, o.band_high_hz};
  ojson analyses = ojson::array();
  for (Analysis a : o.analyses) analyses.push_back(to_string(a));
  j["analyses"] = analyses;
  if (r.table) {
    j["magnitude_at_reference"] = to_json(r.table->magnitude);
    j["row_mean"] = to_json(r.table->row_mean);
    j["column_mean"] = to_json(r.table->column_mean);
    j["distal_dof_share"] = number_json(r.table->distal_dof_share);
    j["forearm_muscle_share"] = number_json(r.table->forearm_muscle_share);
  }
  if (r.magnitude) {
    j["band_frequencies_hz"] = r.magnitude->frequencies_hz;
    j["resonance_hz"] = to_json(r.magnitude->resonance_hz);
    j["decreasing_in_band_fraction"] = r.magnitude->decreasing_in_band_fraction;
    j["resonance_below_band_fraction"] = number_json(r.magnitude->resonance_below_band_fraction);
  } else if (r.top) {
    j["band_frequencies_hz"] = r.top->frequencies_hz;
  }
  if (r.top) {
    j["top_dof_per_muscle"] = r.top->top_dof_per_input;
    j["top_muscle_per_dof"] = r.top->top_input_per_dof;
  }
  if (r.phasors) {
    ojson re = to_json(Eigen::MatrixXd(r.phasors->value.real())), im = to_json(Eigen::MatrixXd(r.phasors->value.imag()));
    Eigen::MatrixXd ph = r.phasors->value.unaryExpr([](const Complex& c) { return std::arg(c) * 180.0 / 3.14159265358979323846; });
    j["phasors_at_reference"] = {{"real", re}, {"imag", im}, {"phase_deg", to_json(ph)}};
  }
  if (r.impulse) {
    j["settling_time_s"] = to_json(r.impulse->settling_time_s);
    j["impulse_dt_s"] = r.impulse->time_s.size() > 1 ? r.impulse->time_s(1) : 0.0;
  }
  if (r.time_domain) {
    j["time_domain"] = {{"input", r.time_domain->input},
                        {"shape", to_string(r.time_domain->train.shape)},
                        {"frequency_hz", r.time_domain->train.frequency_hz},
                        {"width_s", r.time_domain->train.width_s},
                        {"steady_peak_to_peak_rad", to_json(r.time_domain->steady_peak_to_peak_rad)}};
  }
  if (r.coupling) {
    const CouplingAnalysis& c = *r.coupling;
    j["coupling"] = {{"frequency_hz", c.frequency_hz},
                     {"geometry_only", c.geometry_only_label},
                     {"inertia_only", c.inertia_only_label},
                     {"inertia_dominant_fraction", c.inertia_dominant_fraction},
                     {"median_ratio", number_json(c.median_ratio)},
                     {"inertia_dominant_fraction_band", c.inertia_dominant_fraction_band},
                     {"median_ratio_band", number_json(c.median_ratio_band)},
                     {"inertia_dominant_fraction_spread", number_json(c.inertia_dominant_fraction_spread)},
                     {"median_ratio_spread", number_json(c.median_ratio_spread)},
                     {"damping_stiffness_coupling_median_change", number_json(c.damping_stiffness_coupling_median_change)},
                     {"geometry_only_magnitude", to_json(c.geometry_only)},
                     {"inertia_only_magnitude", to_json(c.inertia_only)}};
  }
  if (r.sensitivity) {
    const Sensitivity& s = *r.sensitivity;
    j["sensitivity"] = {{"baseline", variants_json(s.baseline)},
                        {"time_constants", variants_json(s.time_constants)},
                        {"impedance", variants_json(s.impedance)},
                        {"postures", variants_json(s.postures)},
                        {"pulse_widths", pulses_json(s.pulse_widths)},
                        {"pulse_shapes", pulses_json(s.pulse_shapes)}};
  }
  if (r.loop.closed)
    j["loop"] = {{"closed", true}, {"spindle_scale", r.loop.spindle_scale}, {"tendon_organ_scale", r.loop.tendon_organ_scale},
                 {"margin", number_json(r.loop.margin.margin)}, {"margin_frequency_hz", number_json(r.loop.margin.frequency_hz)}};
  if (r.reflex) {
    const ReflexAnalysis& x = *r.reflex;
    ojson margins = ojson::array();
    for (const ReflexMarginRow& m : x.margins)
      margins.push_back({{"model", m.label},
                         {"tendon_organs", m.tendon_organs},
                         {"margin", number_json(m.margin.margin)},
                         {"frequency_hz", number_json(m.margin.frequency_hz)},
                         {"confirmed", m.margin.confirmed()},
                         {"pade_first_order", number_json(m.pade_first)},
                         {"pade_second_order", number_json(m.pade_second)}});
    ojson scalings = ojson::array();
    for (const ReflexScaling& sc : x.scalings) {
      ojson principles = ojson::array();
      for (const PrincipleCheck& p : sc.principles) principles.push_back({{"id", p.id}, {"holds", p.holds}});
      scalings.push_back({{"margin_fraction", sc.margin_fraction},
                          {"spindle_scale", sc.spindle_scale},
                          {"tendon_organs", sc.tendon_organs},
                          {"summed_magnitude_at_reference", to_json(sc.summed_at_reference)},
                          {"principles", principles},
                          {"principles_not_checked", sc.principles_not_checked.empty() ? ojson(nullptr) : ojson(sc.principles_not_checked)}});
    }
    j["reflex"] = {{"published_c_max", x.published_c_max}, {"margins", margins}, {"scalings", scalings}};
  }
  ojson pr = ojson::array();
  for (const auto& p : report_detail::principle_texts(r)) pr.push_back({{"id", p.id}, {"statement", p.statement}, {"holds", p.holds}, {"evidence", p.evidence}});
  j["principles"] = pr;
  return j.dump(1) + "\n";
}

}  // namespace tremor
