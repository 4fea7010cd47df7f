// JSON and CSV texts of the core computations (the outputs of `tremor response`, `modes`,
// `impulse` and `simulate`); formats documented in README.md.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/stability.hpp"
#include "tremor/response/time_domain.hpp"

#include <optional>
#include <string>

namespace tremor {

/// Keys: model, submodel, dofs (row names), muscles (column names), frequencies_hz,
/// magnitude and phase_deg indexed [frequency][row][column], plus real and imag.
std::string response_json(const LimbModel& model, const FrequencySweep& sweep);
/// Long format: frequency_hz,output,input,magnitude,phase_deg,real,imag.
std::string response_csv(const LimbModel& model, const FrequencySweep& sweep);

/// Keys: model, dofs, muscles, poles (re, im), natural_frequencies_hz, damping_ratios,
/// resonance_hz [dof][muscle].
/// A closed-loop model's reflex loop for `tremor modes`: its scales, the spindle-gain margin of
/// the limb (with its tendon organs) and the Nyquist count at its kP. The modes themselves are
/// the limb's impedance block (the reflexes' delays give the closed loop infinitely many poles);
/// the resonances are the closed-loop |G|'s peaks.
struct ClosedLoopModes {
  double spindle_scale = 0, tendon_organ_scale = 0;
  SpindleMargin margin;
  NyquistCount count;
};
/// With a closed loop the JSON gains "reflex_loop" (spindle_scale, tendon_organ_scale, margin,
/// margin_frequency_hz, unstable_poles) and the text a paragraph.
std::string modes_json(const LimbModel& model, const ImpedanceModes& modes, const Eigen::MatrixXd& resonance_hz,
                       const std::optional<ClosedLoopModes>& closed = std::nullopt);
std::string modes_text(const LimbModel& model, const ImpedanceModes& modes, const Eigen::MatrixXd& resonance_hz,
                       const std::optional<ClosedLoopModes>& closed = std::nullopt);

/// Keys: model, dofs, muscles, dt_s, settling_time_s [dof][muscle]; for a closed loop also
/// "delays": "rounded to the time step" with max_delay_rounding_s.
std::string impulse_json(const LimbModel& model, const ImpulseResponses& impulse);
/// Wide format: time_s, then one column "<muscle>-><dof>" per pair (rad per a.u. s).
std::string impulse_csv(const LimbModel& model, const ImpulseResponses& impulse);

/// Wide format: time_s, activity_<muscle>..., force_<muscle>_N..., torque_<dof>_Nm...,
/// displacement_<dof>_rad...
std::string simulation_csv(const LimbModel& model, const Simulation& sim);

/// JSON of a DOF x muscle (or any) matrix as nested arrays; NaN and infinity become null.
std::string matrix_json(const Eigen::MatrixXd& a);

}  // namespace tremor
