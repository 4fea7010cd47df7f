// The tremor-propagation study of Corie & Charles (2019), and the torque-input study of Davidson &
// Charles (2017) that it extends: every analysis as a plain result struct, computed from models.
// Reports and figures are drawn from these structs by the report layer.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/input_signals.hpp"
#include "tremor/response/time_domain.hpp"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tremor {

/// The analyses of the study, in report order.
enum class Analysis { time_domain, impulse, magnitude, phasors, magnitude_table, top_contributors, coupling, sensitivity, principles };
std::vector<Analysis> all_analyses();
Analysis parse_analysis(const std::string& name);  ///< throws std::invalid_argument
std::string to_string(Analysis analysis);

/// A named parameter variant (a posture, or a time-constant or impedance change) for sensitivity.
struct NamedModel {
  std::string label;
  LimbModel model;
};

struct StudyOptions {
  std::string name = "study";
  std::string description;
  /// Submodel::full: muscle activity in (Corie & Charles 2019, uniform input = 1 a.u. in every
  /// muscle, i.e. the same fraction of each muscle's peak force); Submodel::impedance: joint
  /// torque in (Davidson & Charles 2017, 1 N m at each DOF).
  Submodel input = Submodel::full;
  double band_low_hz = 4.0, band_high_hz = 12.0, band_step_hz = 0.25;
  double reference_frequency_hz = 8.0;
  std::vector<std::string> distal_dofs{"FPS", "WFE", "WRUD"};
  std::vector<std::string> forearm_muscles{"BRD", "PT", "FCR", "FCU", "ECR", "ECU"};
  std::vector<Analysis> analyses = all_analyses();

  /// Time-domain progression: this input (muscle or DOF name) driven by `time_domain_train`.
  std::string time_domain_input = "TRIlong";
  PulseTrain time_domain_train{PulseShape::triangle, 5.0, 0.110, 1.0, 0.0};
  double time_domain_duration_s = 3.0;
  double time_step_s = 1e-3;
  ImpulseOptions impulse{};

  /// Sensitivity (each list may be empty to skip that part).
  std::vector<std::pair<double, double>> time_constants_s{{0.015, 0.040}, {0.015, 0.080}, {0.030, 0.040}, {0.030, 0.080}};
  std::vector<double> impedance_scales{0.5, 2.0};
  /// Pulse trains for the input-width and input-shape sensitivity run at this frequency, low
  /// enough that the widest pulse (200 ms) fits in one period.
  double pulse_frequency_hz = 5.0;
  std::vector<double> pulse_widths_s{0.050, 0.080, 0.110, 0.140, 0.170, 0.200};
  std::vector<PulseTrain> pulse_shapes{{PulseShape::triangle, 5.0, 0.110, 1.0, 0.0},
                                       {PulseShape::rectangle, 5.0, 0.020, 1.0, 0.0},
                                       {PulseShape::squared_sine, 5.0, 0.110, 1.0, 0.0},
                                       {PulseShape::double_squared_sine, 5.0, 0.110, 1.0, 0.0}};
  int harmonics = 10;                ///< harmonics of a pulse train followed to the output
  std::vector<NamedModel> postures;  ///< extra models for the posture sensitivity
};

// ---- results, one struct per analysis -----------------------------------------------------

struct TimeDomainProgression {
  std::string input;      ///< the driven muscle (or DOF for torque input)
  PulseTrain train;
  Simulation simulation;  ///< activity, force, torque and displacement
  /// Steady-state peak-to-peak displacement per DOF over the last full period (rad).
  Eigen::VectorXd steady_peak_to_peak_rad;
};

struct MagnitudeRatios {
  std::vector<double> frequencies_hz;           ///< the band grid
  std::vector<Eigen::MatrixXd> magnitude;       ///< [frequency] n x inputs
  Eigen::MatrixXd resonance_hz;                 ///< n x inputs, peak of each curve (0: at 0 Hz)
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> decreasing;  ///< curve falls monotonically across the band
  double decreasing_in_band_fraction = 0;
  double resonance_below_band_fraction = 0;     ///< fraction of curves whose peak lies below the band
};

struct Phasors {
  double frequency_hz = 0;
  Eigen::MatrixXcd value;  ///< n x inputs, G(j w_ref) for unit input
};

struct MagnitudeTable {
  double frequency_hz = 0;
  Eigen::MatrixXd magnitude;      ///< n x inputs at the reference frequency
  Eigen::VectorXd row_mean;       ///< mean over inputs for each DOF: where tremor goes
  Eigen::VectorXd column_mean;    ///< mean over DOF for each input: where it comes from
  Eigen::VectorXd row_sum;        ///< summed magnitude per DOF (uniform input, phases aligned)
  double distal_dof_share = 0;    ///< share of the summed magnitudes carried by the distal DOF
  double forearm_muscle_share = 0;  ///< share contributed by the forearm muscles (full input only)
};

struct TopContributors {
  std::vector<double> frequencies_hz;
  std::vector<std::vector<std::string>> top_dof_per_input;   ///< [frequency][input]
  std::vector<std::vector<std::string>> top_input_per_dof;   ///< [frequency][dof]
};

