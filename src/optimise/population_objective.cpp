#include "tremor/optimise/population_objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tremor {

std::string to_string(RobustMeasure measure) {
  switch (measure) {
    case RobustMeasure::mean: return "mean";
    case RobustMeasure::cvar: return "cvar";
    case RobustMeasure::worst: return "worst";
  }
  return "?";
}

namespace {

double logistic(double u) { return u >= 0 ? 1.0 / (1.0 + std::exp(-u)) : std::exp(u) / (1.0 + std::exp(u)); }
double softplus(double u) { return std::max(u, 0.0) + std::log1p(std::exp(-std::abs(u))); }

}  // namespace

RobustValue combine_robust(const Eigen::VectorXd& v, const RobustSpec& spec) {
  if (v.size() == 0) throw std::invalid_argument("combine_robust: no values");
  const auto n = static_cast<double>(v.size());
  RobustValue out;
  out.threshold = std::nan("");
  out.weights = Eigen::VectorXd::Zero(v.size());
  switch (spec.measure) {
    case RobustMeasure::mean:
      out.value = v.mean();
      out.weights.setConstant(1.0 / n);
      return out;
    case RobustMeasure::worst: {
      Eigen::Index k = 0;
      out.value = v.maxCoeff(&k);
      out.weights(k) = 1.0;
      return out;
    }
    case RobustMeasure::cvar: break;
  }
  if (!(spec.level > 0 && spec.level < 1)) throw std::invalid_argument("combine_robust: CVaR level outside (0, 1)");
  if (!(spec.smoothing > 0)) throw std::invalid_argument("combine_robust: smoothing must be positive");
  const double eps = spec.smoothing, tail = (1.0 - spec.level) * n;
  auto mass = [&](double t) {
    double s = 0;
    for (Eigen::Index i = 0; i < v.size(); ++i) s += logistic((v(i) - t) / eps);
    return s;
  };
  // mass(t) falls from n to 0 as t rises; the bracket holds the root (mass > tail at lo, < at hi).
  double lo = v.minCoeff() - 60 * eps, hi = v.maxCoeff() + 60 * eps;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo) + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (mass(mid) > tail ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  double sum = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double u = (v(i) - t) / eps;
    sum += eps * softplus(u);
    out.weights(i) = logistic(u) / tail;
  }
  // The smoothing's excess for equal values (see the header), removed.
  const double a = std::log((1.0 - spec.level) / spec.level);
  const double excess = eps * (softplus(a) / (1.0 - spec.level) - a);
  out.value = t + sum / tail - excess;
  out.threshold = t;
  return out;
}

PopulationEvaluator::PopulationEvaluator(const std::vector<const LimbModel*>& subjects, const std::vector<TremorObjectiveSpec>& objectives,
                                         const Design& design, const Eigen::VectorXd& baselines, RobustSpec robust)
    : baselines_(baselines), robust_(robust) {
  if (subjects.empty() || subjects.size() != objectives.size() || static_cast<Eigen::Index>(subjects.size()) != baselines.size())
    throw std::invalid_argument("PopulationEvaluator: one objective and one baseline per subject expected");
  if (!(baselines.array() > 0).all()) throw std::invalid_argument("PopulationEvaluator: baselines must be positive");
  evaluators_.reserve(subjects.size());
  for (std::size_t s = 0; s < subjects.size(); ++s) evaluators_.emplace_back(DesignMap(*subjects[s], design), objectives[s]);
}

Eigen::VectorXd PopulationEvaluator::ratios(const Eigen::VectorXd& x, Eigen::MatrixXd* gradients) const {
  const auto n = static_cast<Eigen::Index>(evaluators_.size());
  Eigen::VectorXd r(n), g;
  if (gradients) gradients->resize(x.size(), n);
  for (Eigen::Index s = 0; s < n; ++s) {
    r(s) = evaluators_[static_cast<std::size_t>(s)].objective(x, gradients ? &g : nullptr) / baselines_(s);
    if (gradients) gradients->col(s) = g / baselines_(s);
  }
  return r;
}

double PopulationEvaluator::objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  Eigen::MatrixXd g;
  const Eigen::VectorXd r = ratios(x, gradient ? &g : nullptr);
  const RobustValue c = combine_robust(r, robust_);
  if (gradient) *gradient = g * c.weights;
  return c.value;
}

}  // namespace tremor
