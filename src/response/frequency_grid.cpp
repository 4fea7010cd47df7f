// The grids' checks on their own: frequency_grid (declared in frequency_response.hpp) and
// check_time_grid (time_domain.hpp). The io layer uses them without any response kernel, so the
// fuzz build of the loaders compiles this file and not the kernels.
#include "tremor/response/frequency_response.hpp"

#include "tremor/model/defaults.hpp"
#include "tremor/response/grid_error.hpp"
#include "tremor/response/time_domain.hpp"

#include <cmath>
#include <stdexcept>

namespace tremor {

std::vector<double> frequency_grid(double lo, double hi, double step) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && hi >= lo))
    throw GridError("a band with 0 <= low <= high (Hz)", "low " + grid_number(lo) + ", high " + grid_number(hi));
  if (!(std::isfinite(step) && step > 0)) throw GridError("a positive step (Hz)", "a step of " + grid_number(step));
  const double points = defaults::grid_point_count(lo, hi, step);
  if (!(points <= defaults::max_grid_points)) throw GridError(defaults::grid_limit_text(), defaults::grid_size_text(points));
  if (hi > defaults::max_frequency_hz) throw GridError("a high end of at most " + defaults::max_frequency_text(), grid_number(hi) + " Hz");
  if (hi > lo && points < 2)
    throw GridError("a step of at most the band's width (" + grid_number(hi - lo) + " Hz)", "a step of " + grid_number(step) + " Hz");
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(points));
  for (long i = 0; i < static_cast<long>(points); ++i) {
    const double f = lo + static_cast<double>(i) * step;
    if (!out.empty() && !(f > out.back()))
      throw GridError("a step that doubles resolve near " + grid_number(hi) + " Hz (distinct frequencies)",
                      "a step of " + grid_number(step) + " Hz, which repeats " + grid_number(f) + " Hz");
    out.push_back(f);
  }
  return out;
}

void check_time_grid(double duration_s, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0)) throw GridError("a positive time step (s)", grid_number(dt_s));
  if (!(std::isfinite(duration_s) && duration_s > 0)) throw GridError("a positive duration (s)", grid_number(duration_s));
  if (dt_s > duration_s)
    throw GridError("a time step of at most the duration (" + grid_number(duration_s) + " s)", grid_number(dt_s));
  const double samples = std::ceil(duration_s / dt_s) + 1.0;  // at least what simulate and impulse_responses size
  if (!(samples <= defaults::max_time_samples))
    throw GridError("at most " + std::to_string(static_cast<long long>(defaults::max_time_samples)) + " time samples",
                    defaults::count_text(samples) + " samples (" + grid_number(duration_s) + " s every " +
                        grid_number(dt_s) + " s)");
}

}  // namespace tremor
