// `tremor evaluate` and `tremor sweep`: help, results folders (atomic, refused when present),
// the documented JSON keys with the library's numbers, CSV shapes, figures, and every bad problem
// file with its exact message and exit code 2.
#include "test_support.hpp"

#include "tremor/studies/sweep_study.hpp"
#include "tremor/io/intervention_problem.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/report/evaluation_report.hpp"
#include "tremor/report/sweep_report.hpp"
#include "tremor/studies/evaluation_study.hpp"
#include "tremor/studies/patient_input.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

using namespace tremor;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string default_model = test::source_path("problems/models/corie2019_default.json");
const std::string no_jacobian_model = test::source_path("problems/models/lab_posture_1.json");

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// A problem file in `dir` with the given interventions (a JSON array text) on `model`.
std::string write_problem(const std::string& dir, const std::string& name, const std::string& interventions,
                          const std::string& model = default_model) {
  const std::string path = dir + "/" + name + ".json";
  test::write_text(path, "{\n  \"format\": \"tremor-intervention-problem/1\",\n  \"name\": \"" + name + "\",\n  \"model\": \"" + model +
                             "\",\n  \"objective\": {\"output\": {\"dofs\": [\"FPS\", \"WFE\", \"WRUD\"]}, \"frequency\": {\"aggregation\": \"mean\", "
                             "\"band_hz\": {\"low\": 4, \"high\": 12, \"step\": 1}}},\n  \"interventions\": " + interventions + "\n}\n");
  return path;
}

json read_json(const std::string& path) {
  REQUIRE(fs::exists(path));
  return json::parse(test::read_text(path));
}

}  // namespace

TEST_CASE("evaluate and sweep --help explain the command, the problem keys, the outputs and exit codes", "[intervention-cli]") {
  const test::CliResult e = test::run_cli("evaluate --help");
  CHECK(e.exit_code == 0);
  for (const char* word : {"baseline", "reduction", "constraint", "added mass", "weakness", "report_band_hz", "evaluation.json",
                           "tremor.csv", "--out", "--force", "--no-plots", "--gnuplot", "--quiet", "Exit codes", "unphysical"})
    CHECK_THAT(e.out, Catch::Contains(word));
  const test::CliResult s = test::run_cli("sweep --help");
  CHECK(s.exit_code == 0);
  for (const char* word : {"inertia", "damping", "stiffness", "hand mass", "ratio", "0.25, 1 and 4", "sweep.json",
                           "tremor_ratio", "[kind][dof_where_added][scale][frequency][dof_measured]", "objective_ratio",
                           "--scales", "--band", "--no-hand-mass", "--force", "Exit codes", "red worse, blue better"})
    CHECK_THAT(s.out, Catch::Contains(word));
  CHECK(test::run_cli("evaluate").exit_code == 2);  // no problem file
  CHECK(test::run_cli("sweep").exit_code == 2);
}

