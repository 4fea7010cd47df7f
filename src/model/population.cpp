#include "tremor/model/population.hpp"

#include "tremor/model/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace tremor {

double unit_uniform(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

double PortableNormal::normal() {
  // u1 in (0, 1] so that the logarithm is finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

SubjectParameters draw(const PopulationSpec& spec, std::size_t postures, Eigen::Index muscles, PortableNormal& rng) {
  SubjectParameters p;
  // A fixed number of draws in a fixed order, whatever the spreads, so that changing one spread
  // leaves the others' draws as they were.
  p.posture = std::min(postures - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(postures)));
  const double u1 = rng.uniform(), u2 = rng.uniform();
  p.t1_s = spec.t1_s ? spec.t1_s->low + u1 * (spec.t1_s->high - spec.t1_s->low) : std::nan("");
  p.t2_s = spec.t2_s ? spec.t2_s->low + u2 * (spec.t2_s->high - spec.t2_s->low) : std::nan("");
  p.inertia_scale = std::exp(spec.inertia_log_sd * rng.normal());
  p.damping_scale = std::exp(spec.damping_log_sd * rng.normal());
  p.stiffness_scale = std::exp(spec.stiffness_log_sd * rng.normal());
  p.peak_force_scale.resize(muscles);
  for (Eigen::Index k = 0; k < muscles; ++k) p.peak_force_scale(k) = std::exp(spec.peak_force_log_sd * rng.normal());
  for (int k = 0; k < 3; ++k) p.length_scale(k) = 1.0 + spec.segment_length_sd * rng.normal();
  p.input_scale.resize(muscles);
  for (Eigen::Index k = 0; k < muscles; ++k) p.input_scale(k) = std::exp(spec.input_log_sd * rng.normal());
  return p;
}

}  // namespace

LimbModel perturbed_model(const LimbModel& posture, const SubjectParameters& s) {
  LimbModel m = posture;
  m.name = posture.name + " (virtual subject)";
  for (Muscle& muscle : m.muscles) {
    if (std::isfinite(s.t1_s)) muscle.t1_s = s.t1_s;
    if (std::isfinite(s.t2_s)) muscle.t2_s = s.t2_s;
  }
  m.inertia *= s.inertia_scale;
  m.damping *= s.damping_scale;
  m.stiffness *= s.stiffness_scale;
  if (s.peak_force_scale.size() != 0) {
    if (s.peak_force_scale.size() != m.muscle_count()) throw std::invalid_argument("perturbed_model: one peak-force factor per muscle expected");
    for (Eigen::Index k = 0; k < m.muscle_count(); ++k) m.muscles[static_cast<std::size_t>(k)].peak_force_n *= s.peak_force_scale(k);
  }
  if (s.length_scale != Eigen::Vector3d::Ones()) {
    if (!m.segment_lengths || !m.hand_jacobian)
      throw std::invalid_argument("perturbed_model: segment-length factors need the posture's segment lengths and hand Jacobian");
    UpperLimbLengths l = *m.segment_lengths;
    l.upper_arm_m *= s.length_scale(0);
    l.forearm_m *= s.length_scale(1);
    l.wrist_to_hand_m *= s.length_scale(2);
    const std::pair<const char*, double> lengths[] = {{"upper_arm", l.upper_arm_m}, {"forearm", l.forearm_m}, {"wrist_to_hand", l.wrist_to_hand_m}};
    for (const auto& [key, value] : lengths)
      if (!(value > 0)) throw ModelError(std::string("/segment_lengths_m/") + key, "a positive length (m)", number_text(value));
    const Eigen::Matrix3Xd axes = m.hand_jacobian->bottomRows(3);
    m.hand_jacobian = upper_limb_hand_jacobian(axes, l);
    m.segment_lengths = l;
  }
  validate(m);
  return m;
}

PopulationSample sample_population(const PopulationSpec& spec, const std::vector<const LimbModel*>& postures,
                                   const std::function<bool(const LimbModel&)>& accept) {
  if (postures.empty()) throw std::invalid_argument("sample_population: no posture");
  const Eigen::Index muscles = postures.front()->muscle_count();
  PopulationSample out;
  out.subjects.reserve(spec.subjects);
  for (std::size_t k = 0; k < spec.subjects; ++k) {
    PortableNormal rng(splitmix64(spec.seed ^ splitmix64(static_cast<std::uint64_t>(k) + 1)));
    int refused = 0;
    while (true) {
      SubjectParameters p = draw(spec, postures.size(), muscles, rng);
      std::string reason;
      try {
        LimbModel m = perturbed_model(*postures[p.posture], p);
        if (!accept || accept(m)) {
          out.subjects.push_back({std::move(p), std::move(m)});
          break;
        }
        reason = "refused by the acceptance check";
      } catch (const ModelError& e) {
        reason = e.pointer() + ": expected " + e.expected() + ", found " + e.found();
      }
      ++out.redraws;
      if (out.redraw_reasons.size() < 5) out.redraw_reasons.push_back("subject " + std::to_string(k + 1) + ", " + reason);
      if (++refused >= spec.max_redraws_per_subject)
        throw ModelError("/population", "distributions that give physical subjects",
                         std::to_string(refused) + " unphysical draws in a row for subject " + std::to_string(k + 1) + " (last: " + reason + ")");
    }
  }
  return out;
}

}  // namespace tremor
