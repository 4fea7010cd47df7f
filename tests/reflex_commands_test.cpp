// The reflex loop from the command line (issue "reflex loop"): the closed-loop ranking against its
// committed results and, in open loop, against the default problem's; a design that destabilises
// the loop refused; the core commands' loop options.
#include "test_support.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace tremor;

TEST_CASE("problems/default_reflex.json: the committed closed-loop ranking is a fresh run's, and its open loop is the default's", "[reflex][results]") {
  const std::string dir = test::temp_dir("default-reflex");
  const auto r = test::run_cli("optimise \"" + test::source_path("problems/default_reflex.json") + "\" --out \"" + dir + "/out\" --no-plots --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json fresh = nlohmann::json::parse(test::read_text(dir + "/out/ranking.json"));
  const nlohmann::json committed = nlohmann::json::parse(test::read_text(test::source_path("results/default_reflex/ranking.json")));
  CHECK(fresh["best"] == committed["best"]);
  CHECK(fresh["loop"]["spindle_scale"].get<double>() == Approx(committed["loop"]["spindle_scale"].get<double>()).epsilon(1e-9));
  CHECK(fresh["loop"]["margin"].get<double>() == Approx(2 * fresh["loop"]["spindle_scale"].get<double>()).epsilon(1e-12));
  REQUIRE(fresh["placements"].size() == committed["placements"].size());
  for (std::size_t i = 0; i < fresh["placements"].size(); ++i) {
    CHECK(fresh["placements"][i]["label"] == committed["placements"][i]["label"]);
    CHECK(fresh["placements"][i]["reduction_percent"].get<double>() ==
          Approx(committed["placements"][i]["reduction_percent"].get<double>()).epsilon(1e-6));
  }
  REQUIRE(fresh["loop_comparison"].size() == committed["loop_comparison"].size());
  for (std::size_t i = 0; i < fresh["loop_comparison"].size(); ++i) {
    const auto& a = fresh["loop_comparison"][i];
    const auto& b = committed["loop_comparison"][i];
    CHECK(a["placement"] == b["placement"]);
    CHECK(a["sign_changes"] == b["sign_changes"]);
    CHECK(a["margin_ratio"].get<double>() == Approx(b["margin_ratio"].get<double>()).epsilon(1e-6));
  }
  // The same search in open loop is the default problem's (same model numbers, loop open): every
  // placement's reduction as committed in results/default.
  const nlohmann::json open_default = nlohmann::json::parse(test::read_text(test::source_path("results/default/ranking.json")));
  std::map<std::string, double> reductions;
  for (const auto& p : open_default["placements"]) reductions[p["label"].get<std::string>()] = p["reduction_percent"].get<double>();
  REQUIRE(fresh["open_loop"]["placements"].size() == open_default["placements"].size());
  for (const auto& p : fresh["open_loop"]["placements"]) {
    INFO(p["label"]);
    CHECK(p["reduction_percent"].get<double>() == Approx(reductions.at(p["label"].get<std::string>())).epsilon(1e-6));
  }
  // The closed loop changes the answer's numbers: the reflexes amplify the 6 Hz tremor here (the
  // default problem's own input is scaled to a patient's tremor, so compare with this run's open loop).
  CHECK(fresh["baseline_objective"].get<double>() > 1.1 * fresh["open_loop"]["baseline_objective"].get<double>());
  fs::remove_all(dir);
}

TEST_CASE("evaluate refuses a design that destabilises the closed loop, with the reason, and writes nothing", "[reflex]") {
  const std::string dir = test::temp_dir("reflex-unstable");
  nlohmann::json p = nlohmann::json::parse(test::read_text(test::source_path("problems/default_reflex.json")));
  p["model"] = test::source_path("problems/models/corie2019_default_reflex.json");
  p["reflex"]["margin_fraction"] = 0.9995;  // ECU weakened by half lowers the margin by 0.2%: beyond it
  p["constraints"].erase("min_reflex_margin");
  p["interventions"] = nlohmann::json::parse(R"([{"kind": "muscle_gain", "muscle": "ECU", "reduction": {"value": 0.5, "lower": 0, "upper": 0.5}}])");
  test::write_text(dir + "/p.json", p.dump());
  const auto r = test::run_cli("evaluate \"" + dir + "/p.json\" --out \"" + dir + "/out\" --quiet");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("design 'all interventions': the closed reflex loop is unstable at kP = 0.5678"));
  CHECK_THAT(r.err, Catch::Contains("2 poles in the right half-plane"));
  CHECK_FALSE(fs::exists(dir + "/out"));
  // At half the margin the same design is evaluated, with its margin in the report.
  p["reflex"]["margin_fraction"] = 0.5;
  test::write_text(dir + "/p.json", p.dump());
  const auto ok = test::run_cli("evaluate \"" + dir + "/p.json\" --out \"" + dir + "/out\" --quiet --no-plots");
  INFO(ok.err);
  REQUIRE(ok.exit_code == 0);
  CHECK_THAT(test::read_text(dir + "/out/report.md"), Catch::Contains("**Reflex loop:** closed"));
  fs::remove_all(dir);
}

