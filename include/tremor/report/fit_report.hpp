// Outputs of `tremor fit-input`: report.md, fit_input.json, muscles.csv, dofs.csv and, for a
// time series, spectrum.csv, from a fit (studies/fit_input_study.hpp).
//
// Units: input amplitudes in %MVC (100 times the a.u. of the model: 1 a.u. is the muscle's peak
// force), tremor in degrees, frequencies in Hz, the PSD in deg^2/Hz. Non-finite numbers (an
// unbounded range) are null in JSON and "inf" in CSV.
//
// ---- fit_input.json (format "tremor-fit-input-result/1") ----------------------------------
//   format, measurement {name, description, file}, model {name, file, closed_loop}
//   phases ("sum" | "rms" | "given"), frequency_hz, dofs [measured], unmeasured_dofs [..],
//   measured_deg [per DOF], measured_phase_deg [per DOF] and reference_dof (given only),
//   best_fit_deg, regularised_fit_deg, residual_deg, regularised_residual_deg [per DOF],
//   max_residual_deg, rms_residual_deg, tolerance_deg, tolerance_is_default, band_deg
//   (the range's band: max residual + tolerance), rotation_deg (given only),
//   uniform_level_pct_mvc, regularisation (relative), lambda (absolute), pinned_fraction,
//   linear_programs, muscles [{name, best_pct_mvc, regularised_pct_mvc, lower_pct_mvc,
//   upper_pct_mvc (null when unbounded), status ("pinned" | "not determined")}],
//   input_phase_deg [per muscle] (given only),
//   spectrum {sample_rate_hz, duration_s, samples, segment_s, segments, resolution_hz, peak_hz,
//             band_low_hz, band_high_hz, reference_dof} (time series only)
#pragma once

#include "tremor/report/files.hpp"
#include "tremor/studies/fit_input_study.hpp"

#include <string>

namespace tremor {

std::string fit_input_json(const FitInputResult& result);
std::string fit_input_markdown(const FitInputResult& result);

/// Writes report.md, fit_input.json, muscles.csv, dofs.csv (and spectrum.csv) into `folder`.
void write_fit_input_report(const FitInputResult& result, const ResultsFolder& folder);

}  // namespace tremor
