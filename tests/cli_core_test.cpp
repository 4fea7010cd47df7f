// The command line over the core: `tremor response`, `modes`, `impulse`, `simulate` — help, exit
// codes, error texts, and output formats whose numbers equal the library's.
#include "test_support.hpp"

#include "tremor/io/model_io.hpp"
#include "tremor/response/frequency_response.hpp"
#include "tremor/response/input_signals.hpp"
#include "tremor/response/modes.hpp"
#include "tremor/response/time_domain.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

using namespace tremor;
using nlohmann::json;

namespace {

const std::string default_model_path = test::source_path("problems/models/corie2019_default.json");

std::string model_arg() { return "--model \"" + default_model_path + "\""; }

// Parses standard output as JSON; fails the test with the output shown when it is not.
json parse_output(const test::CliResult& r) {
  INFO("stdout: " << r.out.substr(0, 400) << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  json j;
  REQUIRE_NOTHROW(j = json::parse(r.out));
  return j;
}

// A [rows][cols] JSON array as a matrix (null as NaN).
Eigen::MatrixXd to_matrix(const json& a) {
  REQUIRE(a.is_array());
  REQUIRE(!a.empty());
  Eigen::MatrixXd m(static_cast<Eigen::Index>(a.size()), static_cast<Eigen::Index>(a[0].size()));
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a[i].size() == a[0].size());
    for (std::size_t j = 0; j < a[i].size(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          a[i][j].is_null() ? std::nan("") : a[i][j].get<double>();
  }
  return m;
}

double max_relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("cli: every core command has --help (exit 0); usage errors exit 2", "[cli]") {
  for (const char* command : {"response", "modes", "impulse", "simulate"}) {
    const test::CliResult r = test::run_cli(std::string(command) + " --help");
    INFO(command << ": " << r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("--model") != std::string::npos);
    CHECK(r.out.find("--out") != std::string::npos);
  }
  CHECK(test::run_cli("--help").exit_code == 0);
  CHECK(test::run_cli("").exit_code == 2);                        // a subcommand is required
  CHECK(test::run_cli("response --freq 8").exit_code == 2);       // --model is required
  CHECK(test::run_cli("response --no-such-option").exit_code == 2);

  test::CliResult r = test::run_cli("response " + model_arg() + " --format xml");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: --format: expected json or csv, found 'xml'\n");
  r = test::run_cli("modes " + model_arg() + " --format csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: --format: expected text or json, found 'csv'\n");
  r = test::run_cli("response " + model_arg() + " --band 4-12");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: --band: expected LO:HI:STEP in Hz (for example 4:12:0.5), found '4-12'\n");
  r = test::run_cli("response " + model_arg() + " --submodel muscle");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: --submodel: expected one of full, excitation, geometry, impedance, force, found 'muscle'\n");
  r = test::run_cli("simulate " + model_arg() + " --muscle TRI");
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("tremor: error: --muscle: expected a muscle name of the model (DELT1, DELT2,", 0) == 0);
  CHECK(r.err.find("found 'TRI'") != std::string::npos);
  r = test::run_cli("simulate " + model_arg() + " --muscle TRIlong --input saw");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: --input: expected one of triangle, rectangle, squared_sine, double_squared_sine, sine, found 'saw'\n");
  r = test::run_cli("simulate " + model_arg() + " --muscle TRIlong --freq 5 --width 0.3");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: --width: expected a pulse width within one period of --freq (0.2 s), found 0.3\n");
}

TEST_CASE("cli: a bad model file exits 2 with a message naming the file and the pointer", "[cli]") {
  const std::string dir = test::temp_dir("cli-bad-model");
  json j = json::parse(test::read_text(default_model_path));
  j["inertia_kg_m2"][0][3] = 0.086;  // I(3, 0) stays 0.076
  const std::string asym = dir + "/asymmetric.json";
  test::write_text(asym, j.dump(2));
  for (const std::string command : {"response --freq 8", "modes", "impulse", "simulate --muscle TRIlong"}) {
    const test::CliResult r = test::run_cli(command + " --model \"" + asym + "\"");
    INFO(command);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err == "tremor: error: " + asym +
                       ": /inertia_kg_m2/0/3: expected a symmetric matrix (entry equal to /3/0 = 0.076), found 0.086\n");
  }
  const std::string missing = dir + "/missing.json";
  test::CliResult r = test::run_cli("response --model \"" + missing + "\"");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: " + missing + ": (document): expected a readable model file, found none could be opened (No such file or directory)\n");

  const std::string broken = dir + "/broken.json";
  test::write_text(broken, "{\n  \"format\": \"tremor-limb-model/1\",\n  \"name\": \"x\",\n}\n");
  r = test::run_cli("modes --model \"" + broken + "\"");
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("tremor: error: " + broken + ": (document): expected valid JSON, found a syntax error at line 4, column 1 (", 0) == 0);

  j = json::parse(test::read_text(default_model_path));
  j["muscles"][4]["peak_force_N"] = "525 N";
  const std::string typed = dir + "/typed.json";
  test::write_text(typed, j.dump());
  r = test::run_cli("impulse --model \"" + typed + "\"");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "tremor: error: " + typed + ": /muscles/4/peak_force_N: expected a number, found a string \"525 N\"\n");
  std::filesystem::remove_all(dir);
}