TEST_CASE("core commands close the loop on request: modes reports the margin, response refuses a scale beyond it", "[reflex]") {
  const std::string model = test::source_path("problems/models/lab_posture_1.json");
  const auto m = test::run_cli("modes --model \"" + model + "\" --loop closed --margin-fraction 0.5 --format json");
  REQUIRE(m.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(m.out);
  CHECK(j["reflex_loop"]["margin"].get<double>() == Approx(0.555753).epsilon(1e-5));
  CHECK(j["reflex_loop"]["spindle_scale"].get<double>() == Approx(0.5 * j["reflex_loop"]["margin"].get<double>()).epsilon(1e-12));
  CHECK(j["reflex_loop"]["unstable_poles"] == 0);
  const auto beyond = test::run_cli("response --model \"" + model + "\" --loop closed --spindle-scale 0.6 --freq 5");
  CHECK(beyond.exit_code == 2);
  CHECK_THAT(beyond.err, Catch::StartsWith("tremor: error: --spindle-scale: expected a spindle scale below the margin 0.555753"));
  const auto alone = test::run_cli("response --model \"" + model + "\" --spindle-scale 0.2 --freq 5");
  CHECK(alone.exit_code == 2);
  CHECK(alone.err == "tremor: error: --spindle-scale, --margin-fraction: expected --loop closed beside them, found no --loop\n");
  const auto no_feedback = test::run_cli("response --model \"" + test::source_path("problems/models/corie2019_default.json") +
                                         "\" --loop closed --spindle-scale 0.2 --freq 5");
  CHECK(no_feedback.exit_code == 2);
  CHECK_THAT(no_feedback.err, Catch::Contains("expected a model with a feedback block to close"));
  // The loop transfer is a submodel of a model with feedback; at kP = 0 it is zero.
  const auto l = test::run_cli("response --model \"" + model + "\" --loop closed --spindle-scale 0 --tendon-organs off --submodel loop --freq 5");
  REQUIRE(l.exit_code == 0);
  const nlohmann::json loop = nlohmann::json::parse(l.out);
  REQUIRE(loop["magnitude"][0].size() == 7);
  for (const auto& row : loop["magnitude"][0])
    for (const auto& v : row) CHECK(v.get<double>() == 0.0);
}

TEST_CASE("simulate and impulse in closed loop say that the delays were rounded to the step", "[reflex]") {
  const std::string dir = test::temp_dir("reflex-time");
  const std::string model = test::source_path("problems/models/lab_posture_1.json");
  const auto s = test::run_cli("simulate --model \"" + model + "\" --loop closed --margin-fraction 0.5 --muscle FCU --duration 0.5 --out \"" + dir + "/s.csv\"");
  REQUIRE(s.exit_code == 0);
  CHECK_THAT(s.err, Catch::Contains("closed reflex loop, delays rounded to the time step (largest rounding 0.493 ms)"));
  const auto i = test::run_cli("impulse --model \"" + model + "\" --loop closed --margin-fraction 0.25 --duration 1");
  REQUIRE(i.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(i.out);
  CHECK_THAT(j["delays"].get<std::string>(), Catch::StartsWith("closed reflex loop: delays rounded to the time step"));
  CHECK(j["max_delay_rounding_s"].get<double>() == Approx(0.000493343).epsilon(1e-5));
  fs::remove_all(dir);
}
