// Private helpers of the reports: tremor in a person's units (degrees, mm, m/s^2, peak or RMS;
// the input in %MVC), shared by the evaluation, sweep and ranking reports.
#pragma once

#include "json_writer.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/problem/patient_tremor.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace tremor::report_detail {

/// Tremor as a person reads it: joint angles in degrees (the model's rad x 180/pi), the hand's
/// displacement in mm, as peak amplitudes or RMS values (peak / sqrt 2; statistic_word says which).
constexpr double degrees_per_rad = 57.295779513082320876798;
inline double dof_display(AmplitudeStatistic statistic) { return degrees_per_rad * from_peak(statistic); }
inline double hand_display(AmplitudeStatistic statistic) { return from_peak(statistic); }
inline std::string statistic_word(AmplitudeStatistic statistic) { return statistic == AmplitudeStatistic::rms ? "RMS" : "peak"; }
/// The objective's unit as shown (deg or mm, squared for the band power).
inline std::string unit_of(const TremorObjectiveSpec& spec) {
  const std::string u = spec.hand_output ? "mm" : "deg";
  return spec.aggregation == FrequencyAggregation::band_power ? u + "^2" : u;
}
/// The factor from the objective's own value (rad or mm, peak) to the one shown in unit_of().
inline double objective_display(const TremorObjectiveSpec& spec, AmplitudeStatistic statistic) {
  const double f = spec.hand_output ? hand_display(statistic) : dof_display(statistic);
  return spec.aggregation == FrequencyAggregation::band_power ? f * f : f;
}
/// The input in words: its pattern in %MVC (1 a.u. = 100 %MVC, the muscle's full peak force) and,
/// when it was scaled to a patient's measured tremor, to what.
std::string input_text(const TremorObjectiveSpec& spec, std::size_t muscles, const std::optional<InputScaling>& scaling);
/// " The input is fitted to the patient's measured tremor (`PATH`: ...)": for an input fitted to a
/// measurement (objective/input/measurement), in the ranking and evaluation reports.
std::string fitted_input_sentence(const std::string& measurement_path);
/// The hand's acceleration (m/s^2) of a displacement amplitude (mm) at a frequency.
double hand_acceleration_m_s2(double displacement_mm, double frequency_hz);
/// The scale a patient's measured tremor gave the input: target, scale, the model's match, misfit.
Json input_scaling_json(const InputScaling& scaling);

}  // namespace tremor::report_detail
