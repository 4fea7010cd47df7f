// Private helpers shared by the evaluation and sweep reports (src/report/evaluation_report.cpp and
// sweep_report.cpp): units and symbols of the sweep's kinds, the objective in words and in JSON,
// ratio heatmaps.
#pragma once

#include "json_writer.hpp"
#include "report_text.hpp"
#include "units.hpp"
#include "tremor/objectives/tremor_objective.hpp"
#include "tremor/report/files.hpp"
#include "tremor/report/plot.hpp"
#include "tremor/studies/evaluation_study.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tremor::report_detail {

/// A frequency with up to 6 significant digits.
std::string hz(double frequency_hz);
/// "4–12 Hz (33 frequencies)", "8 Hz" or "no frequencies".
std::string band_text(const std::vector<double>& frequencies_hz);
/// The unit of a sweep kind's amount ("kg m^2", "N m s/rad", "N m/rad", "kg").
std::string kind_unit(const std::string& kind);
/// The symbol of the matrix a sweep kind adds to ("I", "D", "K", "m").
std::string kind_symbol(const std::string& kind);
/// Mean of each row (zeros for a matrix without columns).
Eigen::VectorXd row_means(const Eigen::MatrixXd& m);

/// The objective in one sentence: outputs and weights, phases, input, frequencies.
std::string objective_text(const TremorObjectiveSpec& spec, const std::vector<std::string>& muscles,
                           const std::optional<InputScaling>& scaling = std::nullopt);
Json objective_json(const TremorObjectiveSpec& spec, const std::vector<std::string>& muscles);
Json problem_json(const std::string& name, const std::string& description, const std::string& file, const std::string& model,
                  const std::string& model_file);

/// A CSV matrix for a heatmap: first row the column names (after a corner cell), first column
/// the row names.
std::string matrix_csv(const std::string& corner, const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                       const std::vector<std::vector<double>>& values);
/// Smallest "nice" R >= the largest of r and 1/r over the values, so that [1/R, R] holds them.
double ratio_range(const std::vector<double>& values, double cap = 1000.0);
/// Blue (tremor decreases) - white (1, no change) - red (tremor increases), for a log colour scale.
std::string diverging_palette();
/// Colour-box ticks at 1/R, 1/sqrt(R), 1, sqrt(R), R.
std::string ratio_cbtics(double range);

/// A heatmap of ratios with / without on a log colour scale symmetric about 1.
struct RatioHeatmap {
  std::string file, title, x_label, y_label;
  std::size_t rows = 0, columns = 0;
  double range = 2.0;
  bool labels = true, colour_box = true;
};
Panel ratio_panel(const RatioHeatmap& heatmap);

Json checks_json(const std::vector<ConstraintCheck>& checks);
/// A ratio with 3 decimals, or more when 3 would show a change as 1.000.
std::string ratio_text(double ratio);
/// The unit of the objective's value: "mm" for the hand, "rad" for DOF.


}  // namespace tremor::report_detail
