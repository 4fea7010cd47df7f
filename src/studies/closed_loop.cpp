#include "tremor/studies/closed_loop.hpp"

#include "tremor/problem/input_error.hpp"
#include "tremor/response/reflex_loop.hpp"

#include <cmath>
#include <sstream>

namespace tremor {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

LimbModel close_loop(const LimbModel& model, const LoopSpec& spec, const std::string& path, LoopSetting& setting) {
  setting = LoopSetting{};
  if (!spec.closed) return model;
  setting.closed = true;
  setting.tendon_organ_scale = spec.tendon_organ_scale;
  setting.command = spec.command;
  setting.margin_fraction = spec.margin_fraction;
  LimbModel closed = with_loop(model, true, 0.0, spec.tendon_organ_scale);
  closed.feedback->command = spec.command;
  setting.margin = spindle_margin(closed);
  if (!setting.margin.tendon_loop_stable)
    throw InputError(path, "/reflex/tendon_organs", "tendon-organ loops that are stable on their own (model '" + model.name + "')",
                     "an unstable tendon-organ loop");
  const double margin = setting.margin.margin;
  if (spec.margin_fraction) {
    if (!std::isfinite(margin))
      throw InputError(path, "/reflex/margin_fraction", "a model whose loop has a finite spindle-gain margin (give spindle_scale instead)",
                       "no locus crossing: the loop is stable at every kP up to 1000");
    setting.spindle_scale = *spec.margin_fraction * margin;
  } else {
    setting.spindle_scale = spec.spindle_scale.value_or(0.0);
    if (!(setting.spindle_scale < margin))
      throw InputError(path, "/reflex/spindle_scale",
                       "a spindle scale below the margin " + number(margin) + " of model '" + model.name + "' (the loop is unstable beyond it, losing stability at " +
                           number(setting.margin.frequency_hz) + " Hz)",
                       number(setting.spindle_scale));
  }
  closed.feedback->spindle_scale = setting.spindle_scale;
  return closed;
}

LoopSetting close_loop(InterventionProblem& p) {
  LoopSetting setting;
  p.model = close_loop(p.model, p.loop, p.path, setting);
  if (!setting.closed) return setting;
  for (NamedModel& nm : p.postures) {
    nm.model = with_loop(nm.model, true, setting.spindle_scale, setting.tendon_organ_scale);
    nm.model.feedback->command = setting.command;
    refuse_unstable_loop(nm.model, "posture " + nm.label);
  }
  return setting;
}

LoopSetting close_loop(AnalysisProblem& p) {
  LoopSetting setting;
  p.model = close_loop(p.model, p.loop, p.path, setting);
  if (!setting.closed) return setting;
  for (NamedModel& nm : p.options.postures) {
    nm.model = with_loop(nm.model, true, setting.spindle_scale, setting.tendon_organ_scale);
    nm.model.feedback->command = setting.command;
    refuse_unstable_loop(nm.model, "posture " + nm.label);
  }
  return setting;
}

LimbModel design_loop_model(const DesignMap& map, const Eigen::VectorXd& x) {
  return map.absorbers().empty() ? map.apply(x) : map.augmented_model(x);
}

void refuse_unstable_loop(const LimbModel& model, const std::string& who) {
  if (!model.closed_loop()) return;
  const NyquistCount count = nyquist_count(model);
  if (count.stable()) return;
  const SpindleMargin margin = spindle_margin(model);
  throw DesignError(who + ": the closed reflex loop is unstable at kP = " + number(model.feedback->spindle_scale) + " (" +
                    (count.marginal ? std::string("a pole on the imaginary axis") : std::to_string(count.unstable_poles) + " poles in the right half-plane") +
                    "; with it the loop's spindle-gain margin is " + number(margin.margin) + ", lost at " + number(margin.frequency_hz) +
                    " Hz): its response is not a steady state and is not evaluated");
}

}  // namespace tremor
