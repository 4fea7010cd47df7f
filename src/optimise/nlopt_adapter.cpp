// NLopt through its C API. Callbacks catch every exception, keep its message and force a stop.
#include "tremor/optimise/optimiser.hpp"

#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

namespace tremor::optimise_detail {

namespace {

struct CallbackState {
  const OptimisationProblem* problem = nullptr;
  bool equalities = false;  // set on the copy handed to the equality callback
  nlopt_opt opt = nullptr;
  int evaluations = 0, gradient_evaluations = 0;
  std::string error;
  Eigen::VectorXd best_x;
  double best_f = HUGE_VAL;
};

double objective_callback(unsigned n, const double* x, double* grad, void* data) {
  auto* s = static_cast<CallbackState*>(data);
  try {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::VectorXd g;
    const double f = s->problem->objective(xv, grad ? &g : nullptr);
    ++s->evaluations;
    if (grad) {
      ++s->gradient_evaluations;
      Eigen::Map<Eigen::VectorXd>(grad, n) = g;
    }
    if (!std::isfinite(f)) throw std::runtime_error("the objective is not finite");
    return f;
  } catch (const std::exception& e) {
    if (s->error.empty()) s->error = e.what();
  } catch (...) {
    if (s->error.empty()) s->error = "unknown error in the objective";
  }
  nlopt_force_stop(s->opt);
  return HUGE_VAL;
}

void constraint_callback(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* s = static_cast<CallbackState*>(data);
  try {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::VectorXd c(m);
    Eigen::MatrixXd jac;
    (s->equalities ? s->problem->equalities : s->problem->constraints)(xv, c, grad ? &jac : nullptr);
    Eigen::Map<Eigen::VectorXd>(result, m) = c;
    // NLopt wants grad[i * n + j] = dc_i/dx_j: row-major, i.e. the transpose in column-major.
    if (grad) Eigen::Map<Eigen::MatrixXd>(grad, n, m) = jac.transpose();
    return;
  } catch (const std::exception& e) {
    if (s->error.empty()) s->error = e.what();
  } catch (...) {
    if (s->error.empty()) s->error = "unknown error in the constraints";
  }
  for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
  nlopt_force_stop(s->opt);
}

bool supports_constraints(nlopt_algorithm a) {
  return a == NLOPT_LN_COBYLA || a == NLOPT_LD_MMA || a == NLOPT_LD_SLSQP || a == NLOPT_LD_CCSAQ || a == NLOPT_GN_ISRES ||
         a == NLOPT_GN_ORIG_DIRECT || a == NLOPT_GN_ORIG_DIRECT_L || a == NLOPT_AUGLAG || a == NLOPT_LN_AUGLAG || a == NLOPT_LD_AUGLAG;
}

bool needs_local(nlopt_algorithm a) {
  return a == NLOPT_G_MLSL || a == NLOPT_G_MLSL_LDS || a == NLOPT_AUGLAG || a == NLOPT_AUGLAG_EQ;
}

bool is_gradient_based(nlopt_algorithm a) {
  const char* name = nlopt_algorithm_to_string(a);
  return name && (name[1] == 'D');
}

OptimiserStatus status_of(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED: return OptimiserStatus::converged;
    case NLOPT_MAXEVAL_REACHED:
    case NLOPT_MAXTIME_REACHED: return OptimiserStatus::evaluation_limit;
    case NLOPT_ROUNDOFF_LIMITED: return OptimiserStatus::roundoff_limited;
    case NLOPT_FORCED_STOP: return OptimiserStatus::forced_stop;
    case NLOPT_INVALID_ARGS: return OptimiserStatus::invalid_input;
    default: return OptimiserStatus::failed;
  }
}

std::string message_of(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "objective reached the stop value";
    case NLOPT_FTOL_REACHED: return "relative objective tolerance reached";
    case NLOPT_XTOL_REACHED: return "step tolerance reached";
    case NLOPT_MAXEVAL_REACHED: return "evaluation limit reached";
    case NLOPT_MAXTIME_REACHED: return "time limit reached";
    case NLOPT_ROUNDOFF_LIMITED: return "round-off limited progress (the result is usually a good point)";
    case NLOPT_FORCED_STOP: return "forced stop";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments (an algorithm that cannot take these bounds or constraints?)";
    default: return "failure";
  }
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};
using Opt = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

}  // namespace

