// Tremor objectives and the constraints a designer needs, with analytic gradients.
//
// Tremor at output r and frequency w combines the muscles' components Y_rk = (P G(jw))_rk u_k:
//   sum    T_r = sum_k |Y_rk| a_k                 (phases aligned: the paper's worst case)
//   rms    T_r = sqrt(sum_k |Y_rk|^2 a_k^2)       (independent random phases)
//   given  T_r = |sum_k Y_rk a_k exp(j phi_k)|     (input phases supplied)
// with P the output map (the identity over the DOF, or 1000 Jv for hand displacement in mm) and
// a_k the input amplitudes. The hand is one output whose Y_k is a complex 3-vector (x, y, z), and
// |Y_k| is its Euclidean norm sqrt(sum_axes |Y_ak|^2) (under rms and given likewise the norm of
// the vector): rotating the frame of the hand Jacobian changes nothing. The objective at w is J(w) = sum_r w_r T_r(w), aggregated over
// frequency. Gradients follow dG = -Z^-1 dZ G for impedance changes (one adjoint solve per
// frequency, Z being complex symmetric) and dG = G_unit dC for gain changes.
#pragma once

#include "tremor/interventions/intervention.hpp"
#include "tremor/model/defaults.hpp"
#include "tremor/model/limb_model.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/stability.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace tremor {

enum class PhaseAssumption { sum, rms, given };
PhaseAssumption parse_phase_assumption(const std::string& name);
std::string to_string(PhaseAssumption p);

/// How the objective combines frequencies (all weights normalised to sum to 1):
///  single      one frequency
///  mean        the mean over a grid
///  weighted    a tremor spectrum: weights per grid frequency
///  max         the largest J(w) over a grid (not smooth: its gradient is that of the argmax)
///  smooth_max  the weighted power mean (sum_f q_f J_f^p)^(1/p), p >= 1: smooth, between the mean
///              (p = 1) and the max (p -> infinity); with uniform weights it lies between
///              N^(-1/p) times the max and the max (for p = 8 and N = 33: 0.65 of it at worst, when
///              one frequency dominates) and is differentiable everywhere.
///  band_power  the band power: the mean of J(w)^2 over a grid (weighted by frequency_weights when
///              given), what device studies report as a reduction of the tremor's power spectral
///              density; in the squared unit of J.
enum class FrequencyAggregation { single, mean, weighted, max, smooth_max, band_power };
FrequencyAggregation parse_frequency_aggregation(const std::string& name);
std::string to_string(FrequencyAggregation a);

struct TremorObjectiveSpec {
  PhaseAssumption phases = PhaseAssumption::sum;
  Eigen::VectorXd input_amplitude;  ///< m amplitudes a_k (a.u.); empty = uniform 1
  Eigen::VectorXd input_phase_rad;  ///< m phases, for PhaseAssumption::given
  bool hand_output = false;         ///< one output, the hand's displacement (mm, frame-independent), instead of the DOF
  Eigen::VectorXd output_weights;   ///< one weight per output (DOF, or the hand); empty = distal DOF / 1 for the hand
  std::vector<std::string> output_names;  ///< filled by resolve()
  FrequencyAggregation aggregation = FrequencyAggregation::mean;
  /// Default: the tremor band every defaults::objective_band_step_hz (4, 5, ..., 12 Hz).
  std::vector<double> frequencies_hz =
      frequency_grid(defaults::tremor_band_low_hz, defaults::tremor_band_high_hz, defaults::objective_band_step_hz);
  std::vector<double> frequency_weights;  ///< for weighted; normalised
  double smooth_max_power = 8.0;
};

/// Voluntary movement: the driving-point response |G3_ii(jw)| (torque at DOF i to its own
/// displacement) at each DOF and voluntary frequency may fall by at most `max_loss` relative to
/// the base model: (1 - max_loss) |G3_ii(base)| - |G3_ii(x)| <= 0.
struct VoluntaryConstraint {
  std::vector<double> frequencies_hz{0.5, 1.0, 1.5, 2.0};
  double max_loss = 0.2;
};

struct ConstraintSpec {
  std::optional<VoluntaryConstraint> voluntary;
  std::optional<double> max_added_mass_kg;
  std::optional<double> max_weakness_n;
  /// Tuned absorbers' stroke: the amplitude of each absorber's motion relative to its attachment at
  /// each objective frequency, under the objective's input and phases: at most this many mm
  /// (translational absorbers) or degrees (rotational ones).
  std::optional<double> max_stroke_mm;
  std::optional<double> max_stroke_deg;
  /// Closed loop only: the loop with the design keeps a spindle-gain margin of at least this
  /// factor times the model's kP: c = factor kP / margin(x) - 1 <= 0, the margin that of the
  /// base model's first locus crossing, followed as the design changes (follow_crossing() of
  /// stability.hpp; its gradient by central differences). The studies check the final design's
  /// whole margin (spindle_margin()) afterwards.
  std::optional<double> min_reflex_margin;
  /// The one feasibility tolerance, in each constraint's own units: c(x) <= tolerance is met, and
  /// |c(x)| <= tolerance is active (at its limit). The optimisers are given the same value.
  double tolerance = defaults::constraint_tolerance;
};

