// Shared by the libFuzzer harnesses of the loaders (tests/fuzz/*_fuzzer.cpp).
//
// A harness hands the fuzzer's bytes to one loader. The user's errors (InputError, ModelError,
// DesignError) are the expected answer to bad input; anything else that leaves the loader (another
// exception, a crash, a sanitizer report) is a finding: the harness prints it and aborts, so that
// libFuzzer saves the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <typeinfo>

namespace tremor::fuzz {

/// Runs `load`; returns normally for success or a user's error, aborts for anything else.
template <class Load>
void expect_only_user_errors(Load&& load);

/// A private folder on tmpfs (or the system's temporary folder) holding a copy of the shipped
/// models in models/, so that a problem file written there finds "models/corie2019_default.json"
/// as the shipped problems do. Made once per process, removed at exit.
class Workspace {
 public:
  static Workspace& instance();
  /// Writes the bytes as <folder>/problem.json and returns that path.
  const std::string& write_problem(const std::uint8_t* data, std::size_t size);
  const std::string& folder() const { return folder_; }

 private:
  Workspace();
  ~Workspace();
  std::string folder_, problem_path_;
};

/// Removes the Workspace's folder, if there is one (at a finding, before the process ends).
void remove_workspace();
/// Prints "finding: <what>" and aborts (libFuzzer then saves the input).
[[noreturn]] void report_finding(const std::string& kind, const std::string& what);
/// A refusal that names the user's input: InputError, ModelError or DesignError.
bool is_user_error(const std::exception& e);
/// "fuzz <harness>: the shipped seeds load" sets TREMOR_FUZZ_SEEDS_MUST_LOAD=1: then a user's
/// error is a finding too.
bool seeds_must_load();
/// The exception's dynamic type, demangled.
std::string type_name(const std::exception& e);

template <class Load>
void expect_only_user_errors(Load&& load) {
  try {
    load();
  } catch (const std::exception& e) {
    if (!is_user_error(e)) report_finding("a loader let " + type_name(e) + " escape", e.what());
    if (seeds_must_load()) report_finding("a shipped seed was refused", e.what());
  } catch (...) {
    report_finding("a loader let a non-standard exception escape", "");
  }
}

}  // namespace tremor::fuzz