TEST_CASE("evaluate: evaluation.json has the documented keys and the library's numbers", "[intervention-cli]") {
  const std::string dir = test::temp_dir("evaluate");
  const std::string problem_path = test::source_path("problems/evaluate_example.json");
  const test::CliResult r = test::run_cli("evaluate " + quoted(problem_path) + " --out " + quoted(dir + "/out") + " --no-plots --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const json j = read_json(dir + "/out/evaluation.json");
  CHECK(j.at("format") == "tremor-evaluation-result/1");
  for (const char* key : {"problem", "objective", "constraints_spec", "dofs", "report_frequencies_hz", "baseline", "designs"})
    CHECK(j.contains(key));
  // The command scales the input to the problem's patient (objective/input/match), as here.
  InterventionProblem p = load_intervention_problem(problem_path);
  REQUIRE(p.patient_tremor);
  scale_input_to_patient(p);
  CHECK(j["input_scaling"]["scale"].get<double>() == Approx(p.input_scaling->scale).epsilon(1e-12));
  const DesignEvaluator ev(DesignMap(p.model, p.design), p.objective, p.constraints);
  const Eigen::VectorXd x = p.design.values();
  const double before = ev.objective(Eigen::VectorXd::Zero(x.size())), after = ev.objective(x);
  REQUIRE(j["designs"].size() == 4);  // all together, then each of the three alone
  const json& all = j["designs"][0];
  CHECK(all.at("label") == "all interventions");
  CHECK(all.at("interventions") == json({"joint_impedance@WFE", "point_mass@hand", "muscle_gain@FCU"}));
  CHECK(all.at("objective_before").get<double>() == Approx(before).epsilon(1e-12));
  CHECK(all.at("objective_after").get<double>() == Approx(after).epsilon(1e-12));
  CHECK(all.at("reduction_percent").get<double>() == Approx(100 * (1 - after / before)).epsilon(1e-12));
  CHECK(all.at("added_mass_kg").get<double>() == Approx(0.3));
  CHECK(all.at("weakness_N").get<double>() == Approx(0.2 * 479.8));
  // Constraints: names and values as the library's; satisfied exactly when c <= 0.
  const ConstraintValues c = ev.constraints(x);
  REQUIRE(all.at("constraints").size() == static_cast<std::size_t>(c.values.size()));
  bool feasible = true;
  for (std::size_t i = 0; i < all["constraints"].size(); ++i) {
    const json& ci = all["constraints"][i];
    CHECK(ci.at("name") == c.names[i]);
    CHECK(ci.at("value").get<double>() == Approx(c.values(static_cast<Eigen::Index>(i))).epsilon(1e-12).margin(1e-15));
    CHECK(ci.at("satisfied").get<bool>() == (c.values(static_cast<Eigen::Index>(i)) <= 0));
    feasible = feasible && c.values(static_cast<Eigen::Index>(i)) <= 0;
  }
  CHECK(all.at("feasible").get<bool>() == feasible);
  CHECK(all["constraints"].back().at("name") == "weakness");
  // The hand mass alone: only its variable is on, and its objective is the library's.
  const json& mass = j["designs"][2];
  CHECK(mass.at("label") == "point_mass@hand alone");
  Eigen::VectorXd xm = Eigen::VectorXd::Zero(x.size());
  xm(1) = 0.3;
  CHECK(mass.at("objective_after").get<double>() == Approx(ev.objective(xm)).epsilon(1e-12));
  CHECK(mass["variables"][1].at("value").get<double>() == 0.3);
  CHECK(mass["variables"][0].at("value").get<double>() == 0.0);
  // Tremor per DOF and report frequency (default report band 4-12 Hz every 0.25 Hz: 33).
  const auto nf = j["report_frequencies_hz"].size();
  CHECK(nf == 33);
  REQUIRE(all["tremor_after_rad"].size() == 7);
  CHECK(all["tremor_after_rad"][5].size() == nf);
  TremorObjectiveSpec per_dof = p.objective;
  per_dof.output_weights.resize(0);
  per_dof = resolve(per_dof, p.model);
  const LimbModel modified = DesignMap(p.model, p.design).apply_checked(x);
  const Eigen::MatrixXd t = tremor_per_output(modified, per_dof, j["report_frequencies_hz"].get<std::vector<double>>());
  CHECK(all["tremor_after_rad"][5][16].get<double>() == Approx(t(5, 16)).epsilon(1e-12));  // WFE at 8 Hz
  CHECK(all["tremor_band_mean_after_rad"][5].get<double>() == Approx(t.row(5).mean()).epsilon(1e-12));
  CHECK(j["baseline"]["tremor_band_mean_rad"].size() == 7);
  CHECK(j["baseline"]["hand_tremor_mm"].size() == nf);  // the hand: one output, every report frequency
  CHECK(j["baseline"]["hand_tremor_band_mean_mm"].is_number());
  // tremor.csv: one row per design, DOF and frequency.
  const auto csv = lines_of(test::read_text(dir + "/out/tremor.csv"));
  CHECK(csv.front() == "design,dof,frequency_hz,tremor_before_deg,tremor_after_deg,ratio");
  CHECK(csv.size() == 1 + 4 * 7 * nf);
  for (const char* f : {"report.md", "tremor_band_mean.csv", "tremor_spectrum.csv", "objective_per_frequency.csv", "constraints.csv",
                        "fig_tremor_band_mean.gp"})
    CHECK(fs::exists(dir + "/out/" + f));
  CHECK_FALSE(fs::exists(dir + "/out/fig_tremor_band_mean.png"));  // --no-plots
  const std::string md = test::read_text(dir + "/out/report.md");
  CHECK_THAT(md, Catch::Contains("## Summary") && Catch::Contains("reduction") && Catch::Contains("voluntary WFE"));
  fs::remove_all(dir);
}

TEST_CASE("evaluate: a results folder is refused when it exists, replaced with --force, and drawn with gnuplot",
          "[intervention-cli]") {
  const std::string dir = test::temp_dir("evaluate-force");
  const std::string out = dir + "/out";
  fs::create_directories(out);
  test::write_text(out + "/old.txt", "old");
  const std::string problem = quoted(test::source_path("problems/evaluate_example.json"));
  const test::CliResult refused = test::run_cli("evaluate " + problem + " --out " + quoted(out) + " --quiet");
  CHECK(refused.exit_code == 1);
  CHECK(refused.err == "tremor: error: " + out + " exists; choose another --out or pass --force to replace it\n");
  CHECK(fs::exists(out + "/old.txt"));
  // A folder the tool did not write is not replaced, even with --force.
  const test::CliResult foreign = test::run_cli("evaluate " + problem + " --out " + quoted(out) + " --force --quiet");
  CHECK(foreign.exit_code == 1);
  CHECK_THAT(foreign.err, Catch::Contains(out + " exists and is not a results folder written by tremor"));
  CHECK(fs::exists(out + "/old.txt"));
  fs::remove_all(out);
  REQUIRE(test::run_cli("evaluate " + problem + " --out " + quoted(out) + " --quiet --no-plots").exit_code == 0);
  test::write_text(out + "/old.txt", "old");
  const test::CliResult forced = test::run_cli("evaluate " + problem + " --out " + quoted(out) + " --force");
  INFO(forced.err);
  REQUIRE(forced.exit_code == 0);
  CHECK_FALSE(fs::exists(out + "/old.txt"));
  CHECK_THAT(forced.err, Catch::Contains("evaluate: wrote " + out));
  for (const char* f : {"fig_tremor_band_mean.png", "fig_tremor_band_mean.svg", "fig_tremor_spectrum.png", "fig_objective.png"})
    CHECK(fs::exists(out + "/" + f));
  // No staging folders are left beside it.
  for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename() == "out");
  fs::remove_all(dir);
}

