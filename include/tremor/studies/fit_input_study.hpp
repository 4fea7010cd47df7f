// The tremorogenic input inferred from a measured tremor (`tremor fit-input`): the input
// amplitudes a_k >= 0 (a.u., 1 a.u. = the muscle's peak force = 100 %MVC) that reproduce a
// patient's tremor amplitude per DOF at the tremor frequency, under the measurement's phase
// assumption, with what the data can and cannot determine.
//
// With Y_rk = G_rk(jw) (rad per a.u.; the closed-loop G when the model's loop is closed) at the
// measured DOF r and the measured amplitudes y_r (rad):
//  sum    y ~ |Y| a: non-negative least squares (NNLS) on the real matrix |Y|.
//  rms    y^2 ~ |Y|^2 b, b_k = a_k^2: NNLS on the squares, a = sqrt(b).
//  given  y_r exp(j theta_r) ~ exp(j rho) sum_k Y_rk exp(j phi_k) a_k, with the measured phases
//         theta (relative to a reference DOF), the input phases phi (the measurement's, else 0:
//         a common drive) and an unknown common rotation rho: for each rho, NNLS on the real and
//         imaginary parts stacked; rho by a scan of `rotation_scan_points` points over the circle
//         refined by golden-section search over the scan's step on either side of the best.
// Seven amplitudes cannot determine fifteen inputs, so the study also reports:
//  - the best fit's residual per DOF, and its largest |residual| r_max;
//  - the band beta = r_max + the measurement tolerance (rad): a model amplitude within beta of
//    every measured one fits the data as well as can be told;
//  - the range of each a_k over {a >= 0 : every DOF within beta}: two linear programs per muscle
//    (min a_k and max a_k). Under sum the DOF constraints are |(|Y| a - y)_r| <= beta; under rms
//    (max(0, y_r - beta))^2 <= (|Y|^2 b)_r <= (y_r + beta)^2, exact in b; under given, at the
//    best rotation, the complex residual inside the octagon circumscribing the disc of radius
//    beta (8 half-planes per DOF: the range is at most 1/cos(22.5 deg) = 1.082 times too wide in
//    the residual it allows);
//  - a muscle is "pinned" when its range is narrower than `pinned_fraction` times the larger of
//    its midpoint and the uniform level a_bar; otherwise "not determined";
//  - the regularised estimate: min ||A a - t||^2 + lambda ||a - a_bar 1||^2 over a >= 0, with A,
//    t the fit's matrix and target (in b = a^2 under rms), a_bar the best uniform input
//    (a = a_bar 1, by least squares, clipped at 0) and lambda = `regularisation` times the mean
//    squared column norm of A (both stated in the report).
// A time series first goes through Welch's method (response/spectral.hpp): the tremor peak in
// the tremor band (4-12 Hz), the amplitude per DOF in peak +- `band_half_width_hz`, and, under
// given, the phase of each DOF relative to the series' first DOF from the cross spectra at the
// peak's bin.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/problem/intervention_problem.hpp"
#include "tremor/problem/measurement.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace tremor {

struct FitInputOptions {
  double regularisation = 0.01;     ///< lambda relative to the mean squared column norm of A
  double pinned_fraction = 0.2;     ///< range width / max(midpoint, a_bar) at or below which a muscle is pinned
  double band_half_width_hz = 1.0;  ///< time series: the band amplitude's half width about the peak
  double segment_s = 4.0;           ///< time series: Welch segment length (clipped to the record)
  int rotation_scan_points = 360;   ///< given: the common rotation's scan
  /// Overrides of the measurement's own settings (the command line's --phases and --tolerance).
  std::optional<PhaseAssumption> phases;
  std::optional<double> tolerance_rad;
};

