// Private to the io layer: the "population" block of an intervention problem.
#pragma once

#include "json_reader.hpp"
#include "tremor/problem/intervention_problem.hpp"

namespace tremor::io_detail {

/// Reads "population" into problem.population; the problem's model, loop and search are read.
void read_population(const Node& node, InterventionProblem& problem);

}  // namespace tremor::io_detail
