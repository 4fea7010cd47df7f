#include "test_support.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace tremor::test {

namespace fs = std::filesystem;

std::vector<std::string> shipped_model_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(source_path("problems/models")))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

LimbModel one_dof_model(double inertia, double damping, double stiffness, double moment_arm, double peak_force, double t1,
                        double t2) {
  LimbModel m;
  m.name = "one_dof";
  m.dof_names = {"J"};
  m.muscles = {Muscle{"A", t1, t2, peak_force}};
  m.moment_arm_m = Eigen::MatrixXd::Constant(1, 1, moment_arm);
  m.inertia = Eigen::MatrixXd::Constant(1, 1, inertia);
  m.damping = Eigen::MatrixXd::Constant(1, 1, damping);
  m.stiffness = Eigen::MatrixXd::Constant(1, 1, stiffness);
  return m;
}

LimbModel one_dof_reflex_model(double spindle, double efferent, double afferent, double central, double gto_extra) {
  LimbModel m = one_dof_model();
  ReflexFeedback f;
  f.spindle_gains = Eigen::MatrixXd::Constant(1, 1, spindle);
  f.derivative_to_proportional = 0.1;
  f.efferent_s = Eigen::VectorXd::Constant(1, efferent);
  f.afferent_s = Eigen::VectorXd::Constant(1, afferent);
  f.central_delay_s = central;
  f.gto_gain_numerator = 1.27;
  f.gto_extra_delay_s = gto_extra;
  m.feedback = f;
  return m;
}

LimbModel two_dof_model(double inertia_coupling, double shared_moment_arm) {
  LimbModel m;
  m.name = "two_dof";
  m.dof_names = {"P", "Q"};
  m.muscles = {Muscle{"A", 0.03, 0.04, 200.0}, Muscle{"B", 0.03, 0.04, 100.0}, Muscle{"C", 0.03, 0.04, 150.0}};
  m.moment_arm_m.resize(2, 3);
  m.moment_arm_m << 0.03, 0.0, shared_moment_arm, 0.0, 0.015, 0.012;
  m.inertia.resize(2, 2);
  m.inertia << 0.05, inertia_coupling, inertia_coupling, 0.008;
  m.damping.resize(2, 2);
  m.damping << 0.3, 0.0, 0.0, 0.05;
  m.stiffness.resize(2, 2);
  m.stiffness << 6.0, 0.0, 0.0, 1.5;
  return m;
}

std::string temp_dir(const std::string& tag) {
  std::random_device rd;
  const fs::path p = fs::temp_directory_path() / ("tremor-test-" + tag + "-" + std::to_string(rd()));
  fs::create_directories(p);
  return p.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

CliResult run_cli(const std::string& arguments) {
  const std::string dir = temp_dir("cli");
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const std::string cmd = std::string("\"") + TREMOR_CLI + "\" " + arguments + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  fs::remove_all(dir);
  return r;
}

std::string six_digits(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

const std::vector<std::string>& paper_dof_names() {
  static const std::vector<std::string> names{"SFE", "SAA", "SIER", "EFE", "FPS", "WFE", "WRUD"};
  return names;
}

const std::vector<std::string>& paper_muscle_names() {
  static const std::vector<std::string> names{"DELT1",   "DELT2",  "DELT3", "PECM2", "BIClong",
                                              "BICshort", "TRIlong", "TRIlat", "BRA",  "BRD",
                                              "PT",       "FCR",     "FCU",    "ECR",  "ECU"};
  return names;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double max_relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, double floor) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) throw std::invalid_argument("size mismatch");
  double worst = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      worst = std::max(worst, std::abs(a(i, j) - b(i, j)) / std::max(std::abs(b(i, j)), floor));
  return worst;
}

}  // namespace tremor::test
