// Tremor in a patient's units: the problem's input scaled so that the model's baseline tremor
// matches the patient's measured tremor ("objective/input/match"). The model is linear, so the
// scale changes every tremor amplitude by the same factor and no ratio, reduction or ranking.
#pragma once

#include "tremor/problem/intervention_problem.hpp"
#include "tremor/problem/patient_tremor.hpp"

#include <vector>

namespace tremor {

/// The model's baseline tremor at each of the target's frequencies, in the target's quantity,
/// unit and statistic, with the problem's current input (closed loop when the problem's loop is).
std::vector<double> baseline_in_units_of(const InterventionProblem& problem, const PatientTremor& target);

/// With a patient_tremor: multiplies the objective's input amplitudes by the least-squares scale
/// s = sum(m t) / sum(t^2) between the measured amplitudes m and the model's t at unit scale, and
/// records it in problem.input_scaling. Without one: nothing. Throws InputError (the problem's
/// file, /objective/input/match) when the model has no tremor at the target.
void scale_input_to_patient(InterventionProblem& problem);

/// What every front end does after reading a problem: the input fitted to the patient's
/// measurement ("objective/input/measurement", apply_measured_input of fit_input_study.hpp), then
/// scaled to the patient's amplitude ("objective/input/match").
void apply_patient_input(InterventionProblem& problem);

}  // namespace tremor
