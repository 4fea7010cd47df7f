// Shared pieces of the evaluation and sweep reports: units and symbols of the kinds, the objective
// in words and in JSON, and ratio heatmaps.
#include "intervention_common.hpp"

#include "tremor/report/plot.hpp"
#include "tremor/studies/sweep_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tremor::report_detail {

using ordered_json = Json;

// ---- text --------------------------------------------------------------------------------------

std::string hz(double f) { return format_number(f, 6); }

std::string band_text(const std::vector<double>& f) {
  if (f.empty()) return "no frequencies";
  if (f.size() == 1) return hz(f[0]) + " Hz";
  return hz(f.front()) + "–" + hz(f.back()) + " Hz (" + std::to_string(f.size()) + " frequencies)";
}

std::string kind_unit(const std::string& kind) {
  if (kind == "inertia") return "kg m^2";
  if (kind == "damping") return "N m s/rad";
  if (kind == "stiffness") return "N m/rad";
  return "kg";
}

std::string kind_symbol(const std::string& kind) {
  if (kind == "inertia") return "I";
  if (kind == "damping") return "D";
  if (kind == "stiffness") return "K";
  return "m";
}

Eigen::VectorXd row_means(const Eigen::MatrixXd& m) {
  if (m.cols() == 0) return Eigen::VectorXd::Zero(m.rows());
  return m.rowwise().mean();
}

// ---- the objective, in words and in JSON ------------------------------------------------------

std::string objective_text(const TremorObjectiveSpec& s, const std::vector<std::string>& muscles, const std::optional<InputScaling>& scaling) {
  std::vector<std::string> outs;
  bool unit_weights = true;
  for (Eigen::Index i = 0; i < s.output_weights.size(); ++i)
    if (s.output_weights(i) != 0) {
      outs.push_back(s.output_names[static_cast<std::size_t>(i)]);
      if (s.output_weights(i) != 1.0) unit_weights = false;
    }
  std::string w;
  if (!unit_weights) {
    std::vector<std::string> ws;
    for (Eigen::Index i = 0; i < s.output_weights.size(); ++i)
      if (s.output_weights(i) != 0) ws.push_back(sig(s.output_weights(i)));
    w = " (weights " + join(ws) + ")";
  }
  std::string t = (s.hand_output ? std::string("hand displacement (mm; each muscle's displacement vector measured by its length, whatever the frame)")
                                 : "tremor (deg), sum over " + join_and(outs) + w);
  switch (s.phases) {
    case PhaseAssumption::sum: t += "; muscle components added in magnitude (phases aligned, the paper's worst case)"; break;
    case PhaseAssumption::rms: t += "; muscle components added in power (independent random phases)"; break;
    case PhaseAssumption::given: t += "; muscle components added with the given phases"; break;
  }
  t += "; " + input_text(s, muscles.size(), scaling);
  switch (s.aggregation) {
    case FrequencyAggregation::single: t += "; at " + hz(s.frequencies_hz[0]) + " Hz"; break;
    case FrequencyAggregation::mean: t += "; mean over " + band_text(s.frequencies_hz); break;
    case FrequencyAggregation::weighted: t += "; weighted mean over " + band_text(s.frequencies_hz); break;
    case FrequencyAggregation::max: t += "; largest over " + band_text(s.frequencies_hz); break;
    case FrequencyAggregation::smooth_max:
      t += "; smooth maximum (power mean, p = " + sig(s.smooth_max_power) + ") over " + band_text(s.frequencies_hz);
      break;
    case FrequencyAggregation::band_power:
      t += std::string("; band power (the ") + (s.frequency_weights.empty() ? "mean" : "weighted mean") + " of its square, in " +
           (s.hand_output ? "mm^2" : "deg^2") + ") over " + band_text(s.frequencies_hz);
      break;
  }
  return t;
}

Json objective_json(const TremorObjectiveSpec& s, const std::vector<std::string>& muscles) {
  Json j;
  j["phases"] = to_string(s.phases);
  j["hand_output"] = s.hand_output;
  j["outputs"] = s.output_names;
  j["output_weights"] = to_json(s.output_weights);
  j["aggregation"] = to_string(s.aggregation);
  j["frequencies_hz"] = s.frequencies_hz;
  j["frequency_weights"] = s.frequency_weights;
  j["smooth_max_power"] = s.smooth_max_power;
  j["muscles"] = muscles;
  j["input_amplitude"] = to_json(s.input_amplitude);
  if (s.phases == PhaseAssumption::given) j["input_phase_rad"] = to_json(s.input_phase_rad);
  return j;
}

