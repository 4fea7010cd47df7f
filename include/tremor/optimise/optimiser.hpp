// One small interface over NLopt and Ipopt: bounds, nonlinear inequality constraints c(x) <= 0,
// analytic gradients; the outcome is data (a status with a message), and no exception crosses
// the libraries' C callbacks.
#pragma once

#include "tremor/optimise/search_spec.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace tremor {

/// What a solver sees. `objective` returns f(x) and fills the gradient when it is non-null;
/// `constraints` fills c(x) (constraint_count values, feasible when <= 0) and, when non-null,
/// the Jacobian (constraint_count x n). Either may throw; the adapters turn that into a status.
struct OptimisationProblem {
  Eigen::VectorXd lower, upper, start;
  std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* gradient)> objective;
  Eigen::Index constraint_count = 0;
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian)> constraints;
  std::vector<std::string> constraint_names;
  /// Optional equality constraints h(x) = 0 (same conventions); the tremor problems use none,
  /// the adapters' tests (HS071) do.
  Eigen::Index equality_count = 0;
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& values, Eigen::MatrixXd* jacobian)> equalities;
  /// Throws std::invalid_argument on size mismatches or reversed bounds.
  void check() const;
};

enum class OptimiserStatus {
  converged,           ///< a tolerance was met (NLopt ftol/xtol/stopval, Ipopt success)
  acceptable,          ///< Ipopt: solved to an acceptable level
  evaluation_limit,    ///< the evaluation (or iteration) limit was reached
  roundoff_limited,    ///< NLopt: progress stopped by round-off; the point is usually good
  forced_stop,         ///< stopped because a callback failed (message says why)
  infeasible,          ///< no feasible point found
  failed,              ///< the library reported an error
  invalid_input,       ///< unknown algorithm, bad options
};
std::string to_string(OptimiserStatus status);
/// True for the statuses whose point may be used (converged, acceptable, evaluation limit,
/// round-off limited) provided it is feasible.
bool usable(OptimiserStatus status);

struct OptimiserResult {
  OptimiserStatus status = OptimiserStatus::failed;
  std::string message;
  std::string algorithm;            ///< as run ("nlopt:LD_SLSQP", "ipopt")
  Eigen::VectorXd x;                ///< clipped to the bounds
  double objective_start = 0;       ///< f(start)
  double objective = 0;             ///< f(x) re-evaluated at the clipped x
  double max_constraint = 0;        ///< max_i c_i(x) and |h_i(x)| (<= tolerance: feasible); 0 without constraints
  int evaluations = 0;              ///< objective evaluations
  int gradient_evaluations = 0;     ///< of them, with a gradient
  double seconds = 0;
};

/// Minimises with the library and algorithm of `spec` ("nlopt" with an NLopt algorithm name such
/// as LD_SLSQP, LD_MMA, LD_LBFGS, LN_BOBYQA, LN_COBYLA, GN_DIRECT_L, GN_CRS2_LM, G_MLSL_LDS; or
/// "ipopt"). An NLopt algorithm without native constraint support is wrapped in AUGLAG when the
/// problem has constraints; MLSL and AUGLAG use spec.local_algorithm.
OptimiserResult minimise(const OptimisationProblem& problem, const OptimiserSpec& spec);

/// The NLopt algorithm names this tool offers, for --help and errors.
std::vector<std::string> offered_nlopt_algorithms();
/// Whether `name` is one of offered_nlopt_algorithms().
bool known_nlopt_algorithm(const std::string& name);
/// offered_nlopt_algorithms() as one comma-separated line.
std::string nlopt_algorithm_list();

namespace optimise_detail {
OptimiserResult minimise_nlopt(const OptimisationProblem& problem, const OptimiserSpec& spec);
OptimiserResult minimise_ipopt(const OptimisationProblem& problem, const OptimiserSpec& spec);
/// Clips x to the bounds, re-evaluates f and c there, and fills the result's fields.
void finish(const OptimisationProblem& problem, OptimiserResult& result);
/// The objective at the start into result.objective_start; false, with a forced_stop status and
/// the exception's message, if it throws.
bool evaluate_start(const OptimisationProblem& problem, OptimiserResult& result);
}  // namespace optimise_detail

}  // namespace tremor