OptimiserResult minimise_nlopt(const OptimisationProblem& p, const OptimiserSpec& spec) {
  const auto start_time = std::chrono::steady_clock::now();
  OptimiserResult r;
  r.algorithm = "nlopt:" + spec.algorithm;
  r.x = p.start;
  const auto n = static_cast<unsigned>(p.start.size());
  const nlopt_algorithm algorithm = nlopt_algorithm_from_string(spec.algorithm.c_str());
  if (static_cast<int>(algorithm) < 0) {
    r.status = OptimiserStatus::invalid_input;
    r.message = "unknown NLopt algorithm '" + spec.algorithm + "' (offered: " + nlopt_algorithm_list() + ")";
    return r;
  }
  const bool constrained = p.constraint_count > 0 || p.equality_count > 0;
  const bool wrap = constrained && !supports_constraints(algorithm);
  const nlopt_algorithm outer =
      wrap ? (is_gradient_based(algorithm) ? NLOPT_LD_AUGLAG : NLOPT_LN_AUGLAG) : algorithm;
  if (wrap) r.algorithm = "nlopt:AUGLAG(" + spec.algorithm + ")";
  Opt opt(nlopt_create(outer, n));
  Opt local;
  CallbackState state;
  state.problem = &p;
  state.opt = opt.get();
  nlopt_set_lower_bounds(opt.get(), p.lower.data());
  nlopt_set_upper_bounds(opt.get(), p.upper.data());
  nlopt_set_min_objective(opt.get(), objective_callback, &state);
  nlopt_set_ftol_rel(opt.get(), spec.relative_tolerance);
  nlopt_set_xtol_rel(opt.get(), spec.relative_tolerance);
  nlopt_set_maxeval(opt.get(), spec.max_evaluations);
  if (wrap || needs_local(outer)) {
    const nlopt_algorithm inner = wrap ? algorithm : nlopt_algorithm_from_string(spec.local_algorithm.c_str());
    if (static_cast<int>(inner) < 0) {
      r.status = OptimiserStatus::invalid_input;
      r.message = "unknown NLopt local algorithm '" + spec.local_algorithm + "'";
      return r;
    }
    local.reset(nlopt_create(inner, n));
    nlopt_set_ftol_rel(local.get(), spec.relative_tolerance);
    nlopt_set_xtol_rel(local.get(), spec.relative_tolerance);
    nlopt_set_maxeval(local.get(), spec.max_evaluations);
    nlopt_set_local_optimizer(opt.get(), local.get());
  }
  // Inequalities and equalities each have a callback state of their own.
  auto add_constraints = [&](Eigen::Index count, CallbackState& s, bool equalities) {
    const std::vector<double> tol(static_cast<std::size_t>(count), spec.constraint_tolerance);
    const auto add = equalities ? nlopt_add_equality_mconstraint : nlopt_add_inequality_mconstraint;
    return add(opt.get(), static_cast<unsigned>(count), constraint_callback, &s, tol.data()) >= 0;
  };
  if (p.constraint_count > 0 && !add_constraints(p.constraint_count, state, false)) {
    r.status = OptimiserStatus::invalid_input;
    r.message = "NLopt algorithm " + spec.algorithm + " refused the constraints";
    return r;
  }
  CallbackState equality_state;
  equality_state.problem = &p;
  equality_state.opt = opt.get();
  equality_state.equalities = true;
  if (p.equality_count > 0 && !add_constraints(p.equality_count, equality_state, true)) {
    r.status = OptimiserStatus::invalid_input;
    r.message = "NLopt algorithm " + spec.algorithm + " does not take equality constraints";
    return r;
  }
  if (!evaluate_start(p, r)) return r;
  std::vector<double> x(p.start.data(), p.start.data() + n);
  for (unsigned i = 0; i < n; ++i) x[i] = std::min(std::max(x[i], p.lower(i)), p.upper(i));
  double f = 0;
  // NLopt's generator is per thread; without a seed it is seeded from the clock on first use.
  nlopt_srand(static_cast<unsigned long>(spec.seed));
  const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &f);
  r.status = status_of(code);
  r.message = message_of(code);
  if (!state.error.empty() || !equality_state.error.empty()) {
    r.status = OptimiserStatus::forced_stop;
    r.message = "stopped: " + (state.error.empty() ? equality_state.error : state.error);
  }
  r.x = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  r.evaluations = state.evaluations;
  r.gradient_evaluations = state.gradient_evaluations;
  finish(p, r);
  if (r.status != OptimiserStatus::forced_stop && constrained && r.max_constraint > 1e3 * spec.constraint_tolerance + 1e-9 &&
      usable(r.status)) {
    r.status = OptimiserStatus::infeasible;
    r.message += "; the result violates a constraint by " + std::to_string(r.max_constraint);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return r;
}

}  // namespace tremor::optimise_detail

namespace tremor {

bool known_nlopt_algorithm(const std::string& name) { return static_cast<int>(nlopt_algorithm_from_string(name.c_str())) >= 0; }

std::string nlopt_algorithm_list() {
  std::string list;
  for (const auto& a : offered_nlopt_algorithms()) list += (list.empty() ? "" : ", ") + a;
  return list;
}

}  // namespace tremor