/// Where a constraint value c stands against the tolerance t: satisfied (c < -t), active
/// (|c| <= t: at the limit, which an optimum often is) or violated (c > t).
enum class ConstraintState { satisfied, active, violated };
ConstraintState constraint_state(double value, double tolerance);
std::string to_string(ConstraintState state);
/// No value above the tolerance (true for no constraints).
bool within_tolerance(const Eigen::VectorXd& values, double tolerance);

/// Constraint values c(x) <= 0 with names, and (on request) their Jacobian (rows = constraints).
struct ConstraintValues {
  std::vector<std::string> names;
  Eigen::VectorXd values;
  Eigen::MatrixXd jacobian;
};

/// Fills output names and default weights for a model; throws std::invalid_argument on size
/// mismatches or a hand output without a Jacobian.
TremorObjectiveSpec resolve(const TremorObjectiveSpec& spec, const LimbModel& model);
/// The objective's input, phases and frequencies, measured at every DOF with weight 1 (what the
/// reports show per DOF, whatever the objective's own outputs). Resolved.
TremorObjectiveSpec tremor_at_every_dof(const TremorObjectiveSpec& spec, const LimbModel& model);
/// The same measured at the hand (one output, mm, weight 1); the model needs a hand Jacobian.
TremorObjectiveSpec tremor_at_hand(const TremorObjectiveSpec& spec, const LimbModel& model);

/// Tremor per output (rows) at each frequency (columns) of a model, for reports and sweeps.
Eigen::MatrixXd tremor_per_output(const LimbModel& model, const TremorObjectiveSpec& resolved_spec,
                                  const std::vector<double>& frequencies_hz);
/// The same for a design at x (apply(x), not validated), its tuned absorbers included.
Eigen::MatrixXd tremor_per_output(const DesignMap& map, const Eigen::VectorXd& x, const TremorObjectiveSpec& resolved_spec,
                                  const std::vector<double>& frequencies_hz);
/// Each tuned absorber's stroke (rows, mm or degrees: AbsorberSite::rotational) at each frequency
/// (columns): |(z - y) / y| times the tremor of its coordinate y under the spec's input and phases.
Eigen::MatrixXd absorber_strokes(const DesignMap& map, const Eigen::VectorXd& x, const TremorObjectiveSpec& resolved_spec,
                                 const std::vector<double>& frequencies_hz);

/// Aggregates per-frequency objective values J_f (and gradients, columns) over frequency.
double aggregate_frequencies(const TremorObjectiveSpec& spec, const Eigen::VectorXd& per_frequency,
                             const Eigen::MatrixXd* per_frequency_gradient, Eigen::VectorXd* gradient);

/// Objective and constraints of a design on one base model.
class DesignEvaluator {
 public:
  /// `reflex_crossing`: the first locus crossing a reflex-margin constraint follows (none: the
  /// crossing of the loop at the design's initial values, found here).
  DesignEvaluator(DesignMap map, TremorObjectiveSpec spec, ConstraintSpec constraints = {},
                  std::optional<LocusCrossing> reflex_crossing = std::nullopt);

  const DesignMap& map() const { return map_; }
  const TremorObjectiveSpec& spec() const { return spec_; }
  const ConstraintSpec& constraint_spec() const { return constraints_; }

  /// J(x), with dJ/dx when gradient is non-null. Throws DesignError for an unphysical x.
  double objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) const;
  /// J(w) at each objective frequency, and its gradient columns on request.
  Eigen::VectorXd objective_per_frequency(const Eigen::VectorXd& x, Eigen::MatrixXd* gradient = nullptr) const;
  /// c(x) with the constraints' names, and the Jacobian on request (for reports and tests).
  ConstraintValues constraints(const Eigen::VectorXd& x, bool with_jacobian = false) const;
  /// c(x) into `values` (constraint_count() rows) and, when non-null, the Jacobian into
  /// `jacobian` (resized): the optimisers' path, without names.
  void constraints(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> values, Eigen::MatrixXd* jacobian) const;
  Eigen::Index constraint_count() const { return static_cast<Eigen::Index>(constraint_names_.size()); }
  /// The constraints' names, in the order of their values.
  const std::vector<std::string>& constraint_names() const { return constraint_names_; }

 private:
  DesignMap map_;
  TremorObjectiveSpec spec_;
  ConstraintSpec constraints_;
  Eigen::MatrixXd output_map_;             ///< P: outputs x n
  Eigen::MatrixXd base_voluntary_;         ///< n x voluntary frequencies: |G3_ii(base)|
  struct StrokeRow {
    std::size_t absorber = 0;   ///< index into map_.absorbers()
    std::size_t frequency = 0;  ///< index into spec_.frequencies_hz
    double bound = 0, scale = 0;  ///< mm or degrees, and the factor from m or rad
  };
  std::vector<StrokeRow> stroke_rows_;  ///< after the voluntary, mass and weakness constraints
  /// The base model's first locus crossing, for the reflex-margin constraint (the last row).
  std::optional<LocusCrossing> base_crossing_;
  /// The loop at x as its stability is judged: apply(x), or with absorbers augmented_model(x).
  LimbModel loop_model(const Eigen::VectorXd& x) const;
  double margin_constraint(const Eigen::VectorXd& x) const;
  std::vector<std::string> constraint_names_;
};

}  // namespace tremor
