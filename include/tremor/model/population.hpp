// Virtual populations: subjects that differ from a nominal limb in the parameters that vary between
// people and between studies, drawn reproducibly from stated distributions.
//
// A subject is one of the given postures (drawn uniformly) with
//   t1, t2              uniform over a stated range (s), the same for every muscle of the subject
//                       (absent: the posture's own values);
//   I, D, K             each multiplied by one log-normal factor exp(sd z) (median 1);
//   peak forces         each muscle's multiplied by its own log-normal factor;
//   segment lengths     each of the three multiplied by 1 + sd z (normal; a length that is not
//                       positive, or a model validate() refuses, is an unphysical draw); the hand
//                       Jacobian's linear rows are rebuilt from its axes and the new lengths;
//   input pattern       each muscle's input amplitude multiplied by its own log-normal factor
//                       (sd 0: the problem's pattern, uniform or given, for everyone).
// z are standard normal deviates. Draws are made from std::mt19937_64, whose output is fixed by the
// standard, with uniforms from its top 53 bits and normals by Box-Muller written here (the
// standard library's distributions differ between implementations), so a seed gives the same
// subjects on every platform (up to the last bits of log, cos and sqrt). Subject k has its own
// stream (the seed mixed with k), so the first subjects of a population do not depend on its size.
// A draw refused as unphysical is redrawn from the same stream, and counted.
#pragma once

#include "tremor/model/limb_model.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace tremor {

/// A closed interval [low, high] of a uniform draw.
struct UniformRange {
  double low = 0, high = 0;
};

/// The distributions of a population (spreads are standard deviations: of the logarithm for
/// log-normal factors, relative for the segment lengths). Zero spread: the posture's own value.
struct PopulationSpec {
  std::size_t subjects = 1000;
  std::uint64_t seed = 1;
  std::optional<UniformRange> t1_s, t2_s;
  double inertia_log_sd = 0, damping_log_sd = 0, stiffness_log_sd = 0;
  double peak_force_log_sd = 0;
  double segment_length_sd = 0;
  double input_log_sd = 0;
  /// Draws refused in a row for one subject before the sampler gives up (ModelError).
  int max_redraws_per_subject = 1000;
};

/// What makes one subject differ from its posture. NaN t1/t2: the posture's own.
struct SubjectParameters {
  std::size_t posture = 0;
  double t1_s = std::numeric_limits<double>::quiet_NaN(), t2_s = std::numeric_limits<double>::quiet_NaN();
  double inertia_scale = 1, damping_scale = 1, stiffness_scale = 1;
  Eigen::VectorXd peak_force_scale;  ///< m factors
  Eigen::Vector3d length_scale{1, 1, 1};  ///< upper arm, forearm, wrist to hand
  Eigen::VectorXd input_scale;       ///< m factors on the input amplitudes
};

/// The posture with a subject's parameters, validated: throws ModelError when the result is
/// unphysical (a non-positive segment length among them). Length factors other than 1 need the
/// posture's segment lengths and hand Jacobian (std::invalid_argument otherwise). A pure function.
LimbModel perturbed_model(const LimbModel& posture, const SubjectParameters& parameters);

struct Subject {
  SubjectParameters parameters;
  LimbModel model;
};

struct PopulationSample {
  std::vector<Subject> subjects;
  std::size_t redraws = 0;                 ///< draws refused as unphysical, over all subjects
  std::vector<std::string> redraw_reasons; ///< the first few refusals, for the report
};

/// Draws spec.subjects subjects from the postures (all with the same DOF and muscles). `accept`,
/// when given, may refuse a validated model (a closed loop's stability, say); a refused draw is
/// redrawn and counted like an unphysical one. Throws ModelError when one subject is refused
/// spec.max_redraws_per_subject times in a row, std::invalid_argument for no postures.
PopulationSample sample_population(const PopulationSpec& spec, const std::vector<const LimbModel*>& postures,
                                   const std::function<bool(const LimbModel&)>& accept = {});

/// The portable draws behind sample_population (exposed for tests).
double unit_uniform(std::uint64_t bits);  ///< [0, 1) from the top 53 bits
class PortableNormal {
 public:
  explicit PortableNormal(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return unit_uniform(engine_()); }  ///< [0, 1)
  double normal();  ///< standard normal (Box-Muller, the cosine branch; two uniforms per deviate)

 private:
  std::mt19937_64 engine_;
};

}  // namespace tremor
