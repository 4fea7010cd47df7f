// The NLopt algorithm names the tool accepts (declared in optimiser.hpp), apart from the adapter:
// the io layer checks a problem's algorithm with these alone.
#include "tremor/optimise/optimiser.hpp"

#include <nlopt.h>

namespace tremor {

std::vector<std::string> offered_nlopt_algorithms() {
  return {"LN_BOBYQA", "LN_COBYLA", "LN_NELDERMEAD", "LD_MMA", "LD_SLSQP", "LD_LBFGS", "GN_DIRECT_L", "GN_CRS2_LM", "G_MLSL_LDS"};
}

bool known_nlopt_algorithm(const std::string& name) { return static_cast<int>(nlopt_algorithm_from_string(name.c_str())) >= 0; }

std::string nlopt_algorithm_list() {
  std::string list;
  for (const auto& a : offered_nlopt_algorithms()) list += (list.empty() ? "" : ", ") + a;
  return list;
}

}  // namespace tremor
