// Shared helpers of the unit tests: small models with known answers, shipped-model paths, and a
// runner for the command-line tool.
#pragma once

#include "tremor/model/limb_model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tremor::test {

inline std::string source_path(const std::string& relative) { return std::string(TREMOR_SOURCE_DIR) + "/" + relative; }

/// Every shipped limb-model file (problems/models/*.json).
std::vector<std::string> shipped_model_files();

/// 1 DOF, 1 muscle: i q'' + d q' + k q = m f, t1 t2 f'' + (t1 + t2) f' + f = c u.
LimbModel one_dof_model(double inertia = 0.01, double damping = 0.05, double stiffness = 2.0, double moment_arm = 0.02,
                        double peak_force = 100.0, double t1 = 0.03, double t2 = 0.04);

/// one_dof_model() with a reflex loop (open): spindle gain `spindle` (kD = 0.1 s kP), tendon-organ
/// numerator 1.27, and the delays given (s).
LimbModel one_dof_reflex_model(double spindle, double efferent_s, double afferent_s, double central_s = 0.0, double gto_extra_s = 0.0);

/// 2 DOF, 3 muscles with chosen inertial coupling (I01) and geometric coupling (muscle 2 acts on
/// both DOF); muscle 0 acts on DOF 0 only, muscle 1 on DOF 1 only.
LimbModel two_dof_model(double inertia_coupling = 0.004, double shared_moment_arm = 0.01);

/// Result of running the tremor executable.
struct CliResult {
  int exit_code = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};
CliResult run_cli(const std::string& arguments);

/// A fresh empty temporary directory, removed by the caller (or left in /tmp).
std::string temp_dir(const std::string& tag);

/// Writes text to a file.
void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);

/// Largest |a - b| / max(|b|, floor) over all entries.
double max_relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, double floor = 1e-300);

/// what() of the exception of type E that `f` throws, or "(no exception)" when it returns; an
/// exception of another type propagates (and fails the test).
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

/// printf("%.6g"), the format of the numbers in ModelError texts (an ostream at precision 6).
std::string six_digits(double value);

/// The 7 DOF and the 15 muscles of the Corie & Charles (2019) model, in the order of q and u.
const std::vector<std::string>& paper_dof_names();
const std::vector<std::string>& paper_muscle_names();

/// Splits one CSV line at commas (no quoting: the tool's CSV never quotes).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace tremor::test
