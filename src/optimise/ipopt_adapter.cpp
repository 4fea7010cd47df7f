// Ipopt through its C++ TNLP interface: analytic first derivatives, limited-memory Hessian,
// c(x) <= 0 as g(x) in [-inf, 0]. Every evaluation catches exceptions and returns false, which
// Ipopt reports as an error status; the message is kept.
#include "tremor/optimise/optimiser.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <mutex>

namespace tremor::optimise_detail {

namespace {

// Debian's Ipopt factorises with the sequential MUMPS (libmumps-seq), whose Fortran module
// variables and its MPI stub are process-wide: two solves at once corrupt each other (segmentation
// faults, "Attempt to DEALLOCATE unallocated", MPI_ABORT). Every Ipopt solve of the process holds
// this lock from the application's creation to its destruction, so the placement search may run
// on any number of threads: NLopt placements still run concurrently, Ipopt ones one at a time.
std::mutex& ipopt_lock() {
  static std::mutex lock;
  return lock;
}

using Ipopt::Index;
using Ipopt::Number;

class Nlp : public Ipopt::TNLP {
 public:
  explicit Nlp(const OptimisationProblem& p)
      : p_(p), n_(static_cast<Index>(p.start.size())), mi_(static_cast<Index>(p.constraint_count)),
        m_(static_cast<Index>(p.constraint_count + p.equality_count)) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = n_;
    m = m_;
    nnz_jac = n_ * m_;  // dense Jacobian: these problems have a handful of variables
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = p_.lower(i);
      xu[i] = p_.upper(i);
    }
    for (Index i = 0; i < m; ++i) {
      gl[i] = i < mi_ ? -2e19 : 0.0;  // inequalities: below nlp_lower_bound_inf, i.e. no lower bound
      gu[i] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = std::min(std::max(p_.start(i), p_.lower(i)), p_.upper(i));
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    return guard([&] {
      f = p_.objective(Eigen::Map<const Eigen::VectorXd>(x, n), nullptr);
      ++evaluations;
      return std::isfinite(f);
    });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    return guard([&] {
      Eigen::VectorXd grad;
      p_.objective(Eigen::Map<const Eigen::VectorXd>(x, n), &grad);
      ++evaluations;
      ++gradient_evaluations;
      Eigen::Map<Eigen::VectorXd>(g, n) = grad;
      return grad.allFinite();
    });
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (m == 0) return true;
    return guard([&] {
      Eigen::VectorXd c;
      stacked(Eigen::Map<const Eigen::VectorXd>(x, n), c, nullptr);
      Eigen::Map<Eigen::VectorXd>(g, m) = c;
      return c.allFinite();
    });
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    if (m == 0) return true;
    if (values == nullptr) {
      Index k = 0;
      for (Index i = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j) {
          rows[k] = i;
          cols[k] = j;
          ++k;
        }
      return true;
    }
    return guard([&] {
      Eigen::VectorXd c;
      Eigen::MatrixXd jac;
      stacked(Eigen::Map<const Eigen::VectorXd>(x, n), c, &jac);
      Index k = 0;
      for (Index i = 0; i < m; ++i)
        for (Index j = 0; j < n; ++j) values[k++] = jac(i, j);
      return jac.allFinite();
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index, const Number*,
                         const Number*, Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

  Eigen::VectorXd solution;
  int evaluations = 0, gradient_evaluations = 0;
  std::string error;

 private:
  // Inequalities, then equalities, as one constraint vector g(x).
  void stacked(const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* jac) const {
    c.resize(m_);
    if (jac) jac->resize(m_, n_);
    if (mi_ > 0) {
      Eigen::VectorXd ci(mi_);
      Eigen::MatrixXd ji;
      p_.constraints(x, ci, jac ? &ji : nullptr);
      c.head(mi_) = ci;
      if (jac) jac->topRows(mi_) = ji;
    }
    if (m_ > mi_) {
      Eigen::VectorXd ce(m_ - mi_);
      Eigen::MatrixXd je;
      p_.equalities(x, ce, jac ? &je : nullptr);
      c.tail(m_ - mi_) = ce;
      if (jac) jac->bottomRows(m_ - mi_) = je;
    }
  }

  template <class F>
  bool guard(F f) {
    try {
      return f();
    } catch (const std::exception& e) {
      if (error.empty()) error = e.what();
    } catch (...) {
      if (error.empty()) error = "unknown error in an evaluation";
    }
    return false;
  }

  const OptimisationProblem& p_;
  Index n_, mi_, m_;
};

OptimiserStatus status_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return OptimiserStatus::converged;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found: return OptimiserStatus::acceptable;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return OptimiserStatus::evaluation_limit;
    case Ipopt::Infeasible_Problem_Detected: return OptimiserStatus::infeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small: return OptimiserStatus::roundoff_limited;
    case Ipopt::User_Requested_Stop: return OptimiserStatus::forced_stop;
    case Ipopt::Invalid_Option:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return OptimiserStatus::invalid_input;
    default: return OptimiserStatus::failed;
  }
}

std::string message_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "optimal solution found";
    case Ipopt::Solved_To_Acceptable_Level: return "solved to an acceptable level";
    case Ipopt::Feasible_Point_Found: return "feasible point found";
    case Ipopt::Infeasible_Problem_Detected: return "problem may be infeasible";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction became too small";
    case Ipopt::Diverging_Iterates: return "diverging iterates";
    case Ipopt::User_Requested_Stop: return "stopped on request";
    case Ipopt::Maximum_Iterations_Exceeded: return "iteration limit reached";
    case Ipopt::Maximum_CpuTime_Exceeded: return "time limit reached";
    case Ipopt::Restoration_Failed: return "restoration phase failed";
    case Ipopt::Error_In_Step_Computation: return "error in step computation";
    case Ipopt::Invalid_Option: return "invalid option";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "not enough degrees of freedom";
    case Ipopt::Invalid_Problem_Definition: return "invalid problem definition";
    case Ipopt::Invalid_Number_Detected: return "an evaluation returned an invalid number";
    default: return "Ipopt failed (status " + std::to_string(static_cast<int>(s)) + ")";
  }
}

}  // namespace