TEST_CASE("evaluate and sweep: every bad problem file gives its exact message and exit code 2", "[intervention-cli]") {
  const std::string dir = test::temp_dir("bad-problems");
  const std::string dofs = "SFE, SAA, SIER, EFE, FPS, WFE, WRUD";
  const std::string muscles = "DELT1, DELT2, DELT3, PECM2, BIClong, BICshort, TRIlong, TRIlat, BRA, BRD, PT, FCR, FCU, ECR, ECU";
  struct Case {
    std::string name, interventions, model, message;
  };
  const std::vector<Case> cases{
      {"unknown_dof", R"([{"kind": "joint_impedance", "dof": "WRIST", "damping": 0.1}])", default_model,
       "/interventions/0/dof: expected a DOF name of the model (" + dofs + "), found 'WRIST'"},
      {"unknown_muscle", R"([{"kind": "muscle_gain", "muscle": "ECRL", "reduction": 0.2}])", default_model,
       "/interventions/0/muscle: expected a muscle name of the model (" + muscles + "), found 'ECRL'"},
      {"bounds_reversed", R"([{"kind": "joint_impedance", "dof": "WFE", "damping": {"value": 0.6, "lower": 0.5, "upper": 0.2}}])",
       default_model, "/interventions/0/damping/upper: expected an upper bound of at least the lower bound (0.5), found 0.2"},
      {"negative_mass", R"([{"kind": "point_mass", "mass_kg": -0.3}])", default_model,
       "/interventions/0/mass_kg: expected a non-negative number, found -0.3"},
      {"negative_mass_value", R"([{"kind": "point_mass", "mass_kg": {"value": -0.3}}])", default_model,
       "/interventions/0/mass_kg/value: expected a non-negative mass (kg), found -0.3"},
      {"missing_jacobian", R"([{"kind": "point_mass", "mass_kg": 0.3}])", no_jacobian_model,
       "/interventions/0: expected a model with a hand Jacobian for a point mass, found none in " + no_jacobian_model +
           " (model 'lab_posture_1')"},
      {"no_interventions", "[]", default_model,
       "/interventions: expected an \"interventions\" list with at least one intervention to evaluate, found none"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const std::string path = write_problem(dir, c.name, c.interventions, c.model);
    const test::CliResult r = test::run_cli("evaluate " + quoted(path) + " --out " + quoted(dir + "/out_" + c.name) + " --quiet");
    CHECK(r.exit_code == 2);
    CHECK(r.err == "tremor: error: " + path + ": " + c.message + "\n");
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(dir + "/out_" + c.name));
    if (c.name != "no_interventions") {  // sweep reads the same file and refuses it the same way
      const test::CliResult s = test::run_cli("sweep " + quoted(path) + " --out " + quoted(dir + "/sweep_" + c.name) + " --quiet");
      CHECK(s.exit_code == 2);
      CHECK(s.err == "tremor: error: " + path + ": " + c.message + "\n");
    }
  }
  // A design that makes the model unphysical (inertia so large that I is numerically singular)
  // is refused naming the problem file, and leaves no folder behind.
  const std::string huge = write_problem(dir, "unphysical", R"([{"kind": "joint_impedance", "dof": "WFE", "inertia": 1e13}])");
  const test::CliResult u = test::run_cli("evaluate " + quoted(huge) + " --out " + quoted(dir + "/out_unphysical") + " --quiet");
  CHECK(u.exit_code == 2);
  CHECK_THAT(u.err, Catch::StartsWith("tremor: error: " + huge +
                                      ": /interventions: expected interventions that keep the model physical, found the design "
                                      "makes the model unphysical (/inertia_kg_m2: expected a positive definite inertia matrix"));
  CHECK_FALSE(fs::exists(dir + "/out_unphysical"));
  const std::string ok = write_problem(dir, "ok", R"([{"kind": "joint_impedance", "dof": "WFE", "damping": 0.01}])");
  const test::CliResult su = test::run_cli("sweep " + quoted(ok) + " --out " + quoted(dir + "/s") + " --quiet --scales 1e13");
  CHECK(su.exit_code == 2);
  CHECK_THAT(su.err, Catch::StartsWith("tremor: error: " + ok + ": /sweep/scales: expected scales whose additions keep the model "
                                       "physical, found the design makes the model unphysical ("));
  // Bad options.
  const test::CliResult neg = test::run_cli("sweep " + quoted(ok) + " --out " + quoted(dir + "/s") + " --quiet --scales 1,-1");
  CHECK(neg.exit_code == 2);
  CHECK(neg.err == "tremor: error: --scales: expected positive multiples of the own diagonal values (for example 0.25,1,4), found -1\n");
  const test::CliResult band = test::run_cli("sweep " + quoted(ok) + " --out " + quoted(dir + "/s") + " --quiet --band 4:12");
  CHECK(band.exit_code == 2);
  CHECK(band.err == "tremor: error: --band: expected LO:HI:STEP in Hz (for example 4:12:0.5), found '4:12'\n");
  CHECK_FALSE(fs::exists(dir + "/s"));
  fs::remove_all(dir);
}

