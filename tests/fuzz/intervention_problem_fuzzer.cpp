// libFuzzer harness: intervention problem files (tremor::load_intervention_problem), the one format
// of `tremor evaluate`, `sweep` and `optimise`. Built three times, as the evaluate, sweep and
// optimise harnesses, each started from the shipped problems of its command (its seed corpus).
// The bytes are written as problem.json beside a copy of the shipped models.
#include "fuzz_support.hpp"

#include "tremor/io/intervention_problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = tremor::fuzz::Workspace::instance().write_problem(data, size);
  tremor::fuzz::expect_only_user_errors([&] { (void)tremor::load_intervention_problem(path); });
  return 0;
}
