// Robust objectives over a population of subjects: the mean, the conditional value at risk at a
// level beta (the mean of the worst 1 - beta share, smoothed), or the worst, of each subject's
// objective relative to its own baseline, r_s(x) = J_s(x) / J_s(no intervention). Relative values
// make subjects whose tremor differs in size count alike; r < 1 is a reduction.
//
// CVaR by the Rockafellar-Uryasev form, CVaR_beta(r) = min_t t + sum_s (r_s - t)_+ / ((1 - beta) N),
// with the positive part replaced by the softplus eps log(1 + exp(u / eps)) (eps = `smoothing`,
// in the units of r: a share of each subject's baseline). The minimising t solves
// sum_s sigma((r_s - t) / eps) = (1 - beta) N (sigma the logistic function), found by bisection; the
// value is then smooth in r with dCVaR/dr_s = sigma((r_s - t) / eps) / ((1 - beta) N) (the envelope
// theorem: the derivative in t vanishes there), weights that sum to 1. The smoothed form exceeds
// the exact CVaR by between 0 and eps log 2 / (1 - beta); for N equal values it exceeds them by
// exactly eps c, c = softplus(a) / (1 - beta) - a with a = logit(1 - beta), and eps c is subtracted
// (a constant: the gradient and every ranking are unchanged) so that equal values combine to
// themselves (no intervention: exactly 1). The value returned thus lies within
// [CVaR - eps c, CVaR + eps (log 2 / (1 - beta) - c)].
// The worst is the largest r_s, with the gradient of that subject (the postures' convention); the
// mean has weights 1 / N.
#pragma once

#include "tremor/interventions/intervention.hpp"
#include "tremor/objectives/tremor_objective.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tremor {

enum class RobustMeasure { mean, cvar, worst };
std::string to_string(RobustMeasure measure);  ///< "mean", "cvar", "worst"

struct RobustSpec {
  RobustMeasure measure = RobustMeasure::cvar;
  double level = 0.9;        ///< beta of CVaR, in (0, 1)
  double smoothing = 1e-3;   ///< eps of the softplus, in units of r
};

/// A combined value and its derivative with respect to each subject's value.
struct RobustValue {
  double value = 0;
  Eigen::VectorXd weights;  ///< d value / d values_s
  double threshold = 0;     ///< CVaR: the minimising t (the smoothed value at risk); else NaN
};

/// Combines `values` (one per subject, at least one). Throws std::invalid_argument for no
/// values, a level outside (0, 1) or a non-positive smoothing.
RobustValue combine_robust(const Eigen::VectorXd& values, const RobustSpec& spec);

/// The robust objective of one design over a population: one DesignEvaluator (objective only)
/// per subject, each with the subject's own objective (its input pattern).
class PopulationEvaluator {
 public:
  /// `baselines`: each subject's objective without intervention (positive).
  PopulationEvaluator(const std::vector<const LimbModel*>& subjects, const std::vector<TremorObjectiveSpec>& objectives,
                      const Design& design, const Eigen::VectorXd& baselines, RobustSpec robust);
  /// r_s(x) for every subject, and their gradients as columns (n x N) on request.
  Eigen::VectorXd ratios(const Eigen::VectorXd& x, Eigen::MatrixXd* gradients = nullptr) const;
  /// The robust combination of the ratios, with its gradient on request.
  double objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) const;
  std::size_t size() const { return evaluators_.size(); }

 private:
  std::vector<DesignEvaluator> evaluators_;
  Eigen::VectorXd baselines_;
  RobustSpec robust_;
};

}  // namespace tremor