/// Default model against (a) I diagonalised (coupling by geometry only) and (b) M made
/// quasi-diagonal (largest |moment arm| per muscle kept: coupling by inertia only). For torque
/// input, (b) is D and K diagonalised instead (inertial coupling only).
struct CouplingAnalysis {
  std::string geometry_only_label, inertia_only_label;
  double frequency_hz = 0;
  Eigen::MatrixXd default_magnitude;     ///< n x inputs at the reference frequency
  Eigen::MatrixXd geometry_only;         ///< (a)
  Eigen::MatrixXd inertia_only;          ///< (b)
  /// Pairs (all n x inputs) where the inertia-only model carries more tremor than the
  /// geometry-only one, as a fraction, and the median of inertia_only / geometry_only over pairs
  /// where both are non-zero; at the reference frequency and over every band frequency.
  double inertia_dominant_fraction = 0;
  double median_ratio = 0;
  double inertia_dominant_fraction_band = 0;
  double median_ratio_band = 0;
  /// The same restricted to spread pairs (a DOF other than the muscle's own largest moment arm).
  double inertia_dominant_fraction_spread = 0;
  double median_ratio_spread = 0;
  /// Median relative change of |G| when D and K are diagonalised, and when the excitation
  /// time constants change (principle 2's "little" and "not at all").
  double damping_stiffness_coupling_median_change = 0;
};

struct VariantSummary {
  std::string label;
  Eigen::VectorXd summed_magnitude;  ///< per DOF at the reference frequency (rad, uniform input)
  std::vector<std::string> dof_ranking;  ///< DOF names, largest summed magnitude first
  double distal_dof_share = 0;
};

struct PulseInputSummary {
  std::string label;
  PulseTrain train;
  Eigen::VectorXcd input_harmonics;       ///< complex Fourier coefficient of harmonics 1..H (a.u.)
  Eigen::VectorXd fundamental_summed;     ///< per DOF: sum_k |G_ik(f)| |a_1| (rad)
  Eigen::VectorXd harmonic_ratio;         ///< per DOF: rms of harmonics 2..H over the fundamental, at the output
  Eigen::VectorXd input_harmonic_ratio;   ///< the same ratio at the input (scalar, repeated per DOF)
  std::vector<std::string> dof_ranking;
};

struct Sensitivity {
  std::vector<VariantSummary> baseline;       ///< one entry: the default model
  std::vector<VariantSummary> time_constants;
  std::vector<VariantSummary> impedance;      ///< I, D, K scaled one at a time
  std::vector<VariantSummary> postures;
  std::vector<PulseInputSummary> pulse_widths;
  std::vector<PulseInputSummary> pulse_shapes;
};

struct PrincipleCheck {
  int id = 0;
  std::string statement;
  bool holds = false;
  std::string evidence;  ///< the numbers that decide it, in words
};

struct StudyResult {
  StudyOptions options;
  std::string model_name;
  std::vector<std::string> dofs, inputs;  ///< inputs: muscle names, or DOF names for torque input
  std::optional<TimeDomainProgression> time_domain;
  std::optional<ImpulseResponses> impulse;
  std::optional<MagnitudeRatios> magnitude;
  std::optional<Phasors> phasors;
  std::optional<MagnitudeTable> table;
  std::optional<TopContributors> top;
  std::optional<CouplingAnalysis> coupling;
  std::optional<Sensitivity> sensitivity;
  std::vector<PrincipleCheck> principles;
};

/// Runs the chosen analyses. `progress`, if given, is called with a short line per analysis.
StudyResult run_study(const LimbModel& model, const StudyOptions& options,
                      const std::function<void(const std::string&)>& progress = {});

// ---- building blocks, public for tests ---------------------------------------------------

/// The model with I replaced by its diagonal.
LimbModel with_diagonal_inertia(const LimbModel& model);
/// The model with D and K replaced by their diagonals.
LimbModel with_diagonal_damping_stiffness(const LimbModel& model);
/// The model with each muscle's column of M reduced to its largest |moment arm|.
LimbModel with_quasi_diagonal_moment_arms(const LimbModel& model);
/// Index of the DOF of each input's largest |moment arm| (identity for torque input).
std::vector<Eigen::Index> primary_dof(const LimbModel& model, Submodel input);
/// Complex Fourier coefficients c_h (h = 1..H) of one period: a(t) = c_0 + sum_h 2 Re(c_h e^{j h w t}).
/// The amplitude of harmonic h is 2 |c_h|.
Eigen::VectorXcd pulse_harmonics(const PulseTrain& train, int harmonics, int samples_per_period = 8192);
/// Summary of a model variant at the reference frequency for uniform input.
VariantSummary summarise_variant(const std::string& label, const LimbModel& model, Submodel input,
                                 double frequency_hz, const std::vector<std::string>& distal_dofs);
/// n x inputs magnitude at a frequency for the chosen input kind.
Eigen::MatrixXd magnitude_at(const LimbModel& model, Submodel input, double frequency_hz);

}  // namespace tremor