TEST_CASE("sweep: sweep.json has the documented keys, shapes and the library's ratios; options override the file",
          "[intervention-cli]") {
  const std::string dir = test::temp_dir("sweep");
  const std::string problem_path = test::source_path("problems/principles56.json");
  const test::CliResult r = test::run_cli("sweep " + quoted(problem_path) + " --out " + quoted(dir + "/out") + " --no-plots --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json j = read_json(dir + "/out/sweep.json");
  CHECK(j.at("format") == "tremor-sweep-result/1");
  for (const char* key : {"problem", "objective", "kinds", "units", "dofs", "where", "own_diagonal", "scales", "amounts", "frequencies_hz",
                          "baseline_tremor_rad", "baseline_objective", "tremor_ratio", "objective_ratio", "band_ratio", "weighted_dofs",
                          "weighted_dof_weights", "weighted_ratio", "increases", "decreases", "principles"})
    CHECK(j.contains(key));
  CHECK(j["kinds"] == json({"inertia", "damping", "stiffness", "hand_mass"}));
  CHECK(j["units"] == json({"kg m^2", "N m s/rad", "N m/rad", "kg"}));
  CHECK(j["scales"] == json({0.25, 1.0, 4.0}));
  CHECK(j["where"][3] == json({"hand"}));
  const std::size_t nf = j["frequencies_hz"].size();
  CHECK(nf == 17);
  // [kind][dof_where_added][scale][frequency][dof_measured]
  REQUIRE(j["tremor_ratio"].size() == 4);
  CHECK(j["tremor_ratio"][0].size() == 7);
  CHECK(j["tremor_ratio"][3].size() == 1);
  CHECK(j["tremor_ratio"][2][4].size() == 3);
  CHECK(j["tremor_ratio"][2][4][2].size() == nf);
  CHECK(j["tremor_ratio"][2][4][2][6].size() == 7);
  CHECK(j["objective_ratio"][1].size() == 7);
  CHECK(j["objective_ratio"][1][0].size() == 3);
  CHECK(j["baseline_tremor_rad"].size() == nf);
  CHECK(j["baseline_tremor_rad"][0].size() == 7);
  const InterventionProblem p = load_intervention_problem(problem_path);
  const SweepResult s = run_sweep(p.model, p.objective, p.sweep);
  CHECK(j["tremor_ratio"][2][4][2][6][5].get<double>() == Approx(s.tremor_ratio[2][4][2][6][5]).epsilon(1e-13));  // K at FPS x4, 7 Hz, WFE
  CHECK(j["objective_ratio"][2][4][1].get<double>() == Approx(s.objective_ratio[2][4][1]).epsilon(1e-13));
  CHECK(j["objective_ratio"][2][4][1].get<double>() == Approx(1.1809944150).epsilon(1e-8));
  CHECK(j["own_diagonal"][2][4].get<double>() == Approx(p.model.stiffness(4, 4)));
  CHECK(j["amounts"][2][4][2].get<double>() == Approx(4 * p.model.stiffness(4, 4)));
  CHECK(j["baseline_objective"].get<double>() == Approx(s.baseline_objective).epsilon(1e-13));
  CHECK(j["weighted_dofs"] == json({"FPS", "WFE", "WRUD"}));
  CHECK(j["increases"][0]["kind"] == "stiffness");
  CHECK(j["increases"][0]["where"] == "FPS");
  CHECK(j["increases"][0]["frequency_hz"].get<double>() == 7.0);
  CHECK(j["increases"][0]["weighted_ratio"].get<double>() == Approx(1.7257219296).epsilon(1e-8));
  REQUIRE(j["principles"].size() == 2);
  CHECK(j["principles"][0]["id"] == 5);
  CHECK(j["principles"][0]["holds"] == true);
  CHECK(j["principles"][1]["id"] == 6);
  CHECK(j["principles"][1]["holds"] == true);
  // CSVs: the long table and the heatmap matrices.
  const auto long_rows = lines_of(test::read_text(dir + "/out/sweep_tremor_ratio.csv"));
  CHECK(long_rows.front() == "kind,where,scale,amount,frequency_hz,dof_measured,ratio");
  CHECK(long_rows.size() == 1 + (3 * 7 + 1) * 3 * nf * 7);
  const auto heat = lines_of(test::read_text(dir + "/out/heat_band_stiffness_s3.csv"));
  CHECK(heat.size() == 8);
  CHECK(heat.front() == "added_at,SFE,SAA,SIER,EFE,FPS,WFE,WRUD");
  CHECK(test::split_csv_line(heat[5]).front() == "FPS");
  for (const char* f : {"report.md", "sweep_objective_ratio.csv", "heat_objective.csv", "heat_weighted_inertia_s1.csv",
                        "heat_band_hand_mass.csv", "heat_weighted_hand_mass.csv", "fig_sweep_objective.gp", "fig_sweep_band_stiffness.gp"})
    CHECK(fs::exists(dir + "/out/" + f));
  const std::string md = test::read_text(dir + "/out/report.md");
  CHECK_THAT(md, Catch::Contains("**Principle 5**") && Catch::Contains("**Principle 6**") && Catch::Contains("**holds**"));

  // --scales, --band and --no-hand-mass replace the file's sweep settings.
  const test::CliResult o = test::run_cli("sweep " + quoted(problem_path) + " --out " + quoted(dir + "/opts") +
                                          " --no-plots --quiet --scales 0.5,2 --band 5:7:1 --no-hand-mass");
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  const json jo = read_json(dir + "/opts/sweep.json");
  CHECK(jo["kinds"] == json({"inertia", "damping", "stiffness"}));
  CHECK(jo["scales"] == json({0.5, 2.0}));
  CHECK(jo["frequencies_hz"] == json({5.0, 6.0, 7.0}));
  CHECK(jo["tremor_ratio"][0][0].size() == 2);
  CHECK(jo["tremor_ratio"][0][0][0].size() == 3);
  fs::remove_all(dir);
}

TEST_CASE("sweep: heatmaps are drawn (PNG and SVG) with a diverging palette centred on 1 on a log scale", "[intervention-cli]") {
  const std::string dir = test::temp_dir("sweep-plots");
  const test::CliResult r =
      test::run_cli("sweep " + quoted(test::source_path("problems/principles56.json")) + " --out " + quoted(dir + "/out") + " --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* kind : {"inertia", "damping", "stiffness"})
    for (const char* family : {"band", "weighted"}) {
      const std::string stem = dir + "/out/fig_sweep_" + family + "_" + kind;
      CHECK(fs::exists(stem + ".png"));
      CHECK(fs::exists(stem + ".svg"));
      const std::string gp = test::read_text(stem + ".gp");
      CHECK_THAT(gp, Catch::Contains("set logscale cb") && Catch::Contains("0.5 \"#f7f7f7\"") && Catch::Contains("matrix rowheaders"));
    }
  const std::string gp = test::read_text(dir + "/out/fig_sweep_objective.gp");
  // The colour range [1/R, R] is symmetric about 1 in log: white sits at 1.
  CHECK_THAT(gp, Catch::Contains("set cbrange [0.66666666666666663:1.5]") && Catch::Contains("\"0.667\" 0.66666666666666663"));
  CHECK(fs::exists(dir + "/out/fig_sweep_hand_mass.png"));
  fs::remove_all(dir);
}

TEST_CASE("a band of more than 100000 frequencies is refused before any work, in a problem file and in --band", "[intervention-cli]") {
  const std::string dir = test::temp_dir("huge-band");
  nlohmann::json j = nlohmann::json::parse(test::read_text(test::source_path("problems/evaluate_example.json")));
  j["model"] = test::source_path("problems/models/corie2019_default.json");
  j["report_band_hz"] = {{"low", 0}, {"high", 1e9}, {"step", 1}};
  const std::string problem = dir + "/p.json";
  test::write_text(problem, j.dump());
  const auto r = test::run_cli("evaluate \"" + problem + "\" --out \"" + dir + "/out\" --quiet --no-plots");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: " + problem +
                     ": /report_band_hz: expected a band of at most 100000 frequencies, found a band of 1000000001 frequencies\n");
  CHECK_FALSE(fs::exists(dir + "/out"));
  // On the command line, counted in floating point: a step of 1e-300 Hz cannot overflow the count.
  const auto tiny = test::run_cli("response --model \"" + test::source_path("problems/models/corie2019_default.json") +
                                  "\" --band 4:12:1e-300 --format csv");
  CHECK(tiny.exit_code == 2);
  CHECK_THAT(tiny.err, Catch::StartsWith("tremor: error: --band: expected a band of at most 100000 frequencies, found a band of "));
  fs::remove_all(dir);
}