OptimiserResult minimise_ipopt(const OptimisationProblem& p, const OptimiserSpec& spec) {
  const auto start_time = std::chrono::steady_clock::now();
  OptimiserResult r;
  r.algorithm = "ipopt";
  r.x = p.start;
  if (!evaluate_start(p, r)) return r;
  const std::lock_guard<std::mutex> one_solve_at_a_time(ipopt_lock());
  Ipopt::SmartPtr<Nlp> nlp = new Nlp(p);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", spec.verbose ? 5 : 0);
  app->Options()->SetStringValue("sb", spec.verbose ? "no" : "yes");  // the banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", spec.relative_tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", spec.constraint_tolerance);
  app->Options()->SetIntegerValue("max_iter", spec.max_evaluations);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // No relaxation of bounds and constraints: a budget or a dose cap is met exactly, not to 1e-8.
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  if (!spec.verbose) app->Options()->SetStringValue("suppress_all_output", "yes");
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status != Ipopt::Solve_Succeeded) {
    r.status = OptimiserStatus::invalid_input;
    r.message = "Ipopt could not be initialised (" + message_of(status) + ")";
    return r;
  }
  status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  r.status = status_of(status);
  r.message = message_of(status);
  if (!nlp->error.empty()) {
    r.status = OptimiserStatus::forced_stop;
    r.message = "stopped: " + nlp->error;
  }
  if (nlp->solution.size() == p.start.size()) r.x = nlp->solution;
  r.evaluations = nlp->evaluations;
  r.gradient_evaluations = nlp->gradient_evaluations;
  finish(p, r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return r;
}

}  // namespace tremor::optimise_detail
