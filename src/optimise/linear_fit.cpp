#include "tremor/optimise/linear_fit.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace tremor {

Eigen::VectorXd least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  if (b.size() != a.rows()) throw std::invalid_argument("least_squares: b has " + std::to_string(b.size()) + " entries for " +
                                                        std::to_string(a.rows()) + " rows");
  if (a.cols() == 0) return Eigen::VectorXd();
  return a.colPivHouseholderQr().solve(b);
}

NnlsResult nnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, double tolerance, int max_iterations) {
  if (b.size() != a.rows())
    throw std::invalid_argument("nnls: b has " + std::to_string(b.size()) + " entries for " + std::to_string(a.rows()) + " rows");
  const Eigen::Index n = a.cols();
  if (max_iterations < 0) max_iterations = static_cast<int>(3 * n + 10);
  NnlsResult r;
  r.x = Eigen::VectorXd::Zero(n);
  const double scale = std::max(a.norm() * b.norm(), std::numeric_limits<double>::min());
  const double tol = tolerance * scale;
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  // Variables refused in this outer step (their least-squares value came out non-positive on
  // entry, a sign of round-off): skipped until another variable enters.
  std::vector<bool> refused(static_cast<std::size_t>(n), false);
  Eigen::VectorXd w = a.transpose() * (b - a * r.x);
  auto passive_columns = [&] {
    std::vector<Eigen::Index> idx;
    for (Eigen::Index j = 0; j < n; ++j)
      if (passive[static_cast<std::size_t>(j)]) idx.push_back(j);
    return idx;
  };
  while (true) {
    Eigen::Index enter = -1;
    double best = tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto u = static_cast<std::size_t>(j);
      if (!passive[u] && !refused[u] && w(j) > best) {
        best = w(j);
        enter = j;
      }
    }
    if (enter < 0) break;
    if (r.iterations >= max_iterations) {
      r.converged = false;
      break;
    }
    ++r.iterations;
    passive[static_cast<std::size_t>(enter)] = true;
    bool entered = true;
    // Inner loop: the least-squares step on the passive set, cut back where it turns negative.
    for (int inner = 0; inner <= n + 1; ++inner) {
      const std::vector<Eigen::Index> idx = passive_columns();
      Eigen::MatrixXd ap(a.rows(), static_cast<Eigen::Index>(idx.size()));
      for (std::size_t c = 0; c < idx.size(); ++c) ap.col(static_cast<Eigen::Index>(c)) = a.col(idx[c]);
      const Eigen::VectorXd zp = least_squares(ap, b);
      Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
      for (std::size_t c = 0; c < idx.size(); ++c) z(idx[c]) = zp(static_cast<Eigen::Index>(c));
      if (inner == 0 && z(enter) <= 0) {  // the entering variable does not help: round-off
        passive[static_cast<std::size_t>(enter)] = false;
        refused[static_cast<std::size_t>(enter)] = true;
        entered = false;
        break;
      }
      bool all_positive = true;
      double alpha = 1.0;
      Eigen::Index blocking = -1;
      for (Eigen::Index j : idx)
        if (z(j) <= 0) {
          all_positive = false;
          const double denom = r.x(j) - z(j);
          const double step = denom > 0 ? r.x(j) / denom : 0.0;
          if (blocking < 0 || step < alpha) {
            alpha = step;
            blocking = j;
          }
        }
      if (all_positive) {
        r.x = z;
        break;
      }
      r.x += alpha * (z - r.x);
      // The blocking variable reached its bound and leaves the passive set, with any other that
      // round-off left at zero or below.
      const double floor = 1e-14 * std::max(r.x.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
      for (Eigen::Index j : idx)
        if (j == blocking || r.x(j) <= floor) {
          r.x(j) = 0;
          passive[static_cast<std::size_t>(j)] = false;
        }
    }
    if (entered) std::fill(refused.begin(), refused.end(), false);
    w = a.transpose() * (b - a * r.x);
  }
  r.x = r.x.cwiseMax(0.0);
  r.residual_norm = (a * r.x - b).norm();
  return r;
}

std::string to_string(LpStatus status) {
  switch (status) {
    case LpStatus::optimal: return "optimal";
    case LpStatus::infeasible: return "infeasible";
    case LpStatus::unbounded: return "unbounded";
  }
  return "optimal";
}

namespace {

// A dense simplex tableau: constraint rows 0..rows-1 then the objective row; the last column is
// the right-hand side. basis[i] is the column basic in row i.
struct Tableau {
  Eigen::MatrixXd t;
  std::vector<Eigen::Index> basis;
  Eigen::Index rows() const { return t.rows() - 1; }
  Eigen::Index rhs() const { return t.cols() - 1; }

  void pivot(Eigen::Index r, Eigen::Index col) {
    t.row(r) /= t(r, col);
    for (Eigen::Index i = 0; i < t.rows(); ++i)
      if (i != r && t(i, col) != 0.0) t.row(i) -= t(i, col) * t.row(r);
    t(r, col) = 1.0;
    basis[static_cast<std::size_t>(r)] = col;
  }

