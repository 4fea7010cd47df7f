// The verdict on one of the paper's principles, shared by the studies that test them (1-4 by the
// analysis study, 5 and 6 by the sweep). The numbers behind each verdict live in the study's
// result; the report layer words the statement and the evidence.
#pragma once

namespace tremor {

struct PrincipleCheck {
  int id = 0;          ///< 1-6, as numbered in Corie & Charles (2019)
  bool holds = false;  ///< whether the shipped thresholds are met on this model
};

}  // namespace tremor
