// The defaults that several layers share, each defined once: which DOF count as distal, the
// physiological tremor band, and the grids that sample it. A layer that needs one of these
// includes this header instead of writing the number again.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <string>
#include <vector>

namespace tremor::defaults {

/// The distal DOF of the upper-limb model (forearm pronation-supination, wrist flexion-extension,
/// wrist radial-ulnar deviation): where tremor is largest and most disabling (principle 4).
inline const std::vector<std::string>& distal_dofs() {
  static const std::vector<std::string> names{"FPS", "WFE", "WRUD"};
  return names;
}

/// The forearm muscles of the 15-muscle model (principle 4's share of tremor from the forearm).
inline const std::vector<std::string>& forearm_muscles() {
  static const std::vector<std::string> names{"BRD", "PT", "FCR", "FCU", "ECR", "ECU"};
  return names;
}

/// Weight 1 on each distal DOF among `dof_names` and 0 elsewhere; all ones if the model has none
/// of them (a model of another limb: every DOF counts).
inline Eigen::VectorXd distal_dof_weights(const std::vector<std::string>& dof_names) {
  const auto n = static_cast<Eigen::Index>(dof_names.size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (const auto& d : distal_dofs())
    for (Eigen::Index i = 0; i < n; ++i)
      if (dof_names[static_cast<std::size_t>(i)] == d) w(i) = 1.0;
  if (w.sum() == 0) w.setOnes();
  return w;
}

/// Feasibility tolerance of a problem's constraints (in their own units: rad/(N m), kg, N) unless
/// the problem gives one: tight enough that the tolerance never decides a design, loose enough
/// for the optimisers' round-off at an active constraint.
constexpr double constraint_tolerance = 1e-9;

/// Most placements one search may optimise (each costs several optimiser runs and its result is
/// kept): a search beyond it is refused before it starts, with its count. Toxin in up to 3 of the
/// 15 muscles is 575 placements, up to 5 is 4943; all 15 at once would be 32767.
constexpr double max_placements = 5000;

/// The band of pathological tremor that the paper studies (Hz).
constexpr double tremor_band_low_hz = 4.0;
constexpr double tremor_band_high_hz = 12.0;
/// Step of the band in the analyses and in the reports' spectra: fine enough to show a
/// resonance's shape (33 points over 4-12 Hz).
constexpr double report_band_step_hz = 0.25;
/// Step of the band where every point costs a full set of evaluations (the sweep's 5-D grid of
/// ratios, and the `response` command's table): 17 points over 4-12 Hz.
constexpr double coarse_band_step_hz = 0.5;
/// Step of a band given in a problem file without one.
constexpr double problem_band_step_hz = 0.5;
/// Step of the objective's default frequencies (4, 5, ..., 12 Hz): each costs a solve and an
/// adjoint on every evaluation of the optimiser's hot path.
constexpr double objective_band_step_hz = 1.0;

/// Most points a frequency grid may have (a problem file's band or the command line's --band):
/// a band beyond it is refused before any work, since every point costs a solve per model.
constexpr double max_grid_points = 100000;

/// Highest frequency of any grid or evaluation point (Hz): far above every resonance of a limb,
/// and far below where (2 pi f)^2 overflows a double (about 2e153 Hz).
constexpr double max_frequency_hz = 1e6;
/// "1000000 Hz", for a refusal.
inline std::string max_frequency_text() { return std::to_string(static_cast<long long>(max_frequency_hz)) + " Hz"; }

/// Most samples a time record may have (`simulate`, `impulse`, and an analysis problem's
/// time_domain and impulse): duration / step + 1, refused beyond this before any work. A sample
/// of an impulse record holds 7 x 15 numbers, so the limit keeps a record under about 1 GB.
constexpr double max_time_samples = 1000000;

/// Most tremor ratios a sweep may compute: (3 kinds x DOF + a hand mass) x scales x frequencies
/// x measured DOF. Each is a number in sweep.json and a row of a CSV, so the limit keeps the
/// results folder under about a gigabyte; the shipped sweep has 7854.
constexpr double max_sweep_ratios = 10000000;

/// Points of the grid lo, lo + step, ..., hi, counted in floating point so that no extreme step
/// or band overflows an integer (frequency_grid's tolerance of step/1000 included).
inline double grid_point_count(double lo_hz, double hi_hz, double step_hz) {
  return std::floor((hi_hz - lo_hz) / step_hz + 1e-3) + 1.0;
}

/// A count for a refusal: exact up to 1e15, then "about 2e+300", and "more than 1e308" for one
/// that overflowed (a count computed in floating point may be any of these).
inline std::string count_text(double count) {
  if (count < 1e15) return std::to_string(static_cast<long long>(count));
  if (!std::isfinite(count)) return "more than 1e308";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "about %.3g", count);
  return buffer;
}

/// "a band of N frequencies" for a refusal, N counted by grid_point_count.
inline std::string grid_size_text(double points) { return "a band of " + count_text(points) + " frequencies"; }
/// "a band of at most 100000 frequencies".
inline std::string grid_limit_text() { return "a band of at most " + std::to_string(static_cast<long long>(max_grid_points)) + " frequencies"; }

/// Reference frequency of the paper's tables and phasors (Hz).
constexpr double reference_frequency_hz = 8.0;

}  // namespace tremor::defaults
