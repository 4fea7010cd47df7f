#include "test_support.hpp"

#include "tremor/optimise/optimiser.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace tremor;

namespace {

OptimisationProblem rosenbrock() {
  OptimisationProblem p;
  p.lower = Eigen::Vector2d(-2.0, -1.0);
  p.upper = Eigen::Vector2d(2.0, 3.0);
  p.start = Eigen::Vector2d(-1.2, 1.0);
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    const double a = 1 - x(0), b = x(1) - x(0) * x(0);
    if (g) {
      g->resize(2);
      (*g)(0) = -2 * a - 400 * x(0) * b;
      (*g)(1) = 200 * b;
    }
    return a * a + 100 * b * b;
  };
  return p;
}

// Hock & Schittkowski problem 71: min x1 x4 (x1 + x2 + x3) + x3 subject to x1 x2 x3 x4 >= 25,
// sum x_i^2 = 40, 1 <= x_i <= 5. Optimum f* = 17.0140173 at (1, 4.7429994, 3.8211503, 1.3794082).
OptimisationProblem hs071() {
  OptimisationProblem p;
  p.lower = Eigen::VectorXd::Constant(4, 1.0);
  p.upper = Eigen::VectorXd::Constant(4, 5.0);
  p.start = Eigen::Vector4d(1, 5, 5, 1);
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    if (g) {
      g->resize(4);
      (*g)(0) = x(3) * (2 * x(0) + x(1) + x(2));
      (*g)(1) = x(0) * x(3);
      (*g)(2) = x(0) * x(3) + 1;
      (*g)(3) = x(0) * (x(0) + x(1) + x(2));
    }
    return x(0) * x(3) * (x(0) + x(1) + x(2)) + x(2);
  };
  p.constraint_count = 1;
  p.constraints = [](const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* j) {
    c.resize(1);
    c(0) = 25 - x.prod();
    if (j) {
      j->resize(1, 4);
      for (int i = 0; i < 4; ++i) (*j)(0, i) = -x.prod() / x(i);
    }
  };
  p.equality_count = 1;
  p.equalities = [](const Eigen::VectorXd& x, Eigen::VectorXd& h, Eigen::MatrixXd* j) {
    h.resize(1);
    h(0) = x.squaredNorm() - 40;
    if (j) *j = 2 * x.transpose();
  };
  return p;
}

}  // namespace

TEST_CASE("HS071 through the Ipopt adapter", "[optimise][ipopt]") {
  OptimiserSpec spec;
  spec.library = "ipopt";
  const OptimiserResult r = minimise(hs071(), spec);
  INFO(r.message);
  CHECK(r.status == OptimiserStatus::converged);
  CHECK(r.objective == Approx(17.0140173).epsilon(1e-7));
  CHECK(r.x(0) == Approx(1.0).margin(1e-6));
  CHECK(r.x(1) == Approx(4.7429994).epsilon(1e-6));
  CHECK(r.x(2) == Approx(3.8211503).epsilon(1e-6));
  CHECK(r.x(3) == Approx(1.3794082).epsilon(1e-6));
  CHECK(r.max_constraint < 1e-7);
  CHECK(r.evaluations > 0);
  CHECK(r.objective_start == Approx(1 * 1 * 11 + 5));
}

TEST_CASE("HS071 through NLopt SLSQP, which takes equality constraints", "[optimise][nlopt]") {
  OptimiserSpec spec;
  spec.algorithm = "LD_SLSQP";
  spec.relative_tolerance = 1e-10;
  const OptimiserResult r = minimise(hs071(), spec);
  INFO(r.message);
  CHECK(usable(r.status));
  CHECK(r.objective == Approx(17.0140173).epsilon(1e-6));
}

TEST_CASE("Rosenbrock through each NLopt algorithm offered", "[optimise][nlopt]") {
  for (const std::string& algorithm : offered_nlopt_algorithms()) {
    OptimiserSpec spec;
    spec.algorithm = algorithm;
    spec.relative_tolerance = 1e-12;
    spec.max_evaluations = algorithm[0] == 'G' || algorithm == "LN_COBYLA" ? 20000 : 5000;
    if (algorithm == "G_MLSL_LDS") { spec.local_algorithm = "LD_LBFGS"; spec.max_evaluations = 3000; }
    const OptimiserResult r = minimise(rosenbrock(), spec);
    INFO(algorithm << ": " << to_string(r.status) << " " << r.message << " f=" << r.objective << " x=" << r.x.transpose());
    CHECK(usable(r.status));
    // Global derivative-free searches stop near, not at, the optimum.
    const double tol = algorithm[0] == 'G' && algorithm != "G_MLSL_LDS" ? 2e-2 : 1e-4;
    CHECK(std::abs(r.x(0) - 1.0) < tol);
    CHECK(std::abs(r.x(1) - 1.0) < 2 * tol);
    CHECK(r.x(0) >= -2.0);
    CHECK(r.x(1) <= 3.0);
  }
}

TEST_CASE("optimiser outcomes are statuses with messages, never exceptions", "[optimise]") {
  OptimisationProblem p = rosenbrock();
  OptimiserSpec spec;
  spec.algorithm = "LD_NOT_AN_ALGORITHM";
  OptimiserResult r = minimise(p, spec);
  CHECK(r.status == OptimiserStatus::invalid_input);
  CHECK_THAT(r.message, Catch::StartsWith("unknown NLopt algorithm 'LD_NOT_AN_ALGORITHM' (offered: LN_BOBYQA"));
  // A callback that throws stops the run with the exception's message (NLopt and Ipopt).
  int calls = 0;
  p.objective = [&calls](const Eigen::VectorXd& x, Eigen::VectorXd* g) -> double {
    if (++calls > 5) throw std::runtime_error("the limb model became unstable");
    if (g) *g = 2 * x;
    return x.squaredNorm();
  };
  p.start = Eigen::Vector2d(1.5, 2.5);
  for (const char* library : {"nlopt", "ipopt"}) {
    calls = 0;
    OptimiserSpec s;
    s.library = library;
    r = minimise(p, s);
    INFO(library);
    CHECK(r.status == OptimiserStatus::forced_stop);
    CHECK(r.message == "stopped: the limb model became unstable");
  }
  // The evaluation limit is a status too, and the result is clipped to the bounds.
  OptimiserSpec few;
  few.algorithm = "LN_BOBYQA";
  few.max_evaluations = 10;
  r = minimise(rosenbrock(), few);
  CHECK(r.status == OptimiserStatus::evaluation_limit);
  CHECK(r.evaluations <= 11);
  CHECK((r.x.array() >= rosenbrock().lower.array()).all());
}

TEST_CASE("NLopt's stochastic algorithms give the same answer for the same seed", "[optimise][nlopt]") {
  // GN_ISRES is not offered in problem files, but the adapter takes any NLopt name.
  for (const char* algorithm : {"GN_CRS2_LM", "GN_ISRES"}) {
    OptimiserSpec spec;
    spec.algorithm = algorithm;
    spec.max_evaluations = 3000;
    spec.seed = 7;
    const OptimiserResult first = minimise(rosenbrock(), spec);
    INFO(algorithm << ": " << first.message);
    CHECK(usable(first.status));
    // Repeated runs continue the generator's stream unless the adapter reseeds it.
    for (int repeat = 0; repeat < 3; ++repeat) {
      const OptimiserResult again = minimise(rosenbrock(), spec);
      CHECK(again.x == first.x);
      CHECK(again.objective == first.objective);
    }
    spec.seed = 8;
    CHECK(minimise(rosenbrock(), spec).x != first.x);
  }
}