Json problem_json(const std::string& name, const std::string& description, const std::string& file,
                          const std::string& model, const std::string& model_file) {
  Json j;
  j["name"] = name;
  j["description"] = description;
  j["file"] = file;
  j["model"] = model;
  j["model_file"] = model_file;
  return j;
}

// ---- figures -----------------------------------------------------------------------------------

/// A CSV matrix for a heatmap: first row the column names (after a corner cell), first column
/// the row names.
std::string matrix_csv(const std::string& corner, const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                       const std::vector<std::vector<double>>& values) {
  std::vector<std::string> header{corner};
  for (const auto& c : cols) header.push_back(csv_label(c));
  std::vector<std::vector<std::string>> body;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> r{csv_label(rows[i])};
    for (double v : values[i]) r.push_back(format_number(v, 8));
    body.push_back(std::move(r));
  }
  return csv_table(header, body);
}

/// Smallest "nice" R >= the largest of r and 1/r over the values, so that [1/R, R] holds them.
double ratio_range(const std::vector<double>& values, double cap) {
  double worst = 0;
  for (double v : values)
    if (v > 0 && std::isfinite(v)) worst = std::max(worst, std::abs(std::log(v)));
  const double target = std::exp(worst);
  for (double r : {1.02, 1.05, 1.1, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0, 100.0, 1000.0})
    if (r >= target * (1 - 1e-12)) return std::min(r, cap);
  return cap;
}

/// Blue (tremor decreases) - white (1, no change) - red (tremor increases): ColorBrewer RdBu,
/// mapped on a log colour scale symmetric about 1.
std::string diverging_palette() {
  return "set palette defined (0 \"#2166ac\", 0.17 \"#67a9cf\", 0.33 \"#d1e5f0\", 0.5 \"#f7f7f7\", 0.67 \"#fddbc7\", "
         "0.83 \"#ef8a62\", 1 \"#b2182b\")\n";
}

std::string ratio_cbtics(double r) {
  std::vector<double> ticks{1.0 / r, 1.0 / std::sqrt(r), 1.0, std::sqrt(r), r};
  std::string s = "set cbtics (";
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", ticks[i]);
    s += (i ? ", " : "") + gp_quote(buf) + " " + format_number(ticks[i]);
  }
  return s + ")\nset mcbtics default\n";
}

Panel ratio_panel(const RatioHeatmap& h) {
  Heatmap hm;
  hm.file = h.file;
  hm.rows = h.rows;
  hm.columns = h.columns;
  hm.log_colour = true;
  hm.colour_label = "tremor with / without (log scale)";
  hm.label_format = "";
  Panel p = heatmap_panel(hm, h.title);
  p.x.label = h.x_label;
  p.y.label = h.y_label;
  // The range [1/R, R] at full precision, with the end ticks at the same numbers (inside it).
  p.settings += diverging_palette() + "set cbrange [" + format_number(1.0 / h.range) + ":" + format_number(h.range) + "]\n" +
                ratio_cbtics(h.range);
  if (!h.colour_box) p.settings += "unset colorbox\n";
  if (h.labels) {
    const std::string threshold = format_number(0.55 * std::log(h.range), 6);
    p.plots.push_back(gp_quote(h.file) +
                      " matrix rowheaders columnheaders using 1:2:(($3 == $3) ? sprintf(\"%.3f\", $3) : \"\"):"
                      "((abs(log($3)) > " + threshold + ") ? 0xffffff : 0x111111) with labels tc rgb variable font \",8\" notitle");
  }
  return p;
}

Json checks_json(const std::vector<ConstraintCheck>& checks) {
  Json a = Json::array();
  for (const auto& c : checks) {
    Json j;
    j["name"] = c.name;
    j["value"] = number_json(c.value);
    j["state"] = to_string(c.state);
    j["satisfied"] = c.met();
    a.push_back(std::move(j));
  }
  return a;
}

/// A ratio with 3 decimals, or more when 3 would show a change as 1.000.
std::string ratio_text(double v) {
  for (int decimals = 3; decimals < 7; ++decimals) {
    const std::string t = fixed(v, decimals);
    if (std::abs(v - 1) <= sweep_ratio_tolerance || t != fixed(1.0, decimals)) return t;
  }
  return fixed(v, 7);
}

}  // namespace tremor::report_detail
