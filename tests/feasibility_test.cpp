// One feasibility rule across the search, its reports and `tremor evaluate`: the problem's
// tolerance decides what is feasible, feasible placements rank first, and a constraint at its
// limit reads "active"; harmful means that no feasible amount helps.
#include "test_support.hpp"

#include "tremor/io/intervention_problem.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/optimise/optimiser.hpp"
#include "tremor/optimise/placement_search.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace tremor;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json read_json_file(const std::string& path) {
  REQUIRE(fs::exists(path));
  return json::parse(test::read_text(path));
}

/// A shipped problem with its model paths made absolute, so that it can be written elsewhere.
json relocated(const std::string& name) {
  json d = json::parse(test::read_text(test::source_path("problems/" + name + ".json")));
  d["model"] = test::source_path("problems/" + d["model"].get<std::string>());
  return d;
}

}  // namespace

TEST_CASE("a search whose placements end beyond the tolerance ranks the feasible ones first; JSON, table, Best and summary agree",
          "[feasibility][optimise-cli]") {
  const std::string dir = test::temp_dir("feasibility-rank");
  // LD_MMA ends many toxin placements a few 1e-5 N over the weakness budget: with the default
  // tolerance (1e-9) they are infeasible and must not rank.
  const auto r = test::run_cli("optimise \"" + test::source_path("problems/toxin.json") + "\" --algorithm LD_MMA --out \"" + dir +
                               "/out\" --no-plots");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json j = read_json_file(dir + "/out/ranking.json");
  CHECK(j["constraints"]["tolerance"] == 1e-9);
  const json& ps = j["placements"];
  std::size_t ranked = 0, unranked = 0;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const json& p = ps[k];
    const bool within = p["constraint_margin"].get<double>() >= -1e-9;
    CHECK(p["feasible"] == within);
    if (!p["rank"].is_null()) {
      CHECK(unranked == 0);  // every ranked placement comes before every unranked one
      CHECK(p["rank"] == static_cast<int>(++ranked));
      CHECK(within);
      if (k > 0) CHECK(p["objective"].get<double>() >= ps[k - 1]["objective"].get<double>() * (1 - 1e-9));
    } else {
      ++unranked;
    }
  }
  CHECK(j["ranked_count"] == ranked);
  // The fault this guards against: infeasible placements ranked 1-7. There must be some here.
  REQUIRE(unranked > 0);
  REQUIRE(ranked > 0);
  std::string best;
  for (const json& p : ps)
    if (!p["rank"].is_null() && !p["harmful"].get<bool>()) {
      best = p["label"];
      break;
    }
  CHECK(j["best"] == best);
  const std::string md = test::read_text(dir + "/out/ranking.md");
  CHECK(md.find("**Best: " + best + "**") != std::string::npos);
  CHECK(md.find("| 1 | " + best) != std::string::npos);
  CHECK(md.find(std::to_string(unranked) + " of " + std::to_string(ps.size()) + " placements are not ranked") != std::string::npos);
  const std::string csv = test::read_text(dir + "/out/ranking.csv");
  CHECK(csv.find("\n," + ps[ps.size() - 1]["label"].get<std::string>() + ",") != std::string::npos);  // no rank in the CSV either
  CHECK(r.err.find("optimise: best " + best + ",") != std::string::npos);
  CHECK(r.err.find(std::to_string(unranked) + " outside the constraints or failed") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("evaluate at the optimiser's own amounts is feasible, its binding constraint active", "[feasibility][intervention-cli]") {
  const std::string dir = test::temp_dir("feasibility-evaluate");
  const auto o = test::run_cli("optimise \"" + test::source_path("problems/toxin.json") + "\" --out \"" + dir + "/opt\" --no-plots --quiet");
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  const json ranking = read_json_file(dir + "/opt/ranking.json");
  const json& best = ranking["placements"][0];
  REQUIRE(best["label"] == ranking["best"]);
  // The problem again, with the best placement's amounts as fixed interventions.
  json problem = relocated("toxin");
  problem.erase("candidates");
  problem.erase("search");
  problem["interventions"] = json::array();
  for (const json& iv : best["interventions"]) {
    REQUIRE(iv["kind"] == "muscle_gain");
    problem["interventions"].push_back({{"kind", "muscle_gain"}, {"muscle", iv["where"]}, {"reduction", iv["variables"][0]["value"]}});
  }
  const std::string path = dir + "/evaluate_best.json";
  test::write_text(path, problem.dump(1));
  const auto e = test::run_cli("evaluate \"" + path + "\" --out \"" + dir + "/eval\" --no-plots --quiet");
  INFO(e.err);
  REQUIRE(e.exit_code == 0);
  const json ev = read_json_file(dir + "/eval/evaluation.json");
  const json& all = ev["designs"][0];
  CHECK(all["feasible"] == true);
  bool active = false;
  for (const json& c : all["constraints"]) {
    CHECK(c["state"] != "violated");
    active = active || c["state"] == "active";
  }
  CHECK(active);  // the weakness budget binds at the optimum
  CHECK(ev["constraints_spec"]["tolerance"] == 1e-9);
  const std::string md = test::read_text(dir + "/eval/report.md");
  CHECK(md.find("violated") == md.find("violated above it"));  // only in the sentence that defines the states
  CHECK(md.find("| active |") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("constraint states against the tolerance", "[feasibility]") {
  CHECK(constraint_state(-1.0, 1e-9) == ConstraintState::satisfied);
  CHECK(constraint_state(-1e-10, 1e-9) == ConstraintState::active);
  CHECK(constraint_state(5e-10, 1e-9) == ConstraintState::active);
  CHECK(constraint_state(2e-9, 1e-9) == ConstraintState::violated);
  CHECK(constraint_state(std::nan(""), 1e-9) == ConstraintState::violated);
  CHECK(within_tolerance(Eigen::Vector2d(-1, 1e-9), 1e-9));
  CHECK_FALSE(within_tolerance(Eigen::Vector2d(-1, 1.1e-9), 1e-9));
}

TEST_CASE("a stiffness that raises tremor at every feasible amount is harmful, though infeasible amounts would lower it",
          "[feasibility][search]") {
  // The shipped spring problem: at FPS and WFE the voluntary limit allows only small springs, all
  // of which raise tremor; the probes at 50% and 100% of the range are infeasible and lower it.
  const InterventionProblem problem = load_intervention_problem(test::source_path("problems/stiffness_orthosis.json"));
  const SearchInputs in = search_inputs(problem);
  const SearchResult r = search_placements(in);
  for (const char* dof : {"FPS", "WFE"}) {
    const std::string label = std::string("spring@") + dof;
    const auto it = std::find_if(r.placements.begin(), r.placements.end(), [&](const PlacementResult& p) { return p.label == label; });
    REQUIRE(it != r.placements.end());
    INFO(label);
    CHECK(it->harmful);
    CHECK(it->ranked());
    CHECK(it->worst_increase_percent > 0);
    // The evidence the old rule was fooled by: the full-range probe is infeasible and lowers tremor.
    const PostureSetEvaluator ev(in.models, it->design, in.objective, in.constraints, false);
    const Eigen::VectorXd top = it->design.upper_bounds();
    Eigen::VectorXd c;
    ev.constraints(top, c, nullptr);
    CHECK_FALSE(within_tolerance(c, in.constraints.tolerance));
    CHECK(ev.objective(top) < r.baseline_objective);
  }
  // WRUD helps: not harmful, ranked first.
  CHECK(r.placements.front().label == "spring@WRUD");
  CHECK_FALSE(r.placements.front().harmful);
}

TEST_CASE("a fixed amount (lower = upper) is evaluated, not optimised, and gives finite numbers", "[feasibility][search]") {
  for (const char* library : {"nlopt", "ipopt"}) {
    // f(x, y) = (x - 1)^2 + (y - 2)^2 with y fixed at 0.5: the optimum is x = 1.
    OptimisationProblem p;
    p.lower = Eigen::Vector2d(-5, 0.5);
    p.upper = Eigen::Vector2d(5, 0.5);
    p.start = Eigen::Vector2d(0, 0.5);
    p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
      if (g) *g = Eigen::Vector2d(2 * (x(0) - 1), 2 * (x(1) - 2));
      return (x(0) - 1) * (x(0) - 1) + (x(1) - 2) * (x(1) - 2);
    };
    OptimiserSpec spec;
    spec.library = library;
    INFO(library);
    const OptimiserResult r = minimise(p, spec);
    CHECK(usable(r.status));
    CHECK(r.x(0) == Approx(1.0).margin(1e-6));
    CHECK(r.x(1) == 0.5);
    CHECK(r.objective == Approx(2.25).margin(1e-9));
    // Everything fixed: one evaluation, converged, the bounds' value.
    OptimisationProblem q = p;
    q.lower(0) = q.upper(0) = q.start(0) = 3.0;
    const OptimiserResult s = minimise(q, spec);
    CHECK(s.status == OptimiserStatus::converged);
    CHECK(s.objective == Approx(4.0 + 2.25));
    CHECK(s.evaluations == 1);
  }
  // Through the command: a utensil whose mass is fixed at 0.3 kg ranks (or not) with finite numbers.
  const std::string dir = test::temp_dir("feasibility-fixed");
  json problem = relocated("utensil");
  problem["candidates"][0]["mass_kg"] = {{"lower", 0.3}, {"upper", 0.3}};
  test::write_text(dir + "/fixed.json", problem.dump(1));
  const auto r = test::run_cli("optimise \"" + dir + "/fixed.json\" --out \"" + dir + "/out\" --no-plots --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json j = read_json_file(dir + "/out/ranking.json");
  const json& p = j["placements"][0];
  CHECK(p["objective"].is_number());
  CHECK(p["reduction_percent"].is_number());
  CHECK(p["interventions"][0]["variables"][0]["value"] == 0.3);
  CHECK(p["status"] == "converged");
  fs::remove_all(dir);
}

TEST_CASE("a search beyond the placement limit is refused before it starts, with its count", "[feasibility][optimise-cli]") {
  const std::string dir = test::temp_dir("feasibility-explosion");
  json problem = relocated("toxin");
  problem["candidates"][0]["muscles"] = "all";
  problem["candidates"][0]["max_muscles"] = 15;  // every subset of the 15 muscles: 32767 placements
  test::write_text(dir + "/all15.json", problem.dump(1));
  const auto r = test::run_cli("optimise \"" + dir + "/all15.json\" --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("all15.json") != std::string::npos);
  CHECK(r.err.find("32767 placements") != std::string::npos);
  CHECK(r.err.find("at most 5000") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/out"));
  // The count itself, in closed form: sum over k <= 3 of C(15, k) = 15 + 105 + 455.
  SearchSpec s;
  Candidate c;
  c.kind = InterventionKind::muscle_gain;
  c.places.assign(15, "m");
  c.max_places = 3;
  s.candidates = {c};
  CHECK(placement_count(s) == 575);
  fs::remove_all(dir);
}

TEST_CASE("an unknown NLopt algorithm, or one named with the Ipopt library, is refused with its pointer or option", "[feasibility][optimise-cli]") {
  const std::string dir = test::temp_dir("feasibility-algorithm");
  json problem = relocated("default");
  problem["search"]["optimiser"]["algorithm"] = "LD_FOO";
  test::write_text(dir + "/foo.json", problem.dump(1));
  auto r = test::run_cli("optimise \"" + dir + "/foo.json\" --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/search/optimiser/algorithm") != std::string::npos);
  CHECK(r.err.find("LD_FOO") != std::string::npos);
  r = test::run_cli("optimise \"" + test::source_path("problems/default.json") + "\" --algorithm LD_FOO --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--algorithm: expected an NLopt algorithm name") != std::string::npos);
  r = test::run_cli("optimise \"" + test::source_path("problems/utensil.json") + "\" --algorithm LD_MMA --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--algorithm: expected no NLopt algorithm with the Ipopt library") != std::string::npos);
  problem = relocated("utensil");
  problem["search"]["optimiser"]["algorithm"] = "LD_MMA";
  test::write_text(dir + "/ipopt_mma.json", problem.dump(1));
  r = test::run_cli("optimise \"" + dir + "/ipopt_mma.json\" --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/search/optimiser/algorithm") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

TEST_CASE("an intervention problem must state its objective: none is guessed", "[feasibility][problem]") {
  const std::string dir = test::temp_dir("feasibility-objective");
  json problem = relocated("default");
  problem.erase("objective");
  test::write_text(dir + "/none.json", problem.dump(1));
  auto r = test::run_cli("optimise \"" + dir + "/none.json\" --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("none.json") != std::string::npos);
  CHECK(r.err.find("/objective: expected an objective") != std::string::npos);
  problem = relocated("default");
  problem["objective"].erase("output");
  test::write_text(dir + "/no_output.json", problem.dump(1));
  r = test::run_cli("evaluate \"" + dir + "/no_output.json\" --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/objective") != std::string::npos);
  CHECK(r.err.find("\"output\"") != std::string::npos);
  problem["objective"]["output"] = json::object();
  test::write_text(dir + "/empty_output.json", problem.dump(1));
  r = test::run_cli("evaluate \"" + dir + "/empty_output.json\" --out \"" + dir + "/out\" --no-plots --quiet");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/objective/output") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}