  // The objective row for costs `cost` (one per column but the rhs): reduced costs c - c_B B^-1 A.
  void set_objective(const Eigen::VectorXd& cost) {
    const Eigen::Index z = rows();
    t.row(z).setZero();
    t.row(z).head(cost.size()) = cost.transpose();
    for (Eigen::Index i = 0; i < z; ++i) {
      const double cb = cost(basis[static_cast<std::size_t>(i)]);
      if (cb != 0.0) t.row(z) -= cb * t.row(i);
    }
  }

  // Bland's rule over the columns `allowed` marks. Returns false when unbounded.
  bool run(const std::vector<bool>& allowed, double tol, int& pivots) {
    const Eigen::Index z = rows();
    const int limit = 50 * static_cast<int>(t.rows() + t.cols()) + 1000;
    for (int it = 0; it < limit; ++it) {
      Eigen::Index enter = -1;
      for (Eigen::Index j = 0; j < rhs(); ++j)
        if (allowed[static_cast<std::size_t>(j)] && t(z, j) < -tol) {
          enter = j;
          break;
        }
      if (enter < 0) return true;
      Eigen::Index leave = -1;
      double best = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < z; ++i) {
        if (t(i, enter) <= tol) continue;
        const double ratio = t(i, rhs()) / t(i, enter);
        if (ratio < best - tol ||
            (std::abs(ratio - best) <= tol && basis[static_cast<std::size_t>(i)] < basis[static_cast<std::size_t>(leave)])) {
          best = ratio;
          leave = i;
        }
      }
      if (leave < 0) return false;
      pivot(leave, enter);
      ++pivots;
    }
    throw std::runtime_error("linear_program: the simplex method did not finish within its pivot limit");
  }
};

}  // namespace

LpResult linear_program(const Eigen::VectorXd& c, const Eigen::MatrixXd& a, const Eigen::VectorXd& b, double tolerance) {
  const Eigen::Index n = a.cols(), m = a.rows();
  if (c.size() != n || b.size() != m)
    throw std::invalid_argument("linear_program: sizes c " + std::to_string(c.size()) + ", A " + std::to_string(m) + " x " +
                                std::to_string(n) + ", b " + std::to_string(b.size()));
  // Scale each row to unit largest |entry| (b included) so that one tolerance fits every row.
  Eigen::MatrixXd as = a;
  Eigen::VectorXd bs = b;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double s = std::max(a.row(i).cwiseAbs().maxCoeff(), std::abs(b(i)));
    if (s > 0) {
      as.row(i) /= s;
      bs(i) /= s;
    }
  }
  std::vector<Eigen::Index> negative;
  for (Eigen::Index i = 0; i < m; ++i)
    if (bs(i) < 0) negative.push_back(i);
  const Eigen::Index art = static_cast<Eigen::Index>(negative.size());
  const Eigen::Index cols = n + m + art;
  Tableau tab;
  tab.t = Eigen::MatrixXd::Zero(m + 1, cols + 1);
  tab.basis.assign(static_cast<std::size_t>(m), 0);
  Eigen::Index next_art = n + m;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double sign = bs(i) < 0 ? -1.0 : 1.0;
    tab.t.row(i).head(n) = sign * as.row(i);
    tab.t(i, n + i) = sign;
    tab.t(i, cols) = sign * bs(i);
    if (sign < 0) {
      tab.t(i, next_art) = 1.0;
      tab.basis[static_cast<std::size_t>(i)] = next_art++;
    } else {
      tab.basis[static_cast<std::size_t>(i)] = n + i;
    }
  }
  const double cscale = std::max(c.cwiseAbs().maxCoeff(), 1.0);
  const double tol = tolerance;
  LpResult result;
  std::vector<bool> allowed(static_cast<std::size_t>(cols), true);
  if (art > 0) {
    Eigen::VectorXd cost1 = Eigen::VectorXd::Zero(cols);
    cost1.tail(art).setOnes();
    tab.set_objective(cost1);
    tab.run(allowed, tol, result.pivots);  // phase 1 is bounded below by 0
    if (-tab.t(m, cols) > tol * std::max<double>(1.0, static_cast<double>(art))) {
      result.status = LpStatus::infeasible;
      return result;
    }
    // Drive artificial variables still basic (at zero) out of the basis where a real column can
    // replace them; a row where none can is redundant and its artificial stays at zero.
    for (Eigen::Index i = 0; i < m; ++i) {
      if (tab.basis[static_cast<std::size_t>(i)] < n + m) continue;
      for (Eigen::Index j = 0; j < n + m; ++j)
        if (std::abs(tab.t(i, j)) > tol) {
          tab.pivot(i, j);
          ++result.pivots;
          break;
        }
    }
    for (Eigen::Index j = n + m; j < cols; ++j) allowed[static_cast<std::size_t>(j)] = false;
  }
  Eigen::VectorXd cost2 = Eigen::VectorXd::Zero(cols);
  cost2.head(n) = c / cscale;
  tab.set_objective(cost2);
  if (!tab.run(allowed, tol, result.pivots)) {
    result.status = LpStatus::unbounded;
    result.objective = -std::numeric_limits<double>::infinity();
    return result;
  }
  result.x = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Index j = tab.basis[static_cast<std::size_t>(i)];
    if (j < n) result.x(j) = std::max(0.0, tab.t(i, cols));
  }
  result.objective = c.dot(result.x);
  return result;
}

}  // namespace tremor
