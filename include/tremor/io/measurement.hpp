// Tremor measurements (format "tremor-measurement/1", README.md "Fitting the tremorogenic input",
// problems/schema/measurement.schema.json), parsed into the problem layer's TremorMeasurement:
// a JSON file of amplitudes (and phases) per DOF at the tremor frequency, or a CSV time series of
// joint angles (time in s, then one column per DOF named as in the model, angles in degrees), or a
// JSON file naming such a CSV ("time_series").
#pragma once

#include "tremor/problem/input_error.hpp"
#include "tremor/problem/measurement.hpp"

#include <string>
#include <vector>

namespace tremor {

/// Reads a measurement for a model with these DOF and muscle names. A file whose first character
/// other than white space is '{' is JSON, anything else a CSV time series. Throws InputError
/// (file, JSON pointer or CSV line and column, expected, found) for anything malformed: an
/// unknown DOF or muscle, a negative amplitude, a time column that is not uniform, ...
TremorMeasurement load_measurement(const std::string& path, const std::vector<std::string>& dof_names,
                                   const std::vector<std::string>& muscle_names);

/// A CSV time series from text already in memory; `source` names it in errors.
TremorTimeSeries parse_time_series_csv(const std::string& text, const std::string& source, const std::vector<std::string>& dof_names);

}  // namespace tremor
