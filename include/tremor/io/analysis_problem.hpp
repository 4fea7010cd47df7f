// Analysis problem files (format "tremor-analysis-problem/1", documented in README.md): which
// model, band, reference frequency, input and analyses `tremor analyse` runs.
#pragma once

#include "tremor/analysis/study.hpp"
#include "tremor/io/input_error.hpp"

#include <string>

namespace tremor {

struct AnalysisProblem {
  std::string path;        ///< the problem file
  std::string model_path;  ///< resolved relative to the problem file's folder
  LimbModel model;
  StudyOptions options;    ///< options.postures holds the loaded posture models
};

/// Reads a problem file and every model it names. Throws InputError (file, JSON pointer,
/// expected, found) for anything malformed, including errors inside the model files.
AnalysisProblem load_analysis_problem(const std::string& path);

}  // namespace tremor
