// frequency_grid (declared in frequency_response.hpp) on its own: the io layer and the problem
// values use it without any response kernel, so the fuzz build of the loaders compiles this file
// and not the kernels.
#include "tremor/response/frequency_response.hpp"

#include <cmath>
#include <stdexcept>

namespace tremor {

std::vector<double> frequency_grid(double lo, double hi, double step) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && hi >= lo))
    throw std::invalid_argument("a frequency band needs 0 <= low <= high");
  if (!(std::isfinite(step) && step > 0)) throw std::invalid_argument("a frequency step must be positive");
  std::vector<double> out;
  const auto count = static_cast<long>(std::floor((hi - lo) / step + 1e-3));
  for (long i = 0; i <= count; ++i) out.push_back(lo + static_cast<double>(i) * step);
  return out;
}

}  // namespace tremor
