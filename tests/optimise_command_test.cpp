#include "test_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace tremor;
namespace fs = std::filesystem;

TEST_CASE("tremor optimise: the same problem and seed give the same ranking.json, on one thread or two", "[optimise-cli]") {
  const std::string dir = test::temp_dir("optimise");
  const std::string problem = test::source_path("problems/default.json");
  const auto a = test::run_cli("optimise \"" + problem + "\" --out \"" + dir + "/a\" --no-plots --quiet");
  const auto b = test::run_cli("optimise \"" + problem + "\" --out \"" + dir + "/b\" --no-plots --quiet --threads 1");
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const std::string ja = test::read_text(dir + "/a/ranking.json"), jb = test::read_text(dir + "/b/ranking.json");
  CHECK(!ja.empty());
  CHECK(ja == jb);
  const nlohmann::json j = nlohmann::json::parse(ja);
  for (const char* key : {"baseline_objective", "placements"}) CHECK(j.contains(key));
  REQUIRE(j["placements"].size() == 128);
  const auto& best = j["placements"][0];
  for (const char* key : {"interventions", "objective", "reduction_percent", "status", "harmful"}) CHECK(best.contains(key));
  CHECK(best["label"] == "orthosis@WRUD");
  CHECK(best["reduction_percent"].get<double>() == Approx(16.4866).epsilon(1e-4));
  // Sorted best first.
  for (std::size_t i = 1; i < j["placements"].size(); ++i)
    CHECK(j["placements"][i]["objective"].get<double>() >= j["placements"][i - 1]["objective"].get<double>() * (1 - 1e-9));
  for (const char* f : {"ranking.md", "ranking.csv", "tremor_band.csv", "reduction.csv"}) CHECK(fs::exists(dir + "/a/" + f));
  // An existing folder is refused and left as it was.
  const auto again = test::run_cli("optimise \"" + problem + "\" --out \"" + dir + "/a\" --no-plots --quiet");
  CHECK(again.exit_code == 1);
  CHECK_THAT(again.err, Catch::Contains("exists; choose another --out or pass --force to replace it"));
  CHECK(test::read_text(dir + "/a/ranking.json") == ja);
  fs::remove_all(dir);
}

TEST_CASE("tremor optimise refuses a problem without candidates, and a bad library", "[optimise-cli]") {
  const std::string dir = test::temp_dir("optimise-bad");
  const auto r = test::run_cli("optimise \"" + test::source_path("problems/evaluate_example.json") + "\" --out \"" + dir + "/x\" --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: " + test::source_path("problems/evaluate_example.json") +
                     ": /candidates: expected a list of candidate interventions for optimise, found none\n");
  CHECK_FALSE(fs::exists(dir + "/x"));
  const auto l = test::run_cli("optimise \"" + test::source_path("problems/default.json") + "\" --out \"" + dir + "/y\" --library cplex --quiet");
  CHECK(l.exit_code == 2);
  CHECK(l.err == "tremor: error: --library: expected nlopt or ipopt, found 'cplex'\n");
  fs::remove_all(dir);
}

// At 1 and 4 threads (2, the default, is what every other optimise test and the committed results
// run at; a further run here would cost the sanitized suite a third more for no new interleaving).
TEST_CASE("every shipped optimise problem: ranking.json is byte-identical at 1 and 4 threads", "[optimise-cli][threads]") {
  const std::string dir = test::temp_dir("optimise-threads");
  for (const char* name : {"default", "inertia", "stiffness_orthosis", "utensil", "toxin", "robust_postures", "nlopt_vs_ipopt", "absorber", "absorber_gebai"}) {
    const std::string problem = test::source_path(std::string("problems/") + name + ".json");
    std::string first;
    for (int threads : {1, 4}) {
      const std::string out = dir + "/" + name + "_" + std::to_string(threads);
      const auto r = test::run_cli("optimise \"" + problem + "\" --out \"" + out + "\" --no-plots --quiet --threads " + std::to_string(threads));
      INFO(name << " at " << threads << " threads: " << r.err);
      REQUIRE(r.exit_code == 0);
      const std::string ranking = test::read_text(out + "/ranking.json");
      REQUIRE(!ranking.empty());
      if (threads == 1) first = ranking;
      else CHECK(ranking == first);
    }
  }
  fs::remove_all(dir);
}
