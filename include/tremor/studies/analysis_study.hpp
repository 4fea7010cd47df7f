// The tremor-propagation study of Corie & Charles (2019), and the torque-input study of Davidson &
// Charles (2017) that it extends: every analysis as a plain result struct, computed from models.
// Reports and figures are drawn from these structs by the report layer.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/problem/analysis_problem.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/input_signals.hpp"
#include "tremor/response/stability.hpp"
#include "tremor/response/time_domain.hpp"
#include "tremor/studies/closed_loop.hpp"
#include "tremor/studies/principles.hpp"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tremor {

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

/// The numbers behind principles 1-4 (thresholds in analysis_study.cpp, next to the checks).
struct PrincipleEvidence {
  // 1. Filtering and mixing.
  double band_low_hz = 0, band_high_hz = 0, reference_hz = 0;
  double summed_magnitude_ratio = 0;  ///< summed |G| at the band's low end over its high end
  double indirect_share = 0;          ///< share of the tremor at the reference in DOF without direct torque
  double torque_tremor_distance = 0;  ///< total-variation distance between torque and tremor distributions
  // 2. Coupling (a copy of the coupling analysis' fractions and medians, kept here because the
  // coupling result itself is dropped when that analysis was not asked for).
  double inertia_dominant_fraction_spread = 0, median_ratio_spread = 0;
  double inertia_dominant_fraction = 0, median_ratio = 0;
  double inertia_dominant_fraction_band = 0, median_ratio_band = 0;
  double damping_stiffness_coupling_median_change = 0;
  /// Largest |off-diagonal| of G1 at the reference frequency over its largest diagonal entry: 0
  /// when excitation-contraction is one filter per muscle and so cannot spread tremor.
  double excitation_offdiagonal_ratio = 0;
  // 3. Narrow spread.
  int narrow_inputs = 0, inputs = 0;  ///< inputs whose two largest DOF carry over half of their tremor
  std::string least_narrow_input;
  double least_narrow_share = 0, even_share = 0;  ///< its share, and 2/n for an even spread
  std::vector<std::pair<std::string, long>> wide_inputs;  ///< inputs reaching > 2 DOF at >= half their largest
  // 4. Proximal to distal.
  double shoulder_mean = 0, elbow_mean = 0, distal_mean = 0;  ///< mean |G| per DOF group at the reference
  double distal_dof_share = 0;
  int all_distal_frequencies = 0, band_frequencies = 0;
};

/// The reflex loop of a model with feedback (Syndergaard et al. 2025): its spindle-gain margin in
/// every posture with tendon organs off and on (exact delays, and Pade approximations beside
/// them), and the open loop against the closed loop at fractions of the margin.
struct ReflexMarginRow {
  std::string label;       ///< the model, or a posture of the sensitivity
  bool tendon_organs = false;
  SpindleMargin margin;    ///< exact delays
  double pade_first = 0, pade_second = 0;  ///< the same with first- and second-order Pade delays
};
struct ReflexScaling {
  double margin_fraction = 0;   ///< kP as a fraction of the margin (0: the open loop)
  double spindle_scale = 0;     ///< kP
  bool tendon_organs = false;
  std::vector<Eigen::MatrixXd> magnitude;  ///< [frequency] n x m, |G| over ReflexAnalysis::frequencies_hz
  Eigen::VectorXd summed_at_reference;     ///< per DOF: sum over muscles of |G| at the reference frequency (rad)
  std::vector<PrincipleCheck> principles;  ///< principles 1-4 on the closed loop (empty for the open loop)
  /// Why they could not be checked: a variant the principles compare with destabilises the loop.
  std::string principles_not_checked;
};
struct ReflexAnalysis {
  /// The largest stable scaling the source's scripts use (posture 1), c_max, beside ours.
  double published_c_max = 0.5648820567630239;
  std::vector<ReflexMarginRow> margins;
  std::vector<double> frequencies_hz;       ///< 0-12 Hz
  std::vector<ReflexScaling> scalings;      ///< 0, 25, 50, 75% of the margin, tendon organs off then on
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
  std::optional<ReflexAnalysis> reflex;
  /// The loop the study ran in (closed_loop.hpp): open unless the problem closed it (the CLI sets it).
  LoopSetting loop;
  std::vector<PrincipleCheck> principles;  ///< 1-4, when the principles analysis was run
  PrincipleEvidence principle_evidence;
};

/// Runs the chosen analyses. `progress`, if given, is called with a short line per analysis.
StudyResult run_study(const LimbModel& model, const StudyOptions& options,
                      const std::function<void(const std::string&)>& progress = {});

// ---- building blocks, public for tests ---------------------------------------------------

/// Index of the DOF of each input's largest |moment arm| (identity for torque input).
std::vector<Eigen::Index> primary_dof(const LimbModel& model, Submodel input);
/// The reflex analysis of a model with feedback (its tendon-organ scale and kP are ignored: both
/// are varied), on `options`' postures too. In analysis_reflex.cpp.
ReflexAnalysis reflex_analysis(const LimbModel& model, const StudyOptions& options);
/// Complex Fourier coefficients c_h (h = 1..H) of one period: a(t) = c_0 + sum_h 2 Re(c_h e^{j h w t}).
/// The amplitude of harmonic h is 2 |c_h|.
Eigen::VectorXcd pulse_harmonics(const PulseTrain& train, int harmonics, int samples_per_period = 8192);

}  // namespace tremor
