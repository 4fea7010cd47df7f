// The "population" block of an intervention problem: a seeded sample of virtual subjects, the
// robust objective the ranking is judged by, and the metrics reported. Plain values.
#pragma once

#include "tremor/model/population.hpp"
#include "tremor/optimise/population_objective.hpp"
#include "tremor/problem/named_model.hpp"

#include <vector>

namespace tremor {

struct PopulationProblem {
  PopulationSpec sample;
  /// The postures a subject is drawn from (uniformly); empty: the problem's model alone.
  std::vector<NamedModel> postures;
  RobustSpec robust;
  /// A subject is helped when its objective falls by at least this much (%).
  double helped_reduction_percent = 20;
  /// The placements (by nominal rank) whose amounts are re-optimised for the robust objective,
  /// from their nominal optimum, with the constraints on the nominal model; the others are judged
  /// at their nominal optimum.
  int reoptimise = 8;
  /// Evaluations of the robust objective per re-optimised placement.
  int max_evaluations = 60;
  /// Designs whose per-subject reductions population_subjects.csv lists (the best by the robust
  /// objective).
  int subject_table_designs = 5;
};

}  // namespace tremor