/// The spectral estimate of a time series.
struct SeriesSpectrum {
  double sample_rate_hz = 0, duration_s = 0, segment_s = 0, resolution_hz = 0;
  int samples = 0, segments = 0;
  double peak_hz = 0;               ///< the refined peak (the fit's frequency)
  double band_low_hz = 0, band_high_hz = 0;
  std::string reference_dof;        ///< the phases' reference (the series' first DOF)
  std::vector<double> frequencies_hz;  ///< the bins up to 20 Hz (or Nyquist)
  Eigen::MatrixXd psd_rad2_per_hz;     ///< bins x DOF
};

struct MuscleEstimate {
  std::string name;
  double best = 0;         ///< the best fit's a_k (a.u.)
  double regularised = 0;  ///< a.u.
  double lower = 0, upper = 0;  ///< the range (a.u.); upper is infinity when unbounded
  bool pinned = false;
};

struct FitInputResult {
  std::string measurement_name, measurement_path, description, model_name, model_path;
  bool closed_loop = false;
  PhaseAssumption phases = PhaseAssumption::sum;
  double frequency_hz = 0;
  std::vector<std::string> dofs;         ///< measured DOF, in the measurement's order
  std::vector<std::string> unmeasured_dofs;  ///< the model's others (not fitted)
  Eigen::VectorXd measured_rad;          ///< amplitudes
  Eigen::VectorXd measured_phase_rad;    ///< relative phases (given), else empty
  std::string reference_dof;             ///< of the phases
  Eigen::VectorXd input_phase_rad;       ///< phi_k per muscle (given), else empty
  Eigen::MatrixXd gain_rad_per_au;       ///< |Y|: measured DOF x muscles
  Eigen::VectorXd best_fit_rad;          ///< the model's amplitude at each measured DOF, best fit
  Eigen::VectorXd regularised_fit_rad;   ///< the same for the regularised estimate
  Eigen::VectorXd residual_rad;          ///< best fit: |model residual| per DOF (the complex modulus under given)
  Eigen::VectorXd regularised_residual_rad;
  double max_residual_rad = 0;           ///< r_max
  double rms_residual_rad = 0;
  double tolerance_rad = 0;
  bool tolerance_is_default = false;     ///< 2% of the largest measured amplitude
  double band_rad = 0;                   ///< beta = r_max + tolerance
  double rotation_rad = 0;               ///< given: the best common rotation rho
  double uniform_level = 0;              ///< a_bar (a.u.)
  double regularisation = 0;             ///< relative
  double lambda = 0;                     ///< absolute (in the squared units of A's columns)
  int linear_programs = 0;
  double pinned_fraction = 0;
  std::vector<MuscleEstimate> muscles;
  std::optional<SeriesSpectrum> spectrum;

  Eigen::VectorXd best() const;         ///< per muscle (a.u.)
  Eigen::VectorXd regularised() const;  ///< per muscle (a.u.)
};

/// Fits a measurement on a model (its loop as the model says). Throws InputError (naming the
/// measurement file) for a measurement the model cannot fit: a series too short or too coarse for
/// the tremor band, or a DOF the model does not have.
FitInputResult fit_input(const LimbModel& model, const std::string& model_path, const TremorMeasurement& measurement,
                         const FitInputOptions& options = {});

/// The model amplitudes (rad) at the measured DOF of a result under its assumption for an input
/// `a` (a.u.), for checks: the route of the objectives layer for sum and rms, and the given-phase
/// phasor sum with the result's rotation and input phases.
Eigen::VectorXd fitted_amplitudes(const FitInputResult& result, const LimbModel& model, const Eigen::VectorXd& a);

/// An intervention problem whose objective names a measurement (objective.input.measurement):
/// fits it on the problem's model as the problem runs it (its loop closed when the problem says
/// so) and replaces the objective's input amplitudes by the regularised estimate (and, under the
/// given assumption without the problem's own phases, the input phases by the measurement's).
/// Returns the fit; nothing changes (and nullopt) without a measurement. Throws InputError when
/// the estimate is zero in every muscle.
std::optional<FitInputResult> apply_measured_input(InterventionProblem& problem);

}  // namespace tremor
