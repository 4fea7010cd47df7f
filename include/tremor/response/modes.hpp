// Modes of the impedance block and resonance of each input-output pair.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/frequency_response.hpp"

#include <Eigen/Core>

namespace tremor {

/// Solutions of det(I s^2 + D s + K) = 0. Each underdamped conjugate pair is listed once (the
/// member with positive imaginary part); an overdamped mode contributes its real poles one by one.
/// Sorted by natural frequency. natural = |lambda| / 2 pi, damping ratio = -Re(lambda) / |lambda|
/// (MATLAB's damp convention).
struct ImpedanceModes {
  Eigen::VectorXcd poles;                   ///< lambda (1/s)
  Eigen::VectorXd natural_frequencies_hz;   ///< |lambda| / 2 pi
  Eigen::VectorXd damping_ratios;           ///< -Re(lambda) / |lambda|
};
ImpedanceModes impedance_modes(const LimbModel& model);

/// Options for the search of each pair's magnitude peak: a uniform grid, then golden-section
/// refinement inside the bracketing grid cells to `tolerance_hz`.
struct ResonanceOptions {
  double max_frequency_hz = 30.0;
  double grid_step_hz = 0.02;
  double tolerance_hz = 1e-6;
};

/// For each pair (dof i, input k) of a submodel (full or force or impedance), the frequency (Hz)
/// where |G_ik| peaks; 0 where the magnitude is largest at 0 Hz (no resonant peak), and NaN for a
/// pair whose magnitude is identically zero.
Eigen::MatrixXd resonance_frequencies(const LimbModel& model, Submodel submodel = Submodel::full,
                                      const ResonanceOptions& options = {});

}  // namespace tremor
