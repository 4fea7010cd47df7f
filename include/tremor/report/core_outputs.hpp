// JSON and CSV texts of the core computations (the outputs of `tremor response`, `modes`,
// `impulse` and `simulate`); formats documented in README.md.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/time_domain.hpp"

#include <string>

namespace tremor {

/// Keys: model, submodel, dofs (row names), muscles (column names), frequencies_hz,
/// magnitude and phase_deg indexed [frequency][row][column], plus real and imag.
std::string response_json(const LimbModel& model, const FrequencySweep& sweep);
/// Long format: frequency_hz,output,input,magnitude,phase_deg,real,imag.
std::string response_csv(const LimbModel& model, const FrequencySweep& sweep);

/// Keys: model, dofs, muscles, poles (re, im), natural_frequencies_hz, damping_ratios,
/// resonance_hz [dof][muscle].
std::string modes_json(const LimbModel& model, const ImpedanceModes& modes, const Eigen::MatrixXd& resonance_hz);
std::string modes_text(const LimbModel& model, const ImpedanceModes& modes, const Eigen::MatrixXd& resonance_hz);

/// Keys: model, dofs, muscles, dt_s, settling_time_s [dof][muscle].
std::string impulse_json(const LimbModel& model, const ImpulseResponses& impulse);
/// Wide format: time_s, then one column "<muscle>-><dof>" per pair (rad per a.u. s).
std::string impulse_csv(const LimbModel& model, const ImpulseResponses& impulse);

/// Wide format: time_s, activity_<muscle>..., force_<muscle>_N..., torque_<dof>_Nm...,
/// displacement_<dof>_rad...
std::string simulation_csv(const LimbModel& model, const Simulation& sim);

/// JSON of a DOF x muscle (or any) matrix as nested arrays; NaN and infinity become null.
std::string matrix_json(const Eigen::MatrixXd& a);

}  // namespace tremor
