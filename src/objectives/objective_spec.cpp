// The plain-value part of tremor_objective.hpp: the names of the phase assumptions and frequency
// aggregations, and resolve() with its two variants. Kept apart from the objective's evaluation
// (tremor_objective.cpp), which needs the response kernels: the io layer reads objectives with
// these alone, and the fuzz build of the loaders compiles this file and not the kernels.
#include "tremor/objectives/tremor_objective.hpp"

#include "tremor/model/defaults.hpp"

#include <stdexcept>

namespace tremor {

PhaseAssumption parse_phase_assumption(const std::string& name) {
  if (name == "sum") return PhaseAssumption::sum;
  if (name == "rms") return PhaseAssumption::rms;
  if (name == "given") return PhaseAssumption::given;
  throw std::invalid_argument("unknown phase assumption '" + name + "' (expected sum, rms or given)");
}

std::string to_string(PhaseAssumption p) {
  switch (p) {
    case PhaseAssumption::sum: return "sum";
    case PhaseAssumption::rms: return "rms";
    case PhaseAssumption::given: return "given";
  }
  return "?";
}

FrequencyAggregation parse_frequency_aggregation(const std::string& name) {
  if (name == "single") return FrequencyAggregation::single;
  if (name == "mean") return FrequencyAggregation::mean;
  if (name == "weighted") return FrequencyAggregation::weighted;
  if (name == "max") return FrequencyAggregation::max;
  if (name == "smooth_max") return FrequencyAggregation::smooth_max;
  if (name == "band_power") return FrequencyAggregation::band_power;
  throw std::invalid_argument("unknown frequency aggregation '" + name + "' (expected single, mean, weighted, max, smooth_max or band_power)");
}

std::string to_string(FrequencyAggregation a) {
  switch (a) {
    case FrequencyAggregation::single: return "single";
    case FrequencyAggregation::mean: return "mean";
    case FrequencyAggregation::weighted: return "weighted";
    case FrequencyAggregation::max: return "max";
    case FrequencyAggregation::smooth_max: return "smooth_max";
    case FrequencyAggregation::band_power: return "band_power";
  }
  return "?";
}

ConstraintState constraint_state(double value, double tolerance) {
  if (!(value <= tolerance)) return ConstraintState::violated;  // NaN too
  return value < -tolerance ? ConstraintState::satisfied : ConstraintState::active;
}

std::string to_string(ConstraintState state) {
  switch (state) {
    case ConstraintState::satisfied: return "satisfied";
    case ConstraintState::active: return "active";
    case ConstraintState::violated: return "violated";
  }
  return "?";
}

bool within_tolerance(const Eigen::VectorXd& values, double tolerance) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (constraint_state(values(i), tolerance) == ConstraintState::violated) return false;
  return true;
}

TremorObjectiveSpec resolve(const TremorObjectiveSpec& in, const LimbModel& model) {
  TremorObjectiveSpec s = in;
  const Eigen::Index m = model.muscle_count();
  if (s.input_amplitude.size() == 0) s.input_amplitude = Eigen::VectorXd::Ones(m);
  if (s.input_amplitude.size() != m)
    throw std::invalid_argument("input amplitudes: expected " + std::to_string(m) + ", got " + std::to_string(s.input_amplitude.size()));
  if (s.phases == PhaseAssumption::given) {
    if (s.input_phase_rad.size() == 0) s.input_phase_rad = Eigen::VectorXd::Zero(m);
    if (s.input_phase_rad.size() != m)
      throw std::invalid_argument("input phases: expected " + std::to_string(m) + ", got " + std::to_string(s.input_phase_rad.size()));
  }
  if (s.hand_output) {
    if (!model.hand_jacobian) throw std::invalid_argument("hand output needs a model with a hand Jacobian ('" + model.name + "' has none)");
    s.output_names = {"hand"};
    if (s.output_weights.size() == 0) s.output_weights = Eigen::VectorXd::Ones(1);
  } else {
    s.output_names = model.dof_names;
    if (s.output_weights.size() == 0) {
      s.output_weights = defaults::distal_dof_weights(model.dof_names);
    }
  }
  if (s.output_weights.size() != static_cast<Eigen::Index>(s.output_names.size()))
    throw std::invalid_argument("output weights: expected " + std::to_string(s.output_names.size()) + ", got " +
                                std::to_string(s.output_weights.size()));
  if (s.frequencies_hz.empty()) throw std::invalid_argument("the objective needs at least one frequency");
  if (s.aggregation == FrequencyAggregation::single && s.frequencies_hz.size() != 1)
    throw std::invalid_argument("a single-frequency objective needs exactly one frequency");
  if (s.aggregation == FrequencyAggregation::weighted && s.frequency_weights.size() != s.frequencies_hz.size())
    throw std::invalid_argument("weighted objective: expected one weight per frequency");
  if (s.smooth_max_power < 1) throw std::invalid_argument("smooth_max power must be at least 1");
  return s;
}

TremorObjectiveSpec tremor_at_every_dof(const TremorObjectiveSpec& spec, const LimbModel& model) {
  TremorObjectiveSpec s = spec;
  s.hand_output = false;
  s.output_weights = Eigen::VectorXd::Ones(model.dof_count());
  return resolve(s, model);
}

TremorObjectiveSpec tremor_at_hand(const TremorObjectiveSpec& spec, const LimbModel& model) {
  TremorObjectiveSpec s = spec;
  s.hand_output = true;
  s.output_weights.resize(0);
  return resolve(s, model);
}

}  // namespace tremor
