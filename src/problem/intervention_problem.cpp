#include "tremor/problem/intervention_problem.hpp"

#include <stdexcept>

namespace tremor {

std::string to_string(PostureCombination combination) {
  return combination == PostureCombination::worst ? "worst" : "mean";
}

std::vector<std::string> files_read(const InterventionProblem& p) {
  if (!p.input_files.empty()) return p.input_files;
  return {p.path, p.model_path};
}

SearchInputs search_inputs(const InterventionProblem& p) {
  if (!p.search) throw std::invalid_argument(p.path + ": no candidates to search");
  SearchInputs in;
  if (p.postures.empty()) in.models.push_back(&p.model);
  for (const auto& posture : p.postures) in.models.push_back(&posture.model);
  in.worst_case = p.posture_combination == PostureCombination::worst;
  in.objective = p.objective;
  in.constraints = p.constraints;
  in.search = *p.search;
  in.search.optimiser.constraint_tolerance = p.constraints.tolerance;  // one tolerance: the problem's
  return in;
}

}  // namespace tremor
