// A limb model with the label a report shows for it (a posture, or a parameter variant).
#pragma once

#include "tremor/model/limb_model.hpp"

#include <string>

namespace tremor {

struct NamedModel {
  std::string label;
  LimbModel model;
};

}  // namespace tremor
