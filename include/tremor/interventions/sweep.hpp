// Where does adding inertia, damping, stiffness or a hand mass help, and where does it hurt?
// The sweep behind principles 5 and 6: each kind added at each DOF in amounts proportional to
// that DOF's own diagonal value, tremor with it over tremor without, per DOF and frequency.
#pragma once

#include "tremor/model/limb_model.hpp"
#include "tremor/objectives/tremor_objective.hpp"

#include <string>
#include <vector>

namespace tremor {

struct SweepSpec {
  /// Amounts as multiples of the DOF's own diagonal I, D or K (and of reference_mass_kg for the
  /// hand mass).
  std::vector<double> scales{0.25, 1.0, 4.0};
  double reference_mass_kg = 0.5;      ///< hand mass at scale 1 (a weighted utensil)
  double radius_of_gyration_m = 0.0;   ///< of the hand mass
  std::vector<double> frequencies_hz;  ///< empty: 4 to 12 Hz every 0.5 Hz
  bool include_hand_mass = true;       ///< only where the model has a hand Jacobian
};

struct SweepResult {
  std::vector<std::string> kinds;                   ///< "inertia", "damping", "stiffness"[, "hand_mass"]
  std::vector<std::string> dofs;                    ///< DOF names (the measured DOF)
  std::vector<std::vector<std::string>> where;      ///< [kind]: DOF names, or {"hand"}
  std::vector<double> scales;
  std::vector<double> frequencies_hz;
  std::vector<std::vector<std::vector<double>>> amounts;  ///< [kind][where][scale] in the kind's unit
  /// [kind][where][scale][frequency][dof_measured]: tremor with / tremor without.
  std::vector<std::vector<std::vector<std::vector<std::vector<double>>>>> tremor_ratio;
  std::vector<std::vector<std::vector<double>>> objective_ratio;  ///< [kind][where][scale]
  Eigen::MatrixXd baseline_tremor;  ///< dof x frequency (rad)
  double baseline_objective = 0;
};

SweepResult run_sweep(const LimbModel& model, const TremorObjectiveSpec& objective, const SweepSpec& spec);

}  // namespace tremor
