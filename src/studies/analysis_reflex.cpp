// The reflex analysis of `tremor analyse`: margins and the open loop against the closed loop.
#include "tremor/studies/analysis_study.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/response/reflex_loop.hpp"

#include <algorithm>
#include <cmath>

namespace tremor {

ReflexAnalysis reflex_analysis(const LimbModel& model, const StudyOptions& options) {
  if (!model.feedback) throw std::invalid_argument("reflex_analysis: model '" + model.name + "' has no feedback block");
  ReflexAnalysis r;
  std::vector<NamedModel> models{{model.name, model}};
  for (const NamedModel& nm : options.postures)
    if (nm.model.feedback) models.push_back(nm);
  double margin_on = 0, margin_off = 0;
  for (bool organs : {false, true})
    for (const NamedModel& nm : models) {
      ReflexMarginRow row;
      row.label = nm.label;
      row.tendon_organs = organs;
      const LimbModel open = with_loop(nm.model, true, 0.0, organs ? 1.0 : 0.0);
      row.margin = spindle_margin(open);
      const double near = std::isfinite(row.margin.margin) ? row.margin.margin : 0.0;
      row.pade_first = pade_margin(open, 1, 1e3, near);
      row.pade_second = pade_margin(open, 2, 1e3, near);
      if (&nm == &models.front()) (organs ? margin_on : margin_off) = row.margin.margin;
      r.margins.push_back(row);
    }
  r.frequencies_hz = frequency_grid(0.0, 12.0, defaults::report_band_step_hz);
  // The principles on the closed loop use the study's own analyses, without this one.
  StudyOptions principles = options;
  principles.analyses = {Analysis::principles};
  principles.postures.clear();
  for (bool organs : {false, true})
    for (double fraction : {0.0, 0.25, 0.5, 0.75}) {
      ReflexScaling s;
      s.margin_fraction = fraction;
      s.tendon_organs = organs;
      const double margin = organs ? margin_on : margin_off;
      s.spindle_scale = std::isfinite(margin) ? fraction * margin : 0.0;
      // Fraction 0 with tendon organs is their loop alone (kP = 0); without them, the open loop.
      const bool closes = fraction > 0 || organs;
      const LimbModel closed = with_loop(model, closes, s.spindle_scale, organs ? 1.0 : 0.0);
      s.magnitude = magnitude_phase(sweep(closed, r.frequencies_hz)).magnitude;
      s.summed_at_reference = transfer_matrix(closed, options.reference_frequency_hz).cwiseAbs().rowwise().sum();
      if (closes && std::find(options.analyses.begin(), options.analyses.end(), Analysis::principles) != options.analyses.end()) {
        // The principles compare the model with variants of it (I diagonal, M quasi-diagonal, D
        // and K diagonal); in closed loop a variant may destabilise the loop, and then they cannot
        // be checked at this scaling: the reason is kept.
        try {
          s.principles = run_study(closed, principles).principles;
        } catch (const DesignError& e) {
          s.principles_not_checked = e.what();
        }
      }
      r.scalings.push_back(std::move(s));
    }
  return r;
}

}  // namespace tremor
