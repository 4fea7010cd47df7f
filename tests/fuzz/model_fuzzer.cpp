// libFuzzer harness: limb-model files (tremor::parse_model, which load_model calls on a file's
// text). A model that loads must also survive its own round trip: model_to_json, parsed again,
// loads and writes the same text.
#include "fuzz_support.hpp"

#include "tremor/io/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tremor::fuzz::expect_only_user_errors([&] {
    const tremor::LimbModel model = tremor::parse_model(text, "fuzz-model.json");
    const std::string written = tremor::model_to_json(model);
    std::string again;
    try {
      again = tremor::model_to_json(tremor::parse_model(written, "round-trip.json"));
    } catch (const std::exception& e) {
      tremor::fuzz::report_finding("a refusal of a model it had loaded, once written back", e.what());
    }
    if (again != written) tremor::fuzz::report_finding("a model whose written text changes on a round trip", written);
  });
  return 0;
}
