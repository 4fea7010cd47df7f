#include "fuzz_support.hpp"

#include "tremor/interventions/intervention.hpp"
#include "tremor/model/limb_model.hpp"
#include "tremor/problem/input_error.hpp"

#include <cxxabi.h>
#include <sanitizer/common_interface_defs.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <typeinfo>

namespace fs = std::filesystem;

namespace tremor::fuzz {

bool is_user_error(const std::exception& e) {
  return dynamic_cast<const InputError*>(&e) != nullptr || dynamic_cast<const ModelError*>(&e) != nullptr ||
         dynamic_cast<const DesignError*>(&e) != nullptr;
}

void report_finding(const std::string& kind, const std::string& what) {
  std::fprintf(stderr, "\n==== finding: %s: %s\n", kind.c_str(), what.c_str());
  std::fflush(stderr);
  remove_workspace();
  std::abort();
}

bool seeds_must_load() {
  static const bool must = [] {
    const char* v = std::getenv("TREMOR_FUZZ_SEEDS_MUST_LOAD");
    return v != nullptr && std::string(v) == "1";
  }();
  return must;
}

std::string type_name(const std::exception& e) {
  int status = 0;
  char* name = abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status);
  std::string out = status == 0 && name != nullptr ? name : typeid(e).name();
  std::free(name);
  return out;
}

namespace {

// The folder to remove at a finding, where no destructor runs: set while the Workspace lives.
std::string* workspace_folder = nullptr;

}  // namespace

void remove_workspace() {
  if (workspace_folder == nullptr) return;
  std::error_code ec;
  fs::remove_all(*workspace_folder, ec);
}

Workspace& Workspace::instance() {
  static Workspace w;
  return w;
}

Workspace::Workspace() {
  std::error_code ec;
  const fs::path shm("/dev/shm");
  const fs::path base = fs::is_directory(shm, ec) ? shm : fs::temp_directory_path();
  std::string pattern = (base / "tremor-fuzz-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    std::perror("tremor fuzz: mkdtemp");
    std::abort();
  }
  folder_ = pattern;
  problem_path_ = (fs::path(folder_) / "problem.json").string();
  // The files shipped problems name beside the problem: the models, and patients' measurements.
  for (const char* folder : {"models", "measurements"})
    fs::copy(fs::path(TREMOR_SOURCE_DIR) / "problems" / folder, fs::path(folder_) / folder, fs::copy_options::recursive);
  workspace_folder = &folder_;
  // A sanitizer's report ends the process without destructors; remove the folder then too.
  __sanitizer_set_death_callback(remove_workspace);
}

Workspace::~Workspace() {
  remove_workspace();
  workspace_folder = nullptr;
}

const std::string& Workspace::write_problem(const std::uint8_t* data, std::size_t size) {
  std::ofstream out(problem_path_, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::perror("tremor fuzz: writing the problem file");
    std::abort();
  }
  return problem_path_;
}

}  // namespace tremor::fuzz
