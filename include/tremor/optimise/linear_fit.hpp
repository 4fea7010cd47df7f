// Small dense fits that Eigen does not offer: non-negative least squares and linear programs.
//
// Sizes here are those of a patient fit (a few tens of rows, fifteen unknowns), so both solvers
// are written for clarity over dense matrices, with no sparsity or warm starts.
//
//  nnls               min ||A x - b||_2 over x >= 0, by the active-set method of Lawson and Hanson
//                     (1974, ch. 23): variables enter the passive set by the largest gradient
//                     component, and an unconstrained least-squares step on the passive set is
//                     cut back at the first variable that would turn negative.
//  linear_program     min c^T x over A x <= b, x >= 0 (b of any sign), by the two-phase simplex
//                     method on a dense tableau with Bland's rule (no cycling): phase 1 minimises
//                     the sum of artificial variables of the rows whose b is negative.
#pragma once

#include <Eigen/Core>

#include <string>

namespace tremor {

struct NnlsResult {
  Eigen::VectorXd x;          ///< the minimiser, every entry >= 0
  double residual_norm = 0;   ///< ||A x - b||_2
  int iterations = 0;         ///< outer iterations (variables moved into the passive set)
  bool converged = true;      ///< false when the iteration limit stopped it first
};

/// min ||A x - b|| over x >= 0. `tolerance` decides when a gradient component counts as positive
/// (relative to ||A||_F ||b||); at most `max_iterations` outer iterations (default 3 n).
/// Throws std::invalid_argument when b's size is not A's row count.
NnlsResult nnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, double tolerance = 1e-12, int max_iterations = -1);

/// Unconstrained least squares min ||A x - b|| by a column-pivoting QR (the minimum-norm answer
/// is not sought: a rank-deficient A gets a basic solution). NNLS's inner step.
Eigen::VectorXd least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

enum class LpStatus { optimal, infeasible, unbounded };
std::string to_string(LpStatus status);  ///< "optimal", "infeasible", "unbounded"

struct LpResult {
  LpStatus status = LpStatus::optimal;
  Eigen::VectorXd x;       ///< the minimiser (optimal), else empty
  double objective = 0;    ///< c^T x (optimal); -infinity when unbounded
  int pivots = 0;
};

/// min c^T x over A x <= b, x >= 0. Feasibility and optimality are judged to `tolerance`
/// relative to the largest |entry| of the tableau's rows. Throws std::invalid_argument on size
/// mismatches.
LpResult linear_program(const Eigen::VectorXd& c, const Eigen::MatrixXd& a, const Eigen::VectorXd& b, double tolerance = 1e-10);

}  // namespace tremor
