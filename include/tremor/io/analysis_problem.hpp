// Analysis problem files (format "tremor-analysis-problem/1", documented in README.md), parsed
// into the problem layer's AnalysisProblem.
#pragma once

#include "tremor/problem/input_error.hpp"
#include "tremor/problem/analysis_problem.hpp"

#include <string>

namespace tremor {

/// Reads a problem file and every model it names. Throws InputError (file, JSON pointer,
/// expected, found) for anything malformed, including errors inside the model files.
AnalysisProblem load_analysis_problem(const std::string& path);

}  // namespace tremor
