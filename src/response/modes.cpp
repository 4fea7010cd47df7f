#include "tremor/response/modes.hpp"

#include "tremor/response/state_space.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace tremor {

namespace {

// Magnitude of one entry of a submodel's matrix at f (Hz), from the workspace bound to the model.
double entry_magnitude(ResponseWorkspace& ws, Submodel submodel, double f,
                       Eigen::Index i, Eigen::Index k, Eigen::MatrixXcd& buffer) {
  const double w = angular_frequency(f);
  switch (submodel) {
    case Submodel::full: ws.full(w, buffer); break;
    case Submodel::force: ws.force(w, buffer); break;
    case Submodel::impedance: ws.impedance(w, buffer); break;
    default: throw std::invalid_argument("resonance needs the full, force or impedance submodel");
  }
  return std::abs(buffer(i, k));
}

}  // namespace

Eigen::MatrixXd resonance_frequencies(const LimbModel& model, Submodel submodel, const ResonanceOptions& opt) {
  if (submodel != Submodel::full && submodel != Submodel::force && submodel != Submodel::impedance)
    throw std::invalid_argument("resonance needs the full, force or impedance submodel");
  const std::vector<double> grid = frequency_grid(0.0, opt.max_frequency_hz, opt.grid_step_hz);
  const FrequencySweep s = sweep(model, grid, submodel);
  const Eigen::Index rows = s.values.front().rows(), cols = s.values.front().cols();
  Eigen::MatrixXd out(rows, cols);
  ResponseWorkspace ws(model);
  Eigen::MatrixXcd buffer;
  constexpr double golden = 0.6180339887498949;
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index k = 0; k < cols; ++k) {
      std::size_t best = 0;
      double best_mag = -1;
      for (std::size_t f = 0; f < grid.size(); ++f) {
        const double mag = std::abs(s.values[f](i, k));
        if (mag > best_mag) { best_mag = mag; best = f; }
      }
      if (best_mag == 0.0) { out(i, k) = std::numeric_limits<double>::quiet_NaN(); continue; }
      if (best == 0) { out(i, k) = 0.0; continue; }
      // Golden-section search for the maximum in [f_{best-1}, f_{best+1}].
      double a = grid[best - 1], b = best + 1 < grid.size() ? grid[best + 1] : grid[best];
      double x1 = b - golden * (b - a), x2 = a + golden * (b - a);
      double f1 = entry_magnitude(ws, submodel, x1, i, k, buffer);
      double f2 = entry_magnitude(ws, submodel, x2, i, k, buffer);
      while (b - a > opt.tolerance_hz) {
        if (f1 < f2) { a = x1; x1 = x2; f1 = f2; x2 = a + golden * (b - a); f2 = entry_magnitude(ws, submodel, x2, i, k, buffer); }
        else { b = x2; x2 = x1; f2 = f1; x1 = b - golden * (b - a); f1 = entry_magnitude(ws, submodel, x1, i, k, buffer); }
      }
      out(i, k) = 0.5 * (a + b);
    }
  }
  return out;
}

}  // namespace tremor
