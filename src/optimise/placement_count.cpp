// placement_count (declared in placement_search.hpp) on its own: the io layer counts a search's
// placements before accepting it, and needs nothing of the search itself for that.
#include "tremor/optimise/placement_search.hpp"

#include <algorithm>
#include <vector>

namespace tremor {

double placement_count(const SearchSpec& spec) {
  // e[j]: the number of ways to place j distinct candidates (elementary symmetric sums of the
  // candidates' option counts), all in floating point so that no count can overflow.
  const auto most = static_cast<std::size_t>(std::max(0, spec.max_devices));
  std::vector<double> e(most + 1, 0.0);
  e[0] = 1.0;
  for (const auto& c : spec.candidates) {
    const double n = static_cast<double>(c.places.size());
    const int k = c.kind == InterventionKind::muscle_gain ? c.max_places : 1;
    double options = 0, binomial = 1;  // sum over s = 1..k of C(n, s)
    for (int size = 1; size <= k && size <= n; ++size) {
      binomial *= (n - size + 1) / size;
      options += binomial;
    }
    for (std::size_t j = most; j >= 1; --j) e[j] += e[j - 1] * options;
  }
  double total = 0;
  for (std::size_t j = 1; j <= most; ++j) total += e[j];
  return total;
}

}  // namespace tremor
