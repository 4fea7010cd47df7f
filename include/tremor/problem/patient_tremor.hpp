// Tremor in a person's units: a patient's measured tremor, to which a problem's input is scaled
// ("objective/input/match" of the intervention-problem format), and how amplitudes are read.
// Plain values; the studies compute the scale (studies/patient_input.hpp).
//
// The model's input unit: 1 a.u. in a muscle is its full peak force, 100% of maximum voluntary
// contraction (%MVC). Its outputs: joint angles in rad (reports show degrees) and the hand's
// displacement in mm; the hand's acceleration is (2 pi f)^2 times its displacement. The model is
// linear, so scaling every input amplitude by s scales every tremor amplitude by s and leaves
// every ratio, reduction and ranking as it was.
#pragma once

#include <string>
#include <vector>

namespace tremor {

/// How an amplitude is stated: the sinusoid's peak, or its RMS (peak / sqrt 2).
enum class AmplitudeStatistic { peak, rms };
std::string to_string(AmplitudeStatistic statistic);  ///< "peak" or "rms"
/// The factor from a peak amplitude to one in this statistic (1, or 1 / sqrt 2).
double from_peak(AmplitudeStatistic statistic);

/// What was measured.
enum class TremorQuantity { dof_angle, hand_displacement, hand_acceleration };
std::string unit_of(TremorQuantity quantity);  ///< "deg", "mm", "m/s^2"

/// A measured tremor: one amplitude at one frequency, or a band spectrum (an amplitude at each of
/// several frequencies, fitted by least squares).
struct PatientTremor {
  TremorQuantity quantity = TremorQuantity::hand_displacement;
  std::string dof;                     ///< dof_angle: the DOF measured
  std::vector<double> frequencies_hz;  ///< one or more
  std::vector<double> amplitudes;      ///< one per frequency, in unit_of(quantity) and `statistic`
  AmplitudeStatistic statistic = AmplitudeStatistic::peak;
  std::string source;                  ///< where the numbers come from (shown in reports)
};

/// The scale the studies gave a problem's input to match its patient's tremor.
struct InputScaling {
  PatientTremor target;
  double scale = 1.0;                    ///< every input amplitude multiplied by this
  std::vector<double> model_amplitudes;  ///< the model's baseline at each target frequency after scaling (target's unit and statistic)
  double misfit_percent = 0;             ///< RMS misfit over the spectrum relative to its RMS (0 for one frequency)
};

}  // namespace tremor
