// The documentation names only commands that exist: every `tremor <command>` in the README, the
// architecture notes, the JSON Schemas and the reports' own prose answers --help.
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <set>

namespace fs = std::filesystem;
using namespace tremor;

namespace {

std::set<std::string> commands_named_in(const std::string& text) {
  std::set<std::string> out;
  // `tremor NAME` in Markdown code (prose says "tremor" without backticks).
  const std::regex pattern("`tremor ([a-z][a-z-]*)");
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it) out.insert((*it)[1].str());
  return out;
}

}  // namespace

TEST_CASE("every command the documentation names exists and answers --help", "[docs][cli]") {
  std::vector<std::string> files{"README.md", "ARCHITECTURE.md"};
  for (const auto& e : fs::directory_iterator(test::source_path("problems/schema"))) files.push_back("problems/schema/" + e.path().filename().string());
  for (const auto& e : fs::directory_iterator(test::source_path("src/report"))) files.push_back("src/report/" + e.path().filename().string());
  std::set<std::string> named;
  for (const auto& f : files)
    for (const auto& c : commands_named_in(test::read_text(test::source_path(f)))) named.insert(c);
  // The extraction is not vacuous: the README names the main job's command.
  REQUIRE(named.count("optimise") == 1);
  REQUIRE(named.size() >= 5);
  for (const auto& c : named) {
    INFO("tremor " << c << " --help");
    const auto r = test::run_cli(c + " --help");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("Usage: tremor " + c + " ") != std::string::npos);
  }
  // A name that is not a command gets the top-level usage instead, so the check above can fail.
  CHECK(test::run_cli("search --help").out.find("Usage: tremor search ") == std::string::npos);
}
