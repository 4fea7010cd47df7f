// libFuzzer harness: analysis problem files (tremor::load_analysis_problem). The bytes are written
// as problem.json beside a copy of the shipped models, which the seeds name as "models/...".
#include "fuzz_support.hpp"

#include "tremor/io/analysis_problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = tremor::fuzz::Workspace::instance().write_problem(data, size);
  tremor::fuzz::expect_only_user_errors([&] { (void)tremor::load_analysis_problem(path); });
  return 0;
}
