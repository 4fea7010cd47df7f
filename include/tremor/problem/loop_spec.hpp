// How a problem closes its model's reflex loop ("loop" and "reflex" of the problem formats).
#pragma once

#include "tremor/model/limb_model.hpp"

#include <optional>

namespace tremor {

/// "loop": "closed" with "reflex": {...}. The spindle scale is given either as kP itself or as a
/// fraction of the base model's spindle-gain margin (computed with the tendon organs as set).
struct LoopSpec {
  bool closed = false;
  std::optional<double> spindle_scale;    ///< kP
  std::optional<double> margin_fraction;  ///< kP = this times the margin of the problem's model
  double tendon_organ_scale = 1.0;        ///< g: 1 the source's tendon organs, 0 off
  CommandEntry command = CommandEntry::muscle;
};

}  // namespace tremor
