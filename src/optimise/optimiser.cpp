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

std::vector<std::string> offered_nlopt_algorithms() {
  return {"LN_BOBYQA", "LN_COBYLA", "LD_MMA", "LD_SLSQP", "LD_LBFGS", "GN_DIRECT_L", "GN_CRS2_LM", "G_MLSL_LDS"};
}

OptimiserResult minimise(const OptimisationProblem& problem, const OptimiserSpec& spec) {
  problem.check();
  if (spec.library == "ipopt") return optimise_detail::minimise_ipopt(problem, spec);
  if (spec.library == "nlopt") return optimise_detail::minimise_nlopt(problem, spec);
  OptimiserResult r;
  r.status = OptimiserStatus::invalid_input;
  r.message = "unknown optimiser library '" + spec.library + "' (expected nlopt or ipopt)";
  r.x = problem.start;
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
