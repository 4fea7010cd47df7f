#include "tremor/optimise/optimiser.hpp"

#include <limits>
#include <stdexcept>

namespace tremor {

void OptimisationProblem::check() const {
  const Eigen::Index n = start.size();
  if (lower.size() != n || upper.size() != n)
    throw std::invalid_argument("bounds: expected " + std::to_string(n) + " values, got " + std::to_string(lower.size()) + " and " +
                                std::to_string(upper.size()));
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(lower(i) <= upper(i))) throw std::invalid_argument("bounds of variable " + std::to_string(i) + " are reversed");
  if (!objective) throw std::invalid_argument("no objective");
  if (constraint_count > 0 && !constraints) throw std::invalid_argument("constraints announced but not given");
  if (equality_count > 0 && !equalities) throw std::invalid_argument("equality constraints announced but not given");
}

std::string to_string(OptimiserStatus s) {
  switch (s) {
    case OptimiserStatus::converged: return "converged";
    case OptimiserStatus::acceptable: return "acceptable";
    case OptimiserStatus::evaluation_limit: return "evaluation_limit";
    case OptimiserStatus::roundoff_limited: return "roundoff_limited";
    case OptimiserStatus::forced_stop: return "forced_stop";
    case OptimiserStatus::infeasible: return "infeasible";
    case OptimiserStatus::failed: return "failed";
    case OptimiserStatus::invalid_input: return "invalid_input";
  }
  return "?";
}

bool usable(OptimiserStatus s) {
  return s == OptimiserStatus::converged || s == OptimiserStatus::acceptable || s == OptimiserStatus::evaluation_limit ||
         s == OptimiserStatus::roundoff_limited;
}

namespace {

OptimiserResult minimise_with_library(const OptimisationProblem& problem, const OptimiserSpec& spec) {
  if (spec.library == "ipopt") return optimise_detail::minimise_ipopt(problem, spec);
  if (spec.library == "nlopt") return optimise_detail::minimise_nlopt(problem, spec);
  OptimiserResult r;
  r.status = OptimiserStatus::invalid_input;
  r.message = "unknown optimiser library '" + spec.library + "' (expected nlopt or ipopt)";
  r.x = problem.start;
  return r;
}

/// The problem over its free variables only, the fixed ones (lower == upper) held at their value:
/// solvers divide by a bound's width, and a fixed amount is a valid design.
struct ReducedProblem {
  std::vector<Eigen::Index> free;
  Eigen::VectorXd fixed_x;  ///< a full point holding the fixed values

  Eigen::VectorXd full(const Eigen::VectorXd& z) const {
    Eigen::VectorXd x = fixed_x;
    for (std::size_t i = 0; i < free.size(); ++i) x(free[i]) = z(static_cast<Eigen::Index>(i));
    return x;
  }
  Eigen::VectorXd reduce(const Eigen::VectorXd& x) const {
    Eigen::VectorXd z(static_cast<Eigen::Index>(free.size()));
    for (std::size_t i = 0; i < free.size(); ++i) z(static_cast<Eigen::Index>(i)) = x(free[i]);
    return z;
  }
  Eigen::MatrixXd columns(const Eigen::MatrixXd& j) const {
    Eigen::MatrixXd out(j.rows(), static_cast<Eigen::Index>(free.size()));
    for (std::size_t i = 0; i < free.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = j.col(free[i]);
    return out;
  }
  std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&, Eigen::MatrixXd*)> wrap(
      const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&, Eigen::MatrixXd*)>& f) const {
    if (!f) return {};
    return [this, f](const Eigen::VectorXd& z, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian) {
      Eigen::MatrixXd j;
      f(full(z), values, jacobian ? &j : nullptr);
      if (jacobian) *jacobian = columns(j);
    };
  }
};

}  // namespace

OptimiserResult minimise(const OptimisationProblem& problem, const OptimiserSpec& spec) {
  problem.check();
  ReducedProblem reduced;
  reduced.fixed_x = problem.start.cwiseMax(problem.lower).cwiseMin(problem.upper);
  for (Eigen::Index i = 0; i < problem.start.size(); ++i)
    if (problem.lower(i) < problem.upper(i)) reduced.free.push_back(i);
    else reduced.fixed_x(i) = problem.lower(i);
  if (static_cast<Eigen::Index>(reduced.free.size()) == problem.start.size()) return minimise_with_library(problem, spec);
  if (reduced.free.empty()) {  // nothing to optimise: the design is its bounds
    OptimiserResult r;
    r.status = OptimiserStatus::converged;
    r.message = "every amount is fixed by its bounds (lower = upper): evaluated, not optimised";
    r.algorithm = "none";
    r.x = reduced.fixed_x;
    optimise_detail::finish(problem, r);  // f and c at the fixed point (a failure becomes a status)
    r.objective_start = r.objective;
    r.evaluations = 1;
    return r;
  }
  OptimisationProblem small;
  small.lower = reduced.reduce(problem.lower);
  small.upper = reduced.reduce(problem.upper);
  small.start = reduced.reduce(problem.start.cwiseMax(problem.lower).cwiseMin(problem.upper));
  small.objective = [&](const Eigen::VectorXd& z, Eigen::VectorXd* gradient) {
    Eigen::VectorXd g;
    const double v = problem.objective(reduced.full(z), gradient ? &g : nullptr);
    if (gradient) *gradient = reduced.reduce(g);
    return v;
  };
  small.constraint_count = problem.constraint_count;
  small.constraints = reduced.wrap(problem.constraints);
  small.constraint_names = problem.constraint_names;
  small.equality_count = problem.equality_count;
  small.equalities = reduced.wrap(problem.equalities);
  OptimiserResult r = minimise_with_library(small, spec);
  r.x = reduced.full(r.x.size() == small.start.size() ? r.x : small.start);
  return r;
}

namespace optimise_detail {

bool evaluate_start(const OptimisationProblem& p, OptimiserResult& r) {
  try {
    r.objective_start = p.objective(p.start, nullptr);
    return true;
  } catch (const std::exception& e) {
    r.status = OptimiserStatus::forced_stop;
    r.message = std::string("the objective failed at the start: ") + e.what();
    return false;
  }
}

void finish(const OptimisationProblem& p, OptimiserResult& r) {
  if (r.x.size() != p.start.size()) r.x = p.start;
  r.x = r.x.cwiseMax(p.lower).cwiseMin(p.upper);
  if (r.status == OptimiserStatus::forced_stop) {  // a callback failed: do not call it again
    r.objective = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  try {
    r.objective = p.objective(r.x, nullptr);
    if (p.constraint_count > 0) {
      Eigen::VectorXd c(p.constraint_count);
      p.constraints(r.x, c, nullptr);
      r.max_constraint = c.maxCoeff();
    }
    if (p.equality_count > 0) {
      Eigen::VectorXd h(p.equality_count);
      p.equalities(r.x, h, nullptr);
      r.max_constraint = std::max(r.max_constraint, h.cwiseAbs().maxCoeff());
    }
  } catch (const std::exception& e) {
    r.status = OptimiserStatus::failed;
    r.message += (r.message.empty() ? "" : "; ") + std::string("evaluation at the result failed: ") + e.what();
  }
}

}  // namespace optimise_detail
}  // namespace tremor
