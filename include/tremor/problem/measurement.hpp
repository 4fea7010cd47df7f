// A patient's measured tremor, as `tremor fit-input` and an intervention problem's
// objective.input.measurement read it (format "tremor-measurement/1", a JSON file, or a CSV time
// series; README.md "Fitting the tremorogenic input", problems/schema/measurement.schema.json).
// Plain values: angles in rad, frequencies in Hz, times in s.
#pragma once

#include "tremor/objectives/tremor_objective.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace tremor {

/// Tremor amplitudes (and phases) per DOF at the tremor frequency.
struct TremorAmplitudes {
  double frequency_hz = 0;
  std::vector<std::string> dofs;  ///< the DOF measured (a subset of the model's), in file order
  Eigen::VectorXd amplitude_rad;  ///< one per entry of dofs, >= 0
  /// Phases relative to reference_dof (whose phase is 0), one per entry of dofs; empty when the
  /// measurement has none.
  Eigen::VectorXd phase_rad;
  std::string reference_dof;      ///< the DOF the phases are relative to (with phases)
};

/// Joint angles sampled uniformly in time (checked by the reader).
struct TremorTimeSeries {
  Eigen::VectorXd time_s;         ///< uniform, increasing
  std::vector<std::string> dofs;  ///< one per column of angle_rad
  Eigen::MatrixXd angle_rad;      ///< samples x dofs
  double sample_rate_hz() const { return time_s.size() > 1 ? static_cast<double>(time_s.size() - 1) / (time_s(time_s.size() - 1) - time_s(0)) : 0.0; }
};

struct TremorMeasurement {
  std::string path;
  std::string name;                       ///< the file's "name", or its stem
  std::string description;
  PhaseAssumption phases = PhaseAssumption::sum;  ///< how the muscles' inputs combine in the fit
  /// The measurement's tolerance (rad): how far a DOF's amplitude may be from the model's and still
  /// count as reproduced. Unset: 2% of the largest measured amplitude (fit_input_study.hpp).
  std::optional<double> tolerance_rad;
  /// The muscles' input phases for the given assumption (rad, by muscle name; muscles not named: 0,
  /// a common drive).
  std::vector<std::pair<std::string, double>> input_phase_rad;
  std::optional<TremorAmplitudes> amplitudes;  ///< a JSON measurement
  std::optional<TremorTimeSeries> series;      ///< a CSV time series
  std::vector<std::string> input_files;        ///< the file, and the CSV a JSON file names
};

}  // namespace tremor
