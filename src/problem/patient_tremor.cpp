#include "tremor/problem/patient_tremor.hpp"

#include <cmath>

namespace tremor {

std::string to_string(AmplitudeStatistic statistic) { return statistic == AmplitudeStatistic::rms ? "rms" : "peak"; }

double from_peak(AmplitudeStatistic statistic) { return statistic == AmplitudeStatistic::rms ? 1.0 / std::sqrt(2.0) : 1.0; }

std::string unit_of(TremorQuantity quantity) {
  switch (quantity) {
    case TremorQuantity::dof_angle: return "deg";
    case TremorQuantity::hand_displacement: return "mm";
    case TremorQuantity::hand_acceleration: return "m/s^2";
  }
  return "";
}

}  // namespace tremor