TEST_CASE("cli: response JSON at 8 Hz has the documented keys, shape and the library's numbers", "[cli][response]") {
  const json j = parse_output(test::run_cli("response " + model_arg() + " --freq 8"));
  for (const char* key : {"model", "dofs", "muscles", "frequencies_hz", "magnitude", "phase_deg"}) CHECK(j.contains(key));
  CHECK(j["model"] == "corie2019_default");
  CHECK(j["dofs"].get<std::vector<std::string>>() == test::paper_dof_names());
  CHECK(j["muscles"].get<std::vector<std::string>>() == test::paper_muscle_names());
  CHECK(j["frequencies_hz"] == json::array({8.0}));
  REQUIRE(j["magnitude"].size() == 1);   // [frequency]
  REQUIRE(j["magnitude"][0].size() == 7);  // [dof]
  REQUIRE(j["magnitude"][0][0].size() == 15);  // [input]
  REQUIRE(j["phase_deg"].size() == 1);

  const LimbModel m = load_model(default_model_path);
  const Eigen::MatrixXcd g = transfer_matrix(m, 8.0);
  const Eigen::MatrixXd mag = to_matrix(j["magnitude"][0]), phase = to_matrix(j["phase_deg"][0]);
  CHECK(max_relative(mag, g.cwiseAbs()) < 1e-15);
  Eigen::MatrixXd deg(7, 15);
  for (Eigen::Index i = 0; i < 7; ++i)
    for (Eigen::Index k = 0; k < 15; ++k) deg(i, k) = std::atan2(g(i, k).imag(), g(i, k).real()) * 180.0 / 3.14159265358979323846;
  CHECK((phase - deg).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(phase.maxCoeff() <= 180.0);
  CHECK(phase.minCoeff() > -180.0);
  // The extra keys hold the complex values.
  CHECK(max_relative(to_matrix(j["real"][0]), g.real()) < 1e-15);
  CHECK(max_relative(to_matrix(j["imag"][0]), g.imag()) < 1e-15);
}

TEST_CASE("cli: response over a band, of a submodel, and as CSV", "[cli][response]") {
  const LimbModel m = load_model(default_model_path);
  json j = parse_output(test::run_cli("response " + model_arg()));  // default band 4:12:0.5
  CHECK(j["frequencies_hz"].size() == 17);
  CHECK(j["frequencies_hz"][16] == 12.0);
  CHECK(j["magnitude"].size() == 17);

  j = parse_output(test::run_cli("response " + model_arg() + " --freq 3 --band 4:6:1 --submodel impedance"));
  CHECK(j["frequencies_hz"] == json::array({3.0, 4.0, 5.0, 6.0}));
  CHECK(j["submodel"] == "impedance");
  CHECK(j["muscles"].get<std::vector<std::string>>() == test::paper_dof_names());  // inputs are joint torques
  REQUIRE(j["magnitude"][2].size() == 7);
  REQUIRE(j["magnitude"][2][0].size() == 7);
  CHECK(max_relative(to_matrix(j["magnitude"][2]), transfer_matrix(m, 5.0, Submodel::impedance).cwiseAbs()) < 1e-15);

  const test::CliResult r = test::run_cli("response " + model_arg() + " --freq 8 --format csv");
  REQUIRE(r.exit_code == 0);
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  CHECK(line == "frequency_hz,output,input,magnitude,phase_deg,real,imag");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(test::split_csv_line(line));
  REQUIRE(rows.size() == 105);
  const Eigen::MatrixXcd g = transfer_matrix(m, 8.0);
  // Row order: output-major, then input.
  CHECK(rows[16][1] == "SAA");
  CHECK(rows[16][2] == "DELT2");
  CHECK(std::stod(rows[16][3]) == Approx(std::abs(g(1, 1))).epsilon(1e-15));
  CHECK(std::stod(rows[104][5]) == Approx(g(6, 14).real()).epsilon(1e-15));
}

TEST_CASE("cli: modes JSON has natural frequencies, damping ratios and resonance [dof][muscle]", "[cli][modes]") {
  const json j = parse_output(test::run_cli("modes " + model_arg() + " --format json"));
  for (const char* key : {"natural_frequencies_hz", "damping_ratios", "resonance_hz", "poles"}) CHECK(j.contains(key));
  const LimbModel m = load_model(default_model_path);
  const ImpedanceModes md = impedance_modes(m);
  const auto fn = j["natural_frequencies_hz"].get<std::vector<double>>();
  const auto zeta = j["damping_ratios"].get<std::vector<double>>();
  REQUIRE(fn.size() == static_cast<std::size_t>(md.natural_frequencies_hz.size()));
  REQUIRE(zeta.size() == fn.size());
  for (std::size_t r = 0; r < fn.size(); ++r) {
    CHECK(fn[r] == Approx(md.natural_frequencies_hz(static_cast<Eigen::Index>(r))).epsilon(1e-15));
    CHECK(zeta[r] == Approx(md.damping_ratios(static_cast<Eigen::Index>(r))).epsilon(1e-15));
    CHECK(j["poles"][r]["re"].get<double>() == Approx(md.poles(static_cast<Eigen::Index>(r)).real()).epsilon(1e-15));
  }
  const Eigen::MatrixXd res = to_matrix(j["resonance_hz"]);
  REQUIRE(res.rows() == 7);
  REQUIRE(res.cols() == 15);
  CHECK((res - resonance_frequencies(m)).cwiseAbs().maxCoeff() < 1e-12);

  // --max-freq 1 Hz bounds the search; the text format is a table.
  const json low = parse_output(test::run_cli("modes " + model_arg() + " --format json --max-freq 1"));
  CHECK(to_matrix(low["resonance_hz"]).maxCoeff() <= 1.0);
  const test::CliResult text = test::run_cli("modes " + model_arg());
  CHECK(text.exit_code == 0);
  CHECK(text.out.rfind("Impedance modes of corie2019_default", 0) == 0);
}

TEST_CASE("cli: impulse JSON has settling_time_s [dof][muscle] equal to the library's", "[cli][time]") {
  const json j = parse_output(test::run_cli("impulse " + model_arg() + " --format json"));
  REQUIRE(j.contains("settling_time_s"));
  CHECK(j["dt_s"].get<double>() == Approx(1e-3).epsilon(1e-12));
  const LimbModel m = load_model(default_model_path);
  const Eigen::MatrixXd st = to_matrix(j["settling_time_s"]);
  REQUIRE(st.rows() == 7);
  REQUIRE(st.cols() == 15);
  CHECK((st - impulse_responses(m).settling_time_s).cwiseAbs().maxCoeff() < 1e-12);

  // CSV: time, then one column per pair "<muscle>-><dof>".
  const test::CliResult r = test::run_cli("impulse " + model_arg() + " --format csv --duration 0.1 --dt 0.01");
  REQUIRE(r.exit_code == 0);
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  const auto header = test::split_csv_line(line);
  REQUIRE(header.size() == 1 + 105);
  CHECK(header[0] == "time_s");
  CHECK(header[1] == "DELT1->SFE");
  CHECK(header[105] == "ECU->WRUD");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  CHECK(rows == 11);
}

TEST_CASE("cli: simulate --out writes the documented CSV columns with the library's numbers", "[cli][time]") {
  const std::string dir = test::temp_dir("cli-simulate");
  const std::string out = dir + "/sim.csv";
  const test::CliResult r =
      test::run_cli("simulate " + model_arg() + " --muscle TRIlong --muscle FCR --freq 6 --width 0.08 --duration 0.5 --out \"" + out + "\"");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  const std::string text = test::read_text(out);
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto header = test::split_csv_line(line);
  std::vector<std::string> expected{"time_s"};
  for (const auto& mu : test::paper_muscle_names()) expected.push_back("activity_" + mu);
  for (const auto& mu : test::paper_muscle_names()) expected.push_back("force_" + mu + "_N");
  for (const auto& d : test::paper_dof_names()) expected.push_back("torque_" + d + "_Nm");
  for (const auto& d : test::paper_dof_names()) expected.push_back("displacement_" + d + "_rad");
  CHECK(header == expected);
  Eigen::MatrixXd table(501, static_cast<Eigen::Index>(expected.size()));
  Eigen::Index row = 0;
  while (std::getline(in, line)) {
    const auto cells = test::split_csv_line(line);
    REQUIRE(cells.size() == expected.size());
    REQUIRE(row < table.rows());
    for (std::size_t c = 0; c < cells.size(); ++c) table(row, static_cast<Eigen::Index>(c)) = std::stod(cells[c]);
    ++row;
  }
  REQUIRE(row == 501);  // 0 to 0.5 s every 1 ms

  // The same run through the library.
  const LimbModel m = load_model(default_model_path);
  PulseTrain train;
  train.frequency_hz = 6.0;
  train.width_s = 0.08;
  const Eigen::VectorXd a = sample(train, 1e-3, 501);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(501, 15);
  u.col(m.muscle_index("TRIlong")) = a;
  u.col(m.muscle_index("FCR")) = a;
  const Simulation sim = simulate(m, u, 1e-3);
  CHECK((table.col(0) - sim.time_s).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(max_relative(table.middleCols(1, 15), sim.activity) < 1e-9);
  CHECK(max_relative(table.middleCols(16, 15), sim.force_n) < 1e-9);
  CHECK(max_relative(table.middleCols(31, 7), sim.torque_n_m) < 1e-9);
  CHECK(max_relative(table.middleCols(38, 7), sim.displacement) < 1e-9);
  CHECK(sim.displacement.cwiseAbs().maxCoeff() > 1e-3);
  std::filesystem::remove_all(dir);
}
