// Outputs of `tremor analyse`: analysis.json (documented in README.md), the CSV behind every
// figure, the figures (gnuplot) and report.md.
#pragma once

#include "tremor/studies/analysis_study.hpp"
#include "tremor/report/files.hpp"

#include <string>

namespace tremor {

/// analysis.json: dofs, muscles (inputs), reference_frequency_hz, magnitude_at_reference
/// [dof][muscle], distal_dof_share, forearm_muscle_share, band_frequencies_hz,
/// top_dof_per_muscle [frequency][muscle], top_muscle_per_dof [frequency][dof], resonance_hz
/// [dof][muscle], decreasing_in_band_fraction, settling_time_s [dof][muscle], coupling
/// {inertia_dominant_fraction, median_ratio, ...}, principles [{id, statement, holds, evidence}],
/// and sensitivity. Keys of analyses that were not run are absent.
std::string analysis_json(const StudyResult& result);

struct AnalysisReportOptions {
  bool plots = true;             ///< draw figures with gnuplot (SVG and PNG)
  std::string gnuplot = "gnuplot";
};

/// Writes report.md, analysis.json, the CSVs and (unless disabled) the figures into `folder`.
/// Throws OutputError if gnuplot is missing or fails while plots are requested.
void write_analysis_report(const StudyResult& result, const ResultsFolder& folder, const AnalysisReportOptions& options);

}  // namespace tremor
