// Limb-model files (format "tremor-limb-model/1", documented in README.md).
#pragma once

#include "tremor/problem/input_error.hpp"
#include "tremor/model/limb_model.hpp"

#include <string>

namespace tremor {

/// Reads and validates a model file. Throws InputError naming the file and the JSON pointer for
/// unreadable files, malformed JSON, missing or mistyped entries and unphysical models.
LimbModel load_model(const std::string& path);

/// The same from text already in memory; `source` names it in errors.
LimbModel parse_model(const std::string& json_text, const std::string& source);

/// The model as the JSON text of its file format (round-trips through parse_model).
std::string model_to_json(const LimbModel& model);

}  // namespace tremor
