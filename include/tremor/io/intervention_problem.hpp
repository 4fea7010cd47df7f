// Intervention problem files (format "tremor-intervention-problem/1", documented in README.md and
// problems/schema/intervention-problem.schema.json): one format for `tremor evaluate`, `sweep`
// and `optimise`.
#pragma once

#include "tremor/analysis/study.hpp"
#include "tremor/interventions/intervention.hpp"
#include "tremor/interventions/sweep.hpp"
#include "tremor/io/input_error.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/optimise/placement_search.hpp"
#include "tremor/optimise/search_spec.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tremor {

enum class PostureCombination { mean, worst };

struct InterventionProblem {
  std::string path, name, description;
  std::string model_path;
  LimbModel model;
  /// Robust designs: the objective over several postures (empty: the model alone).
  std::vector<NamedModel> postures;
  PostureCombination posture_combination = PostureCombination::mean;
  TremorObjectiveSpec objective;
  ConstraintSpec constraints;
  Design design;                      ///< "interventions": the design `evaluate` assesses
  SweepSpec sweep;
  std::optional<SearchSpec> search;   ///< "candidates" and "search", for `optimise`
  std::vector<double> report_frequencies_hz;  ///< the band shown in reports
};

/// Reads a problem file and every model it names. Throws InputError (file, JSON pointer,
/// expected, found) for anything malformed, including an intervention that cannot be applied
/// (unknown DOF or muscle, reversed bounds, negative mass, a hand mass without a Jacobian).
InterventionProblem load_intervention_problem(const std::string& path);

/// What the placement search needs from a problem with candidates: its models (the postures, or
/// the model alone), objective, constraints and search settings. The models are pointers into
/// `problem`, which must outlive the result. Throws std::invalid_argument without candidates.
SearchInputs search_inputs(const InterventionProblem& problem);

}  // namespace tremor
