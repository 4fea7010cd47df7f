// Intervention problem files (format "tremor-intervention-problem/1", documented in README.md and
// problems/schema/intervention-problem.schema.json), parsed into the problem layer's
// InterventionProblem: one format for `tremor evaluate`, `sweep` and `optimise`.
#pragma once

#include "tremor/problem/input_error.hpp"
#include "tremor/problem/intervention_problem.hpp"

#include <string>

namespace tremor {

/// Reads a problem file and every model it names. Throws InputError (file, JSON pointer,
/// expected, found) for anything malformed, including an intervention that cannot be applied
/// (unknown DOF or muscle, reversed bounds, negative mass, a hand mass without a Jacobian).
InterventionProblem load_intervention_problem(const std::string& path);
/// The same from JSON text in memory (a Python dict, say): `source` names it in errors and
/// reports, and the relative paths in it (models, measurements) resolve in `directory`.
InterventionProblem parse_intervention_problem(const std::string& json_text, const std::string& source, const std::string& directory);

}  // namespace tremor
