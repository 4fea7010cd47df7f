// `tremor evaluate` and `tremor sweep`: the evaluation of a problem's interventions against the
// baseline, and the JSON, CSV, figures (gnuplot) and report.md of an evaluation and of a sweep.
// Keys and files are documented in include/tremor/report/intervention_report.hpp.
#include "tremor/report/intervention_report.hpp"

#include "json_output.hpp"
#include "report_text.hpp"
#include "tremor/report/plot.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

namespace tremor {

namespace {

using nlohmann::ordered_json;
using report_detail::number_json;
using report_detail::to_json;

constexpr double ratio_tolerance = 1e-9;  // |ratio - 1| below this counts as no change

// ---- text --------------------------------------------------------------------------------------

using report_detail::csv_label;
using report_detail::fixed;
using report_detail::join;
using report_detail::join_and;
using report_detail::md_table;
using report_detail::sig;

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

std::string objective_text(const TremorObjectiveSpec& s, const std::vector<std::string>& muscles) {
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
  std::string t = std::string(s.hand_output ? "hand displacement (mm), sum of " : "tremor (rad), sum over ") + join_and(outs) + w;
  switch (s.phases) {
    case PhaseAssumption::sum: t += "; muscle components added in magnitude (phases aligned, the paper's worst case)"; break;
    case PhaseAssumption::rms: t += "; muscle components added in power (independent random phases)"; break;
    case PhaseAssumption::given: t += "; muscle components added with the given phases"; break;
  }
  const bool uniform = s.input_amplitude.size() > 0 && (s.input_amplitude.array() == s.input_amplitude(0)).all();
  t += uniform ? "; uniform input (" + sig(s.input_amplitude.size() ? s.input_amplitude(0) : 1.0) + " a.u. in each of the " +
                     std::to_string(muscles.size()) + " muscles)"
               : "; per-muscle input amplitudes";
  switch (s.aggregation) {
    case FrequencyAggregation::single: t += "; at " + hz(s.frequencies_hz[0]) + " Hz"; break;
    case FrequencyAggregation::mean: t += "; mean over " + band_text(s.frequencies_hz); break;
    case FrequencyAggregation::weighted: t += "; weighted mean over " + band_text(s.frequencies_hz); break;
    case FrequencyAggregation::max: t += "; largest over " + band_text(s.frequencies_hz); break;
    case FrequencyAggregation::smooth_max:
      t += "; smooth maximum (power mean, p = " + sig(s.smooth_max_power) + ") over " + band_text(s.frequencies_hz);
      break;
  }
  return t;
}

ordered_json objective_json(const TremorObjectiveSpec& s, const std::vector<std::string>& muscles) {
  ordered_json j;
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

ordered_json problem_json(const std::string& name, const std::string& description, const std::string& file,
                          const std::string& model, const std::string& model_file) {
  ordered_json j;
  j["name"] = name;
  j["description"] = description;
  j["file"] = file;
  j["model"] = model;
  j["model_file"] = model_file;
  return j;
}

// ---- figures -----------------------------------------------------------------------------------

using report_detail::ReportFigure;
using report_detail::figure_markdown;

struct DataFile {
  std::string name, content, description;
};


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
double ratio_range(const std::vector<double>& values, double cap = 1000.0) {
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

struct RatioHeatmap {
  std::string file, title, x_label, y_label;
  std::size_t rows = 0, columns = 0;
  double range = 2.0;
  bool labels = true, colour_box = true;
};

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

void render_all(const std::vector<ReportFigure>& figures, const ResultsFolder& folder, const InterventionReportOptions& options,
                std::vector<std::string>& files) {
  PlotOptions plot;
  plot.gnuplot = options.gnuplot;
  std::vector<Figure> all;
  for (const auto& f : figures) all.push_back(f.figure);
  for (const auto& rf : render_figures(all, folder.staging(), plot, options.plots)) {  // gnuplot in parallel
    files.push_back(rf.script);
    for (const auto& i : rf.images) files.push_back(i);
  }
}

std::string files_section(const std::string& main_json, const std::string& json_description, const std::vector<DataFile>& data,
                          const std::vector<std::string>& figure_files, bool plots, const std::string& gnuplot_text) {
  std::ostringstream md;
  md << "## Files in this folder\n\n";
  md << "- [report.md](report.md): this report\n";
  md << "- [" << main_json << "](" << main_json << "): " << json_description << "\n";
  for (const auto& d : data) md << "- [" << d.name << "](" << d.name << "): " << d.description << "\n";
  std::vector<std::string> figs;
  for (const auto& f : figure_files) figs.push_back("[" + f + "](" + f + ")");
  if (!figs.empty()) md << "- Figures and their gnuplot scripts: " << join(figs, ", ") << "\n";
  md << "\n";
  if (plots && !gnuplot_text.empty()) md << "<sub>Figures drawn by " << gnuplot_text << ".</sub>\n";
  return md.str();
}

// ---- evaluation ------------------------------------------------------------------------------

std::vector<ConstraintCheck> checks_of(const ConstraintValues& c) {
  std::vector<ConstraintCheck> out;
  for (Eigen::Index i = 0; i < c.values.size(); ++i)
    out.push_back({c.names[static_cast<std::size_t>(i)], c.values(i), c.values(i) <= 0.0});
  return out;
}

ordered_json checks_json(const std::vector<ConstraintCheck>& checks) {
  ordered_json a = ordered_json::array();
  for (const auto& c : checks) {
    ordered_json j;
    j["name"] = c.name;
    j["value"] = number_json(c.value);
    j["satisfied"] = c.satisfied;
    a.push_back(std::move(j));
  }
  return a;
}

double combine(const std::vector<double>& v, PostureCombination how) {
  if (v.empty()) return 0.0;
  if (how == PostureCombination::worst) return *std::max_element(v.begin(), v.end());
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// A ratio with 3 decimals, or more when 3 would show a change as 1.000.
std::string ratio_text(double v) {
  for (int decimals = 3; decimals < 7; ++decimals) {
    const std::string t = fixed(v, decimals);
    if (std::abs(v - 1) <= ratio_tolerance || t != fixed(1.0, decimals)) return t;
  }
  return fixed(v, 7);
}

double reduction_percent(double before, double after) { return before != 0 ? 100.0 * (1.0 - after / before) : std::nan(""); }

}  // namespace

EvaluationResult evaluate_problem(const InterventionProblem& p) {
  if (p.design.interventions.empty())
    throw InputError(p.path, "/interventions", "an \"interventions\" list with at least one intervention to evaluate", "none");
  EvaluationResult r;
  r.problem_name = p.name;
  r.problem_description = p.description;
  r.problem_path = p.path;
  r.model_name = p.model.name;
  r.model_path = p.model_path;
  r.objective = resolve(p.objective, p.model);
  r.constraint_spec = p.constraints;
  r.dofs = p.model.dof_names;
  r.muscles = p.model.muscle_names();
  r.report_frequencies_hz = p.report_frequencies_hz;
  r.robust = !p.postures.empty();
  r.combine = p.posture_combination;

  const DesignMap map(p.model, p.design);
  const DesignEvaluator ev(map, r.objective, p.constraints);
  TremorObjectiveSpec per_dof = r.objective;
  per_dof.hand_output = false;
  per_dof.output_weights.resize(0);
  per_dof = resolve(per_dof, p.model);
  const bool hand = p.model.hand_jacobian.has_value();
  TremorObjectiveSpec per_hand = r.objective;
  if (hand) {
    per_hand.hand_output = true;
    per_hand.output_weights.resize(0);
    per_hand = resolve(per_hand, p.model);
  }
  std::vector<DesignEvaluator> posture_evaluators;
  for (const auto& nm : p.postures) posture_evaluators.emplace_back(DesignMap(nm.model, p.design), r.objective);

  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(map.size());
  r.baseline_objective = ev.objective(x0);
  r.baseline_objective_per_frequency = ev.objective_per_frequency(x0);
  r.baseline_tremor = tremor_per_output(p.model, per_dof, r.report_frequencies_hz);
  if (hand) r.baseline_hand_tremor_mm = tremor_per_output(p.model, per_hand, r.report_frequencies_hz);
  r.baseline_constraints = checks_of(ev.constraints(x0));
  std::vector<double> posture_before;
  for (const auto& pe : posture_evaluators) posture_before.push_back(pe.objective(x0));

  // All interventions together, then each alone when there are several.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> subsets;
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < p.design.interventions.size(); ++i) all.push_back(i);
  subsets.emplace_back("all interventions", all);
  if (all.size() > 1)
    for (std::size_t i : all) {
      const Intervention& iv = p.design.interventions[i];
      std::string label = iv.label() + " alone";
      subsets.emplace_back(label, std::vector<std::size_t>{i});
    }

  const Eigen::VectorXd values = p.design.values();
  for (const auto& [label, members] : subsets) {
    DesignAssessment d;
    d.label = label;
    d.variable_labels = p.design.variable_labels();
    d.x = Eigen::VectorXd::Zero(map.size());
    Eigen::Index j = 0;
    for (std::size_t i = 0; i < p.design.interventions.size(); ++i) {
      const Intervention& iv = p.design.interventions[i];
      const bool on = std::find(members.begin(), members.end(), i) != members.end();
      if (on) d.interventions.push_back(iv.label());
      for (const auto& v : iv.variables) {
        d.variables.push_back(v);
        if (on) d.x(j) = values(j);
        ++j;
      }
    }
    const LimbModel modified = map.apply_checked(d.x);
    d.objective = ev.objective(d.x);
    d.objective_per_frequency = ev.objective_per_frequency(d.x);
    d.tremor = tremor_per_output(modified, per_dof, r.report_frequencies_hz);
    if (hand) d.hand_tremor_mm = tremor_per_output(modified, per_hand, r.report_frequencies_hz);
    d.constraints = checks_of(ev.constraints(d.x));
    d.feasible = std::all_of(d.constraints.begin(), d.constraints.end(), [](const ConstraintCheck& c) { return c.satisfied; });
    d.added_mass_kg = map.added_mass_kg(d.x);
    d.weakness_n = map.weakness_n(d.x);
    std::vector<double> after;
    for (std::size_t k = 0; k < posture_evaluators.size(); ++k) {
      after.push_back(posture_evaluators[k].objective(d.x));
      d.postures.push_back({p.postures[k].label, posture_before[k], after.back()});
    }
    d.robust_before = combine(posture_before, p.posture_combination);
    d.robust_after = combine(after, p.posture_combination);
    r.designs.push_back(std::move(d));
  }
  return r;
}

std::string evaluation_json(const EvaluationResult& r) {
  ordered_json j;
  j["format"] = "tremor-evaluation-result/1";
  j["problem"] = problem_json(r.problem_name, r.problem_description, r.problem_path, r.model_name, r.model_path);
  j["objective"] = objective_json(r.objective, r.muscles);
  ordered_json cs;
  if (r.constraint_spec.voluntary) {
    cs["voluntary"] = {{"frequencies_hz", r.constraint_spec.voluntary->frequencies_hz},
                       {"max_loss", r.constraint_spec.voluntary->max_loss}};
  } else {
    cs["voluntary"] = nullptr;
  }
  cs["max_added_mass_kg"] = r.constraint_spec.max_added_mass_kg ? ordered_json(*r.constraint_spec.max_added_mass_kg) : ordered_json(nullptr);
  cs["max_weakness_N"] = r.constraint_spec.max_weakness_n ? ordered_json(*r.constraint_spec.max_weakness_n) : ordered_json(nullptr);
  j["constraints_spec"] = cs;
  j["dofs"] = r.dofs;
  j["report_frequencies_hz"] = r.report_frequencies_hz;
  const bool hand = r.baseline_hand_tremor_mm.size() > 0;
  if (hand) j["hand_axes"] = {"hand_x", "hand_y", "hand_z"};
  ordered_json b;
  b["objective"] = number_json(r.baseline_objective);
  b["objective_per_frequency"] = to_json(r.baseline_objective_per_frequency);
  b["tremor_rad"] = to_json(r.baseline_tremor);
  b["tremor_band_mean_rad"] = to_json(row_means(r.baseline_tremor));
  if (hand) {
    b["hand_tremor_mm"] = to_json(r.baseline_hand_tremor_mm);
    b["hand_tremor_band_mean_mm"] = to_json(row_means(r.baseline_hand_tremor_mm));
  }
  b["constraints"] = checks_json(r.baseline_constraints);
  j["baseline"] = b;
  ordered_json designs = ordered_json::array();
  const Eigen::VectorXd base_mean = row_means(r.baseline_tremor);
  for (const auto& d : r.designs) {
    ordered_json dj;
    dj["label"] = d.label;
    dj["interventions"] = d.interventions;
    ordered_json vars = ordered_json::array();
    for (std::size_t i = 0; i < d.variables.size(); ++i) {
      const DesignVariable& v = d.variables[i];
      vars.push_back({{"label", d.variable_labels[i]},
                      {"unit", v.unit},
                      {"value", number_json(d.x(static_cast<Eigen::Index>(i)))},
                      {"lower", number_json(v.lower)},
                      {"upper", number_json(v.upper)}});
    }
    dj["variables"] = vars;
    dj["objective_before"] = number_json(r.baseline_objective);
    dj["objective_after"] = number_json(d.objective);
    dj["reduction_percent"] = number_json(reduction_percent(r.baseline_objective, d.objective));
    dj["objective_per_frequency"] = to_json(d.objective_per_frequency);
    dj["tremor_before_rad"] = to_json(r.baseline_tremor);
    dj["tremor_after_rad"] = to_json(d.tremor);
    const Eigen::VectorXd after_mean = row_means(d.tremor);
    dj["tremor_band_mean_before_rad"] = to_json(base_mean);
    dj["tremor_band_mean_after_rad"] = to_json(after_mean);
    Eigen::VectorXd red(after_mean.size());
    for (Eigen::Index i = 0; i < red.size(); ++i) red(i) = reduction_percent(base_mean(i), after_mean(i));
    dj["tremor_band_mean_reduction_percent"] = to_json(red);
    if (hand) {
      dj["hand_tremor_after_mm"] = to_json(d.hand_tremor_mm);
      dj["hand_tremor_band_mean_after_mm"] = to_json(row_means(d.hand_tremor_mm));
    }
    dj["constraints"] = checks_json(d.constraints);
    dj["feasible"] = d.feasible;
    dj["added_mass_kg"] = number_json(d.added_mass_kg);
    dj["weakness_N"] = number_json(d.weakness_n);
    if (r.robust) {
      ordered_json ps = ordered_json::array();
      for (const auto& po : d.postures)
        ps.push_back({{"label", po.label},
                      {"objective_before", number_json(po.objective_before)},
                      {"objective_after", number_json(po.objective_after)},
                      {"reduction_percent", number_json(reduction_percent(po.objective_before, po.objective_after))}});
      dj["postures"] = ps;
      dj["robust"] = {{"combine", r.combine == PostureCombination::worst ? "worst" : "mean"},
                      {"objective_before", number_json(d.robust_before)},
                      {"objective_after", number_json(d.robust_after)},
                      {"reduction_percent", number_json(reduction_percent(d.robust_before, d.robust_after))}};
    }
    designs.push_back(std::move(dj));
  }
  j["designs"] = designs;
  return j.dump(2) + "\n";
}

std::string evaluation_tremor_csv(const EvaluationResult& r) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& d : r.designs)
    for (std::size_t i = 0; i < r.dofs.size(); ++i)
      for (std::size_t f = 0; f < r.report_frequencies_hz.size(); ++f) {
        const double before = r.baseline_tremor(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(f));
        const double after = d.tremor(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(f));
        rows.push_back({csv_label(d.label), r.dofs[i], format_number(r.report_frequencies_hz[f]), format_number(1000 * before),
                        format_number(1000 * after), format_number(after / before)});
      }
  return csv_table({"design", "dof", "frequency_hz", "tremor_before_mrad", "tremor_after_mrad", "ratio"}, rows);
}

namespace {

// A constraint's row for report.md: voluntary constraints also as the fraction of the driving-
// point response lost (c = keep * base - after, and at x = 0, c0 = -max_loss * base).
std::string constraint_note(const EvaluationResult& r, std::size_t index, const ConstraintCheck& c) {
  if (c.name.rfind("voluntary", 0) == 0 && r.constraint_spec.voluntary && r.constraint_spec.voluntary->max_loss > 0 &&
      index < r.baseline_constraints.size()) {
    const double max_loss = r.constraint_spec.voluntary->max_loss;
    const double base = -r.baseline_constraints[index].value / max_loss;
    const double after = (1 - max_loss) * base - c.value;
    return "response lost " + fixed(100 * (1 - after / base), 1) + "% (at most " + fixed(100 * max_loss, 0) + "%)";
  }
  if (c.name == "added mass" && r.constraint_spec.max_added_mass_kg)
    return sig(c.value + *r.constraint_spec.max_added_mass_kg) + " kg of at most " + sig(*r.constraint_spec.max_added_mass_kg) + " kg";
  if (c.name == "weakness" && r.constraint_spec.max_weakness_n)
    return sig(c.value + *r.constraint_spec.max_weakness_n) + " N of at most " + sig(*r.constraint_spec.max_weakness_n) + " N";
  return "";
}

// Up to `count` report frequencies spread over the band, always with both ends.
std::vector<std::size_t> shown_frequencies(const std::vector<double>& f, std::size_t count = 5) {
  std::vector<std::size_t> out;
  if (f.size() <= count) {
    for (std::size_t i = 0; i < f.size(); ++i) out.push_back(i);
    return out;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = static_cast<std::size_t>(std::lround(static_cast<double>(k) * static_cast<double>(f.size() - 1) /
                                                               static_cast<double>(count - 1)));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

std::string unit_of(const TremorObjectiveSpec& s) { return s.hand_output ? "mm" : "rad"; }

}  // namespace

void write_evaluation_report(const EvaluationResult& r, const ResultsFolder& folder, const InterventionReportOptions& options) {
  std::string gnuplot_text;
  if (options.plots) gnuplot_text = gnuplot_version(options.gnuplot);
  folder.write("evaluation.json", evaluation_json(r));

  const std::size_t n = r.dofs.size(), nf = r.report_frequencies_hz.size(), nd = r.designs.size();
  const bool hand = r.baseline_hand_tremor_mm.size() > 0;
  const Eigen::VectorXd base_mean = row_means(r.baseline_tremor);

  std::vector<DataFile> data;
  data.push_back({"tremor.csv", evaluation_tremor_csv(r),
                  "tremor per design, DOF and report frequency, before and after (mrad), and their ratio"});
  {
    std::vector<std::string> header{"dof", "baseline"};
    for (std::size_t k = 0; k < nd; ++k) header.push_back("design_" + std::to_string(k + 1));
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::string> row{r.dofs[i], format_number(1000 * base_mean(static_cast<Eigen::Index>(i)))};
      for (const auto& d : r.designs) row.push_back(format_number(1000 * row_means(d.tremor)(static_cast<Eigen::Index>(i))));
      rows.push_back(std::move(row));
    }
    std::string desc = "band-mean tremor per DOF (mrad), baseline then each design (";
    std::vector<std::string> names;
    for (std::size_t k = 0; k < nd; ++k) names.push_back("design_" + std::to_string(k + 1) + " = " + r.designs[k].label);
    data.push_back({"tremor_band_mean.csv", csv_table(header, rows), desc + join(names, "; ") + ")"});
  }
  {
    std::vector<std::string> header{"frequency_hz"};
    for (const auto& d : r.dofs) header.push_back("baseline_" + d);
    for (std::size_t k = 0; k < nd; ++k)
      for (const auto& d : r.dofs) header.push_back("design_" + std::to_string(k + 1) + "_" + d);
    std::vector<std::vector<std::string>> rows;
    for (std::size_t f = 0; f < nf; ++f) {
      std::vector<std::string> row{format_number(r.report_frequencies_hz[f])};
      for (std::size_t i = 0; i < n; ++i)
        row.push_back(format_number(1000 * r.baseline_tremor(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(f))));
      for (const auto& d : r.designs)
        for (std::size_t i = 0; i < n; ++i)
          row.push_back(format_number(1000 * d.tremor(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(f))));
      rows.push_back(std::move(row));
    }
    data.push_back({"tremor_spectrum.csv", csv_table(header, rows),
                    "tremor (mrad) against frequency: one column per DOF for the baseline and for each design"});
  }
  {
    std::vector<std::string> header{"frequency_hz", "baseline"};
    for (std::size_t k = 0; k < nd; ++k) header.push_back("design_" + std::to_string(k + 1));
    std::vector<std::vector<std::string>> rows;
    for (std::size_t f = 0; f < r.objective.frequencies_hz.size(); ++f) {
      std::vector<std::string> row{format_number(r.objective.frequencies_hz[f]),
                                   format_number(r.baseline_objective_per_frequency(static_cast<Eigen::Index>(f)))};
      for (const auto& d : r.designs) row.push_back(format_number(d.objective_per_frequency(static_cast<Eigen::Index>(f))));
      rows.push_back(std::move(row));
    }
    data.push_back({"objective_per_frequency.csv", csv_table(header, rows),
                    "the objective at each of its frequencies J(w) (" + unit_of(r.objective) + "), baseline then each design"});
  }
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : r.baseline_constraints)
      rows.push_back({"baseline", csv_label(c.name), format_number(c.value), c.satisfied ? "true" : "false"});
    for (const auto& d : r.designs)
      for (const auto& c : d.constraints)
        rows.push_back({csv_label(d.label), csv_label(c.name), format_number(c.value), c.satisfied ? "true" : "false"});
    data.push_back({"constraints.csv", csv_table({"design", "constraint", "value", "satisfied"}, rows),
                    "every constraint value c (satisfied when c <= 0) of the baseline and of each design"});
  }
  for (const auto& d : data) folder.write(d.name, d.content);

  // Figures.
  std::vector<ReportFigure> figures;
  const std::vector<std::string> colours = palette_colours(Palette::okabe_ito, nd + 1);
  {
    BarChart c;
    c.file = "tremor_band_mean.csv";
    c.label_column = "dof";
    c.value_columns.push_back("baseline");
    c.titles.push_back("baseline");
    c.colours.push_back("#999999");
    for (std::size_t k = 0; k < nd; ++k) {
      c.value_columns.push_back("design_" + std::to_string(k + 1));
      c.titles.push_back(r.designs[k].label);
      c.colours.push_back(colours[k]);
    }
    Axis y;
    y.label = "band-mean tremor (mrad)";
    y.range = "[0:*]";
    Panel p = bar_chart_panel(c, "Tremor per DOF, mean over " + band_text(r.report_frequencies_hz), y);
    p.key = "top left";
    Figure f{.name = "fig_tremor_band_mean", .width_px = 1000, .height_px = 560, .body = panel_script(p),
             .data_files = {c.file}, .description = "band-mean tremor per DOF, baseline and each design"};
    figures.push_back({f, "band-mean tremor per DOF",
                       "Band-mean tremor at each DOF without intervention (grey) and with each design (colours): the "
                       "objective's DOF should fall; watch the others for tremor moved rather than removed."});
  }
  if (nf > 1) {
    Multiplot m;
    const int cols = n > 4 ? 4 : static_cast<int>(n);
    m.columns = cols;
    m.rows = static_cast<int>((n + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
    m.title = "Tremor against frequency (mrad): baseline (grey) and designs";
    m.top = 0.9;
    m.bottom = 0.1;
    m.y_spacing = 0.12;
    for (std::size_t i = 0; i < n; ++i) {
      Panel p;
      p.title = r.dofs[i];
      p.x.label = "frequency (Hz)";
      p.y.label = i % static_cast<std::size_t>(cols) == 0 ? "tremor (mrad)" : "";
      p.y.log = true;
      p.y.format = "%g";
      // The legend goes into the grid's empty slot when there is one, else into the first panel.
      const bool key_here = i == 0 && n % static_cast<std::size_t>(cols) == 0;
      LineSeries base{"tremor_spectrum.csv", "frequency_hz", "baseline_" + r.dofs[i], key_here ? "baseline" : "", "#999999"};
      base.width = 2.5;
      p.plots.push_back(line_clause(base));
      for (std::size_t k = 0; k < nd; ++k) {
        LineSeries s{"tremor_spectrum.csv", "frequency_hz", "design_" + std::to_string(k + 1) + "_" + r.dofs[i],
                     key_here ? r.designs[k].label : "", colours[k]};
        s.dash = k == 0 ? 1 : 2;
        p.plots.push_back(line_clause(s));
      }
      if (key_here) p.key = "top right font \",8\"";
      m.panels.push_back(p);
    }
    if (n % static_cast<std::size_t>(cols) != 0) {
      Panel legend;
      legend.settings = "unset border\nunset tics\nunset grid\nset xrange [0:1]\nset yrange [0:1]\n";
      legend.key = "center center";
      legend.plots.push_back("NaN with lines lw 2.5 lc rgb \"#999999\" title \"baseline\"");
      for (std::size_t k = 0; k < nd; ++k)
        legend.plots.push_back("NaN with lines lw 1.5 dt " + std::to_string(k == 0 ? 1 : 2) + " lc rgb " + gp_quote(colours[k]) +
                               " title " + gp_quote(r.designs[k].label));
      m.panels.push_back(legend);
    }
    Figure f{.name = "fig_tremor_spectrum", .width_px = 1200, .height_px = 300 * m.rows + 80, .body = multiplot_script(m),
             .data_files = {"tremor_spectrum.csv"},
             .description = "tremor against frequency at each DOF, baseline and designs"};
    figures.push_back({f, "tremor against frequency",
                       "Tremor at each DOF across the report band without intervention (grey, thick) and with each "
                       "design: where a curve rises above the grey one, the design increases tremor there."});
  }
  if (r.objective.frequencies_hz.size() > 1) {
    Panel p;
    p.title = "Objective at each of its frequencies";
    p.x.label = "frequency (Hz)";
    p.y.label = "J(w) (" + unit_of(r.objective) + ")";
    p.y.range = "[0:*]";
    LineSeries base{"objective_per_frequency.csv", "frequency_hz", "baseline", "baseline", "#999999"};
    base.width = 2.5;
    base.style = "linespoints";
    p.plots.push_back(line_clause(base));
    for (std::size_t k = 0; k < nd; ++k) {
      LineSeries s{"objective_per_frequency.csv", "frequency_hz", "design_" + std::to_string(k + 1), r.designs[k].label, colours[k]};
      s.style = "linespoints";
      p.plots.push_back(line_clause(s));
    }
    p.key = "outside right";
    Figure f{.name = "fig_objective", .width_px = 1000, .height_px = 480, .body = panel_script(p),
             .data_files = {"objective_per_frequency.csv"},
             .description = "the objective per frequency, baseline and designs"};
    figures.push_back({f, "objective per frequency",
                       "The objective J(w) at each of its frequencies, before (grey) and with each design; the "
                       "objective itself aggregates these (" + to_string(r.objective.aggregation) + ")."});
  }
  std::vector<std::string> figure_files;
  render_all(figures, folder, options, figure_files);

  // report.md
  std::ostringstream md;
  md << "# Intervention evaluation: " << r.problem_name << "\n\n";
  md << "Model **" << r.model_name << "** (" << r.model_path << "), problem " << r.problem_path << ". Written by `tremor evaluate`.\n\n";
  if (!r.problem_description.empty()) md << r.problem_description << "\n\n";
  md << "**Objective:** " << objective_text(r.objective, r.muscles) << ". Baseline value **" << sig(r.baseline_objective, 4)
     << " " << unit_of(r.objective) << "**.\n\n";
  std::vector<std::string> cons;
  if (r.constraint_spec.voluntary)
    cons.push_back("voluntary movement: the driving-point response |G3_ii| at every DOF may fall by at most " +
                   fixed(100 * r.constraint_spec.voluntary->max_loss, 0) + "% at " + band_text(r.constraint_spec.voluntary->frequencies_hz));
  if (r.constraint_spec.max_added_mass_kg) cons.push_back("added mass at most " + sig(*r.constraint_spec.max_added_mass_kg) + " kg");
  if (r.constraint_spec.max_weakness_n)
    cons.push_back("weakness (peak force removed, sum of r_k C_k) at most " + sig(*r.constraint_spec.max_weakness_n) + " N");
  md << "**Constraints:** " << (cons.empty() ? std::string("none") : join(cons, "; ")) << ".\n\n";
  md << "Tremor is reported over " << band_text(r.report_frequencies_hz) << "; the band mean is the mean over those frequencies. "
     << "A constraint value c is satisfied when c ≤ 0.\n\n";

  md << "## Summary\n\n";
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& d : r.designs) {
      std::size_t violated = 0;
      for (const auto& c : d.constraints) violated += c.satisfied ? 0 : 1;
      std::vector<std::string> row{d.label, sig(r.baseline_objective, 4), sig(d.objective, 4),
                                   fixed(reduction_percent(r.baseline_objective, d.objective), 1) + "%",
                                   sig(d.added_mass_kg), sig(d.weakness_n),
                                   d.constraints.empty() ? "–" : (d.feasible ? "all satisfied" : std::to_string(violated) + " violated")};
      if (r.robust) row.push_back(fixed(reduction_percent(d.robust_before, d.robust_after), 1) + "%");
      rows.push_back(std::move(row));
    }
    std::vector<std::string> header{"design", "objective before (" + unit_of(r.objective) + ")", "after", "reduction",
                                    "added mass (kg)", "weakness (N)", "constraints"};
    if (r.robust) header.push_back(std::string("reduction over postures (") + (r.combine == PostureCombination::worst ? "worst" : "mean") + ")");
    md << md_table(header, rows) << "\n";
    const auto best = std::min_element(r.designs.begin(), r.designs.end(),
                                       [](const DesignAssessment& a, const DesignAssessment& b) { return a.objective < b.objective; });
    md << "The lowest objective comes from **" << best->label << "** (" << fixed(reduction_percent(r.baseline_objective, best->objective), 1)
       << "% below the baseline)" << (best->feasible ? "" : ", but it violates a constraint") << ".\n\n";
  }

  int number = 0;
  for (std::size_t fi = 0; fi < figures.size(); ++fi) md << figure_markdown(figures[fi], ++number, options.plots);

  const std::vector<std::size_t> shown = shown_frequencies(r.report_frequencies_hz);
  for (std::size_t k = 0; k < nd; ++k) {
    const DesignAssessment& d = r.designs[k];
    md << "## Design " << k + 1 << ": " << d.label << "\n\n";
    {
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i = 0; i < d.variables.size(); ++i) {
        const double v = d.x(static_cast<Eigen::Index>(i));
        const DesignVariable& var = d.variables[i];
        rows.push_back({d.variable_labels[i], sig(v, 4), "[" + sig(var.lower) + ", " + sig(var.upper) + "]", var.unit});
      }
      md << "Interventions switched on: " << join(d.interventions) << ".\n\n";
      md << md_table({"variable", "value", "bounds", "unit"}, rows) << "\n";
    }
    md << "Objective " << sig(r.baseline_objective, 4) << " → " << sig(d.objective, 4) << " " << unit_of(r.objective) << " ("
       << fixed(reduction_percent(r.baseline_objective, d.objective), 1) << "% reduction); added mass " << sig(d.added_mass_kg)
       << " kg; weakness " << sig(d.weakness_n) << " N.\n\n";
    {
      std::vector<std::string> header{"DOF", "band mean before (mrad)", "after", "change"};
      for (std::size_t f : shown) header.push_back(hz(r.report_frequencies_hz[f]) + " Hz before → after");
      std::vector<std::vector<std::string>> rows;
      const Eigen::VectorXd after_mean = row_means(d.tremor);
      for (std::size_t i = 0; i < n; ++i) {
        const auto ii = static_cast<Eigen::Index>(i);
        std::vector<std::string> row{r.dofs[i], sig(1000 * base_mean(ii)), sig(1000 * after_mean(ii)),
                                     fixed(-reduction_percent(base_mean(ii), after_mean(ii)), 1) + "%"};
        for (std::size_t f : shown) {
          const auto ff = static_cast<Eigen::Index>(f);
          row.push_back(sig(1000 * r.baseline_tremor(ii, ff)) + " → " + sig(1000 * d.tremor(ii, ff)));
        }
        rows.push_back(std::move(row));
      }
      if (hand) {
        const Eigen::VectorXd hb = row_means(r.baseline_hand_tremor_mm), ha = row_means(d.hand_tremor_mm);
        const char* axes[] = {"hand_x", "hand_y", "hand_z"};
        for (Eigen::Index a = 0; a < 3; ++a) {
          std::vector<std::string> row{std::string(axes[a]) + " (mm)", sig(hb(a)), sig(ha(a)), fixed(-reduction_percent(hb(a), ha(a)), 1) + "%"};
          for (std::size_t f : shown) {
            const auto ff = static_cast<Eigen::Index>(f);
            row.push_back(sig(r.baseline_hand_tremor_mm(a, ff)) + " → " + sig(d.hand_tremor_mm(a, ff)));
          }
          rows.push_back(std::move(row));
        }
      }
      md << "Tremor per DOF (mrad" << (hand ? "; hand displacement in mm" : "")
         << "), band mean and at some report frequencies (every frequency is in tremor.csv and evaluation.json):\n\n";
      md << md_table(header, rows) << "\n";
    }
    if (!d.constraints.empty()) {
      // Voluntary constraints: the worst frequency of each DOF; the others in full.
      std::vector<std::vector<std::string>> rows;
      std::map<std::string, std::size_t> worst_voluntary;  // DOF -> index of its largest c
      std::vector<std::string> order;
      for (std::size_t c = 0; c < d.constraints.size(); ++c) {
        const std::string& name = d.constraints[c].name;
        if (name.rfind("voluntary ", 0) == 0) {
          const std::string dof = name.substr(10, name.find(" at ") - 10);
          auto it = worst_voluntary.find(dof);
          if (it == worst_voluntary.end()) {
            worst_voluntary[dof] = c;
            order.push_back(dof);
          } else if (d.constraints[c].value > d.constraints[it->second].value) {
            it->second = c;
          }
        }
      }
      for (const auto& dof : order) {
        const std::size_t c = worst_voluntary[dof];
        rows.push_back({d.constraints[c].name + " (worst frequency)", sig(d.constraints[c].value, 4),
                        d.constraints[c].satisfied ? "yes" : "**no**", constraint_note(r, c, d.constraints[c])});
      }
      for (std::size_t c = 0; c < d.constraints.size(); ++c)
        if (d.constraints[c].name.rfind("voluntary ", 0) != 0)
          rows.push_back({d.constraints[c].name, sig(d.constraints[c].value, 4), d.constraints[c].satisfied ? "yes" : "**no**",
                          constraint_note(r, c, d.constraints[c])});
      md << "Constraints (" << (d.feasible ? "all satisfied" : "**some violated**") << "; every frequency in constraints.csv):\n\n";
      md << md_table({"constraint", "value c", "satisfied", "meaning"}, rows) << "\n";
    }
    if (r.robust) {
      std::vector<std::vector<std::string>> rows;
      for (const auto& po : d.postures)
        rows.push_back({po.label, sig(po.objective_before, 4), sig(po.objective_after, 4),
                        fixed(reduction_percent(po.objective_before, po.objective_after), 1) + "%"});
      rows.push_back({std::string("combined (") + (r.combine == PostureCombination::worst ? "worst" : "mean") + ")",
                      sig(d.robust_before, 4), sig(d.robust_after, 4), fixed(reduction_percent(d.robust_before, d.robust_after), 1) + "%"});
      md << "Objective in each posture of the problem:\n\n" << md_table({"posture", "before", "after", "reduction"}, rows) << "\n";
    }
  }
  md << files_section("evaluation.json", "every number of the evaluation (format tremor-evaluation-result/1)", data, figure_files,
                      options.plots, gnuplot_text);
  folder.write("report.md", md.str());
}

// ---- sweep -----------------------------------------------------------------------------------

SweepSummary summarise_sweep(const SweepResult& s, const TremorObjectiveSpec& objective) {
  SweepSummary out;
  const auto n = static_cast<Eigen::Index>(s.dofs.size());
  out.weighted_dof_weights = Eigen::VectorXd::Zero(n);
  if (!objective.hand_output && objective.output_weights.size() == n) {
    out.weighted_dof_weights = objective.output_weights;
  } else {
    for (const char* d : {"FPS", "WFE", "WRUD"})
      for (Eigen::Index i = 0; i < n; ++i)
        if (s.dofs[static_cast<std::size_t>(i)] == d) out.weighted_dof_weights(i) = 1.0;
    if (out.weighted_dof_weights.sum() == 0) out.weighted_dof_weights.setOnes();
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (out.weighted_dof_weights(i) != 0) out.weighted_dofs.push_back(s.dofs[static_cast<std::size_t>(i)]);
  const std::size_t nf = s.frequencies_hz.size();
  const Eigen::MatrixXd& base = s.baseline_tremor;
  for (std::size_t k = 0; k < s.kinds.size(); ++k) {
    std::vector<std::vector<std::vector<double>>> wk, bk;
    for (std::size_t w = 0; w < s.where[k].size(); ++w) {
      std::vector<std::vector<double>> ww, bw;
      for (std::size_t sc = 0; sc < s.scales.size(); ++sc) {
        const auto& ratio = s.tremor_ratio[k][w][sc];
        std::vector<double> per_f(nf), per_d(static_cast<std::size_t>(n));
        for (std::size_t f = 0; f < nf; ++f) {
          double num = 0, den = 0;
          for (Eigen::Index d = 0; d < n; ++d) {
            const double b = base(d, static_cast<Eigen::Index>(f));
            num += out.weighted_dof_weights(d) * ratio[f][static_cast<std::size_t>(d)] * b;
            den += out.weighted_dof_weights(d) * b;
          }
          per_f[f] = num / den;
        }
        for (Eigen::Index d = 0; d < n; ++d) {
          double num = 0, den = 0;
          for (std::size_t f = 0; f < nf; ++f) {
            const double b = base(d, static_cast<Eigen::Index>(f));
            num += ratio[f][static_cast<std::size_t>(d)] * b;
            den += b;
          }
          per_d[static_cast<std::size_t>(d)] = num / den;
        }
        ww.push_back(std::move(per_f));
        bw.push_back(std::move(per_d));
      }
      wk.push_back(std::move(ww));
      bk.push_back(std::move(bw));
    }
    out.weighted_ratio.push_back(std::move(wk));
    out.band_ratio.push_back(std::move(bk));
  }
  return out;
}

namespace {

struct Cell {
  std::size_t kind = 0, where = 0, scale = 0, frequency = 0;
  double objective_ratio = 1, weighted_ratio = 1;
};

// The extreme weighted ratio of each (kind, where, scale) cell, above 1 (increases) or below 1.
std::vector<Cell> extreme_cells(const SweepResult& s, const SweepSummary& sum, bool increases) {
  std::vector<Cell> out;
  for (std::size_t k = 0; k < s.kinds.size(); ++k)
    for (std::size_t w = 0; w < s.where[k].size(); ++w)
      for (std::size_t sc = 0; sc < s.scales.size(); ++sc) {
        const auto& v = sum.weighted_ratio[k][w][sc];
        if (v.empty()) continue;
        const auto it = increases ? std::max_element(v.begin(), v.end()) : std::min_element(v.begin(), v.end());
        if (increases ? *it > 1 + ratio_tolerance : *it < 1 - ratio_tolerance)
          out.push_back({k, w, sc, static_cast<std::size_t>(it - v.begin()), s.objective_ratio[k][w][sc], *it});
      }
  std::sort(out.begin(), out.end(), [&](const Cell& a, const Cell& b) {
    return increases ? a.weighted_ratio > b.weighted_ratio : a.weighted_ratio < b.weighted_ratio;
  });
  return out;
}

std::string scale_text(const SweepResult& s, std::size_t k, std::size_t sc) {
  return format_number(s.scales[sc], 6) + " × own " + kind_symbol(s.kinds[k]);
}

std::string cell_text(const SweepResult& s, const Cell& c) {
  const std::string& kind = s.kinds[c.kind];
  const std::string amount = sig(s.amounts[c.kind][c.where][c.scale]) + " " + kind_unit(kind);
  if (kind == "hand_mass") return "a " + amount + " hand mass";
  return kind + " at " + s.where[c.kind][c.where] + " (" + scale_text(s, c.kind, c.scale) + " = " + amount + ")";
}

std::string cell_evidence(const SweepResult& s, const Cell& c, const std::string& what) {
  return cell_text(s, c) + " " + what + " the weighted tremor to " + ratio_text(c.weighted_ratio) + " × at " +
         hz(s.frequencies_hz[c.frequency]) + " Hz (objective ratio " + ratio_text(c.objective_ratio) + ")";
}

ordered_json cells_json(const SweepResult& s, const std::vector<Cell>& cells) {
  ordered_json a = ordered_json::array();
  for (const auto& c : cells)
    a.push_back({{"kind", s.kinds[c.kind]},
                 {"where", s.where[c.kind][c.where]},
                 {"scale", s.scales[c.scale]},
                 {"amount", number_json(s.amounts[c.kind][c.where][c.scale])},
                 {"objective_ratio", number_json(c.objective_ratio)},
                 {"weighted_ratio", number_json(c.weighted_ratio)},
                 {"frequency_hz", s.frequencies_hz[c.frequency]}});
  return a;
}

struct Principle {
  int id = 0;
  std::string statement;
  bool holds = false;
  std::string evidence;
};

std::vector<Principle> sweep_principles(const SweepResult& s, const SweepSummary& sum) {
  const std::vector<Cell> up = extreme_cells(s, sum, true), down = extreme_cells(s, sum, false);
  std::vector<Principle> out;
  const std::vector<std::pair<int, std::vector<std::string>>> groups{{5, {"inertia", "hand_mass"}}, {6, {"stiffness", "damping"}}};
  for (const auto& [id, kinds] : groups) {
    Principle p;
    p.id = id;
    p.statement = id == 5 ? "Adding inertia can decrease or increase tremor: added to the wrong DOF, it increases it."
                          : "Adding viscoelasticity (stiffness, damping) can decrease or increase tremor: added to the wrong DOF, it increases it.";
    std::vector<std::string> ev;
    for (const auto& kind : kinds) {
      const auto k = static_cast<std::size_t>(std::find(s.kinds.begin(), s.kinds.end(), kind) - s.kinds.begin());
      if (k == s.kinds.size()) continue;
      auto of_kind = [&](const Cell& c) { return c.kind == k; };
      const auto nu = static_cast<std::size_t>(std::count_if(up.begin(), up.end(), of_kind));
      const auto nd = static_cast<std::size_t>(std::count_if(down.begin(), down.end(), of_kind));
      const std::size_t cells = s.where[k].size() * s.scales.size();
      const auto u = std::find_if(up.begin(), up.end(), of_kind);
      const auto d = std::find_if(down.begin(), down.end(), of_kind);
      if (u != up.end() && d != down.end()) p.holds = true;
      std::string e = (kind == "hand_mass" ? std::string("a hand mass") : "added " + kind) + " raises the weighted tremor in " +
                      std::to_string(nu) + " of " + std::to_string(cells) + " cells";
      if (u != up.end()) e += " (most: " + cell_evidence(s, *u, "raises") + ")";
      e += " and lowers it in " + std::to_string(nd);
      if (d != down.end()) e += " (most: " + cell_evidence(s, *d, "lowers") + ")";
      ev.push_back(e);
    }
    p.evidence = join(ev, "; ");
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

std::string sweep_json(const SweepResult& s, const InterventionProblem& problem) {
  const SweepSummary sum = summarise_sweep(s, problem.objective);
  ordered_json j;
  j["format"] = "tremor-sweep-result/1";
  j["problem"] = problem_json(problem.name, problem.description, problem.path, problem.model.name, problem.model_path);
  j["objective"] = objective_json(problem.objective, problem.model.muscle_names());
  j["kinds"] = s.kinds;
  ordered_json units = ordered_json::array();
  for (const auto& k : s.kinds) units.push_back(kind_unit(k));
  j["units"] = units;
  j["dofs"] = s.dofs;
  j["where"] = s.where;
  ordered_json own = ordered_json::array();
  for (std::size_t k = 0; k < s.kinds.size(); ++k) {
    ordered_json ok = ordered_json::array();
    for (std::size_t w = 0; w < s.where[k].size(); ++w) {
      if (s.kinds[k] == "hand_mass") {
        ok.push_back(problem.sweep.reference_mass_kg);
        continue;
      }
      const Eigen::Index i = problem.model.dof_index(s.where[k][w]);
      const Eigen::MatrixXd& m = s.kinds[k] == "inertia" ? problem.model.inertia
                                 : s.kinds[k] == "damping" ? problem.model.damping
                                                            : problem.model.stiffness;
      ok.push_back(number_json(m(i, i)));
    }
    own.push_back(std::move(ok));
  }
  j["own_diagonal"] = own;
  j["scales"] = s.scales;
  j["amounts"] = s.amounts;
  j["frequencies_hz"] = s.frequencies_hz;
  j["baseline_tremor_rad"] = to_json(Eigen::MatrixXd(s.baseline_tremor.transpose()));
  j["baseline_objective"] = number_json(s.baseline_objective);
  auto nested = [](const auto& v) {
    // Vectors of vectors of doubles with NaN as null.
    std::function<ordered_json(const nlohmann::json&)> fix = [&](const nlohmann::json& x) -> ordered_json {
      if (x.is_array()) {
        ordered_json a = ordered_json::array();
        for (const auto& e : x) a.push_back(fix(e));
        return a;
      }
      return x.is_number() ? number_json(x.get<double>()) : ordered_json(nullptr);
    };
    return fix(nlohmann::json(v));
  };
  j["tremor_ratio"] = nested(s.tremor_ratio);
  j["objective_ratio"] = nested(s.objective_ratio);
  j["band_ratio"] = nested(sum.band_ratio);
  j["weighted_dofs"] = sum.weighted_dofs;
  j["weighted_dof_weights"] = to_json(sum.weighted_dof_weights);
  j["weighted_ratio"] = nested(sum.weighted_ratio);
  j["increases"] = cells_json(s, extreme_cells(s, sum, true));
  j["decreases"] = cells_json(s, extreme_cells(s, sum, false));
  ordered_json ps = ordered_json::array();
  for (const auto& p : sweep_principles(s, sum))
    ps.push_back({{"id", p.id}, {"statement", p.statement}, {"holds", p.holds}, {"evidence", p.evidence}});
  j["principles"] = ps;
  return j.dump(1) + "\n";
}

void write_sweep_report(const SweepResult& s, const InterventionProblem& problem, const ResultsFolder& folder,
                        const InterventionReportOptions& options) {
  std::string gnuplot_text;
  if (options.plots) gnuplot_text = gnuplot_version(options.gnuplot);
  folder.write("sweep.json", sweep_json(s, problem));
  const SweepSummary sum = summarise_sweep(s, problem.objective);
  const std::size_t nk = s.kinds.size(), ns = s.scales.size(), nf = s.frequencies_hz.size(), n = s.dofs.size();
  std::vector<std::string> freq_names;
  for (double f : s.frequencies_hz) freq_names.push_back(hz(f));
  const std::string weighted_name = "tremor at " + join_and(sum.weighted_dofs);

  std::vector<DataFile> data;
  {
    std::vector<std::vector<std::string>> rows, orows;
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t w = 0; w < s.where[k].size(); ++w)
        for (std::size_t sc = 0; sc < ns; ++sc) {
          const std::string amount = format_number(s.amounts[k][w][sc]);
          orows.push_back({s.kinds[k], s.where[k][w], format_number(s.scales[sc]), amount, format_number(s.objective_ratio[k][w][sc])});
          for (std::size_t f = 0; f < nf; ++f)
            for (std::size_t d = 0; d < n; ++d)
              rows.push_back({s.kinds[k], s.where[k][w], format_number(s.scales[sc]), amount, format_number(s.frequencies_hz[f]), s.dofs[d],
                              format_number(s.tremor_ratio[k][w][sc][f][d])});
        }
    data.push_back({"sweep_tremor_ratio.csv",
                    csv_table({"kind", "where", "scale", "amount", "frequency_hz", "dof_measured", "ratio"}, rows),
                    "tremor with / without for every kind, place, scale, frequency and measured DOF (amount in the kind's unit)"});
    data.push_back({"sweep_objective_ratio.csv", csv_table({"kind", "where", "scale", "amount", "objective_ratio"}, orows),
                    "the objective with / without for every kind, place and scale"});
  }

  std::vector<ReportFigure> figures;
  // Overview: objective ratio, DOF where added x (kind, scale), for the joint kinds.
  std::vector<std::size_t> joint_kinds;
  std::optional<std::size_t> hand_kind;
  for (std::size_t k = 0; k < nk; ++k) {
    if (s.kinds[k] == "hand_mass") hand_kind = k;
    else joint_kinds.push_back(k);
  }
  if (!joint_kinds.empty()) {
    std::vector<std::string> cols;
    for (std::size_t k : joint_kinds)
      for (std::size_t sc = 0; sc < ns; ++sc) cols.push_back(s.kinds[k] + " x" + format_number(s.scales[sc], 6));
    std::vector<std::vector<double>> values(n);
    std::vector<double> all;
    for (std::size_t w = 0; w < n; ++w)
      for (std::size_t k : joint_kinds)
        for (std::size_t sc = 0; sc < ns; ++sc) {
          values[w].push_back(s.objective_ratio[k][w][sc]);
          all.push_back(s.objective_ratio[k][w][sc]);
        }
    data.push_back({"heat_objective.csv", matrix_csv("added_at", s.dofs, cols, values),
                    "objective ratio: rows the DOF where the element is added, columns kind and scale"});
    RatioHeatmap h;
    h.file = "heat_objective.csv";
    h.rows = n;
    h.columns = cols.size();
    h.range = ratio_range(all);
    h.title = "Objective with / without: red = tremor increases, blue = decreases";
    h.x_label = "kind and amount (multiple of the DOF's own diagonal value)";
    h.y_label = "added at";
    Panel p = ratio_panel(h);
    p.settings += "set lmargin 9\nset rmargin 14\nset bmargin 8\n";
    Figure f{.name = "fig_sweep_objective", .width_px = static_cast<int>(260 + 80 * cols.size()),
             .height_px = static_cast<int>(260 + 48 * n), .body = panel_script(p), .data_files = {h.file},
             .description = "objective ratio of every kind, place and scale"};
    figures.push_back({f, "objective ratio overview",
                       "The objective (" + weighted_name + ", aggregated over frequency) with the element added over without, for "
                       "each DOF where it is added (rows) and each kind and amount (columns). Red cells are where adding it "
                       "increases tremor (principles 5 and 6: the wrong DOF), blue cells where it suppresses tremor; the colour "
                       "scale is logarithmic and symmetric about 1 (white)."});
  }
  for (std::size_t k : joint_kinds) {
    const std::string& kind = s.kinds[k];
    // Band-mean ratio: where added x measured, one panel per scale.
    std::vector<std::string> band_files, weighted_files;
    std::vector<double> band_all, weighted_all;
    for (std::size_t sc = 0; sc < ns; ++sc) {
      std::vector<std::vector<double>> bv(n), wv(n);
      for (std::size_t w = 0; w < n; ++w) {
        bv[w] = sum.band_ratio[k][w][sc];
        wv[w] = sum.weighted_ratio[k][w][sc];
        band_all.insert(band_all.end(), bv[w].begin(), bv[w].end());
        weighted_all.insert(weighted_all.end(), wv[w].begin(), wv[w].end());
      }
      const std::string bf = "heat_band_" + kind + "_s" + std::to_string(sc + 1) + ".csv";
      const std::string wf = "heat_weighted_" + kind + "_s" + std::to_string(sc + 1) + ".csv";
      data.push_back({bf, matrix_csv("added_at", s.dofs, s.dofs, bv),
                      "band-mean tremor ratio for " + kind + " at " + scale_text(s, k, sc) + ": rows where added, columns DOF measured"});
      data.push_back({wf, matrix_csv("added_at", s.dofs, freq_names, wv),
                      "weighted (" + weighted_name + ") tremor ratio for " + kind + " at " + scale_text(s, k, sc) +
                          ": rows where added, columns frequency (Hz)"});
      band_files.push_back(bf);
      weighted_files.push_back(wf);
    }
    {
      Multiplot m;
      m.rows = 1;
      m.columns = static_cast<int>(ns);
      m.title = "Added " + kind + ": band-mean tremor with / without (" + band_text(s.frequencies_hz) + ")";
      m.left = 0.06;
      m.right = 0.92;
      m.bottom = 0.16;
      m.top = 0.86;
      m.x_spacing = 0.045;
      RatioHeatmap h;
      h.rows = n;
      h.columns = n;
      h.range = ratio_range(band_all, 2.0);  // a DOF's own tremor falls far: let it saturate
      for (std::size_t sc = 0; sc < ns; ++sc) {
        h.file = band_files[sc];
        h.title = scale_text(s, k, sc);
        h.x_label = "tremor measured at";
        h.y_label = sc == 0 ? "added at" : "";
        h.colour_box = sc + 1 == ns;
        m.panels.push_back(ratio_panel(h));
      }
      Figure f{.name = "fig_sweep_band_" + kind, .width_px = static_cast<int>(120 + 430 * ns), .height_px = 560,
               .body = multiplot_script(m), .data_files = band_files,
               .description = "band-mean tremor ratio of added " + kind + ", where added x measured, per scale"};
      figures.push_back({f, "added " + kind + ", band-mean ratio per DOF",
                         "Added " + kind + " at each DOF (rows), in the panels' multiples of that DOF's own diagonal " + kind_symbol(kind) +
                             ": band-mean tremor at each DOF (columns) with it over without. Red: the " + kind +
                             " increases tremor there; blue: it suppresses it; the diagonal is the DOF's own tremor."});
    }
    {
      Multiplot m;
      m.rows = static_cast<int>(ns);
      m.columns = 1;
      m.title = "Added " + kind + ": " + weighted_name + " with / without, per frequency";
      m.left = 0.07;
      m.right = 0.9;
      m.bottom = 0.06;
      m.top = 0.93;
      m.y_spacing = 0.07;
      RatioHeatmap h;
      h.rows = n;
      h.columns = nf;
      h.range = ratio_range(weighted_all);
      h.labels = nf <= 24;
      for (std::size_t sc = 0; sc < ns; ++sc) {
        h.file = weighted_files[sc];
        h.title = scale_text(s, k, sc);
        h.x_label = sc + 1 == ns ? "frequency (Hz)" : "";
        h.y_label = "added at";
        m.panels.push_back(ratio_panel(h));
      }
      Figure f{.name = "fig_sweep_weighted_" + kind,
               .width_px = static_cast<int>(std::max<std::size_t>(900, 200 + 58 * nf)),
               .height_px = static_cast<int>(120 + 300 * ns), .body = multiplot_script(m), .data_files = weighted_files,
               .description = "weighted tremor ratio of added " + kind + ", where added x frequency, per scale"};
      figures.push_back({f, "added " + kind + ", objective-relevant ratio per frequency",
                         "Added " + kind + " at each DOF (rows): " + weighted_name +
                             " (the objective's DOF) with it over without, at each frequency of the band (columns), one panel "
                             "per amount. Red cells are the frequencies where that DOF is the wrong place for " + kind + "."});
    }
  }
  if (hand_kind) {
    const std::size_t k = *hand_kind;
    std::vector<std::string> rows;
    std::vector<std::vector<double>> bv, wv;
    std::vector<double> all;
    for (std::size_t sc = 0; sc < ns; ++sc) {
      rows.push_back(sig(s.amounts[k][0][sc]) + " kg");
      bv.push_back(sum.band_ratio[k][0][sc]);
      wv.push_back(sum.weighted_ratio[k][0][sc]);
      all.insert(all.end(), bv.back().begin(), bv.back().end());
      all.insert(all.end(), wv.back().begin(), wv.back().end());
    }
    data.push_back({"heat_band_hand_mass.csv", matrix_csv("mass", rows, s.dofs, bv),
                    "band-mean tremor ratio for the hand mass: rows the mass, columns DOF measured"});
    data.push_back({"heat_weighted_hand_mass.csv", matrix_csv("mass", rows, freq_names, wv),
                    "weighted (" + weighted_name + ") tremor ratio for the hand mass: rows the mass, columns frequency (Hz)"});
    Multiplot m;
    m.rows = 2;
    m.columns = 1;
    m.title = "Hand mass (radius of gyration " + sig(problem.sweep.radius_of_gyration_m * 1000) + " mm): tremor with / without";
    m.left = 0.09;
    m.right = 0.9;
    m.bottom = 0.1;
    m.top = 0.88;
    m.y_spacing = 0.16;
    RatioHeatmap h;
    h.range = ratio_range(all, 2.0);
    h.rows = ns;
    h.file = "heat_band_hand_mass.csv";
    h.columns = n;
    h.title = "band-mean tremor per DOF";
    h.x_label = "tremor measured at";
    h.y_label = "mass";
    m.panels.push_back(ratio_panel(h));
    h.file = "heat_weighted_hand_mass.csv";
    h.columns = nf;
    h.labels = nf <= 24;
    h.title = weighted_name + " per frequency";
    h.x_label = "frequency (Hz)";
    m.panels.push_back(ratio_panel(h));
    Figure f{.name = "fig_sweep_hand_mass", .width_px = static_cast<int>(std::max<std::size_t>(900, 200 + 58 * nf)),
             .height_px = static_cast<int>(200 + 2 * (90 + 40 * ns)), .body = multiplot_script(m),
             .data_files = {"heat_band_hand_mass.csv", "heat_weighted_hand_mass.csv"},
             .description = "tremor ratio of a hand mass"};
    figures.push_back({f, "hand mass",
                       "A mass held in the hand (rows: its size): band-mean tremor at each DOF (top) and " + weighted_name +
                           " at each frequency (bottom), with it over without."});
  }
  for (const auto& d : data) folder.write(d.name, d.content);
  std::vector<std::string> figure_files;
  render_all(figures, folder, options, figure_files);

  // report.md
  const std::vector<Principle> principles = sweep_principles(s, sum);
  const std::vector<Cell> up = extreme_cells(s, sum, true), down = extreme_cells(s, sum, false);
  std::ostringstream md;
  md << "# Where adding inertia, damping or stiffness helps and where it hurts: " << problem.name << "\n\n";
  md << "Model **" << problem.model.name << "** (" << problem.model_path << "), problem " << problem.path << ". Written by `tremor sweep`.\n\n";
  if (!problem.description.empty()) md << problem.description << "\n\n";
  md << "**What was computed.** Each addition is made on its own";
  if (!joint_kinds.empty())
    md << ": inertia, damping and stiffness at one DOF at a time, in amounts of " << join_and([&] {
      std::vector<std::string> v;
      for (double x : s.scales) v.push_back(format_number(x, 6));
      return v;
    }()) << " times that DOF's own diagonal value of I, D or K";
  if (hand_kind)
    md << "; a mass held in the hand of " << join_and([&] {
      std::vector<std::string> v;
      for (std::size_t sc = 0; sc < ns; ++sc) v.push_back(sig(s.amounts[*hand_kind][0][sc]) + " kg");
      return v;
    }()) << " (the same multiples of " << sig(problem.sweep.reference_mass_kg) << " kg; radius of gyration "
       << sig(problem.sweep.radius_of_gyration_m * 1000) << " mm)";
  md << ". For each, the tremor at every DOF and frequency of " << band_text(s.frequencies_hz)
     << " is divided by the tremor without it: a **ratio above 1 means the addition increases tremor** (red in the figures), "
        "below 1 that it suppresses it (blue).\n\n";
  md << "**Objective:** " << objective_text(problem.objective, problem.model.muscle_names()) << "; baseline "
     << sig(s.baseline_objective, 4) << " " << unit_of(problem.objective) << ". The *weighted ratio* is " << weighted_name
     << " with over without at one frequency, the objective-relevant tremor.\n\n";

  md << "## Principles 5 and 6\n\n";
  for (const auto& p : principles)
    md << "- **Principle " << p.id << "** (" << p.statement << ") — " << (p.holds ? "**holds** in this model" : "**does not hold** here")
       << ": " << p.evidence << ".\n";
  md << "\n";
  {
    // Per kind: extremes of the objective ratio and of the weighted ratio.
    std::vector<std::vector<std::string>> rows;
    for (std::size_t k = 0; k < nk; ++k) {
      Cell lo{}, hi{}, wlo{}, whi{};
      bool first = true;
      for (std::size_t w = 0; w < s.where[k].size(); ++w)
        for (std::size_t sc = 0; sc < ns; ++sc) {
          const double o = s.objective_ratio[k][w][sc];
          const auto& v = sum.weighted_ratio[k][w][sc];
          const auto mx = std::max_element(v.begin(), v.end()), mn = std::min_element(v.begin(), v.end());
          const Cell c{k, w, sc, 0, o, o};
          if (first || o < lo.objective_ratio) lo = c;
          if (first || o > hi.objective_ratio) hi = c;
          if (first || *mx > whi.weighted_ratio) whi = {k, w, sc, static_cast<std::size_t>(mx - v.begin()), o, *mx};
          if (first || *mn < wlo.weighted_ratio) wlo = {k, w, sc, static_cast<std::size_t>(mn - v.begin()), o, *mn};
          first = false;
        }
      auto where = [&](const Cell& c) {
        return (s.kinds[k] == "hand_mass" ? sig(s.amounts[k][0][c.scale]) + " kg" : s.where[k][c.where] + " ×" + format_number(s.scales[c.scale], 6));
      };
      rows.push_back({s.kinds[k], ratio_text(lo.objective_ratio) + " (" + where(lo) + ")", ratio_text(hi.objective_ratio) + " (" + where(hi) + ")",
                      ratio_text(wlo.weighted_ratio) + " (" + where(wlo) + ", " + hz(s.frequencies_hz[wlo.frequency]) + " Hz)",
                      ratio_text(whi.weighted_ratio) + " (" + where(whi) + ", " + hz(s.frequencies_hz[whi.frequency]) + " Hz)"});
    }
    md << "Extremes per kind (the place and multiple in brackets):\n\n";
    md << md_table({"kind", "lowest objective ratio", "highest objective ratio", "lowest weighted ratio", "highest weighted ratio"}, rows)
       << "\n";
  }
  auto cell_rows = [&](const std::vector<Cell>& cells, std::size_t count) {
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < cells.size() && i < count; ++i) {
      const Cell& c = cells[i];
      rows.push_back({s.kinds[c.kind], s.where[c.kind][c.where], format_number(s.scales[c.scale], 6),
                      sig(s.amounts[c.kind][c.where][c.scale]) + " " + kind_unit(s.kinds[c.kind]), ratio_text(c.weighted_ratio),
                      hz(s.frequencies_hz[c.frequency]), ratio_text(c.objective_ratio)});
    }
    return rows;
  };
  const std::vector<std::string> cell_header{"kind", "added at", "scale", "amount", "weighted ratio", "at (Hz)", "objective ratio"};
  md << "### Where an addition increases the objective-relevant tremor (largest first, " << up.size() << " cells in all)\n\n";
  if (up.empty()) md << "Nowhere: every addition lowers or keeps the weighted tremor at every frequency.\n\n";
  else md << md_table(cell_header, cell_rows(up, 12)) << "\n";
  md << "### Where it suppresses it most (smallest first, " << down.size() << " cells in all)\n\n";
  if (down.empty()) md << "Nowhere.\n\n";
  else md << md_table(cell_header, cell_rows(down, 8)) << "\n";
  md << "Every cell is listed in sweep.json (`increases`, `decreases`).\n\n";

  md << "## Objective ratio of every addition\n\n";
  {
    std::vector<std::string> header{"added at"};
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t sc = 0; sc < ns; ++sc) header.push_back(s.kinds[k] + " ×" + format_number(s.scales[sc], 6));
    std::vector<std::vector<std::string>> rows;
    for (std::size_t w = 0; w < n; ++w) {
      std::vector<std::string> row{s.dofs[w]};
      for (std::size_t k = 0; k < nk; ++k)
        for (std::size_t sc = 0; sc < ns; ++sc) {
          if (s.kinds[k] == "hand_mass") {
            row.push_back(w == 0 ? ratio_text(s.objective_ratio[k][0][sc]) + " (hand)" : "");
            continue;
          }
          const double v = s.objective_ratio[k][w][sc];
          const std::string t = ratio_text(v);
          row.push_back(v > 1 + ratio_tolerance ? "**" + t + "**" : t);
        }
      rows.push_back(std::move(row));
    }
    md << "Objective with / without (bold: above 1, the addition increases tremor";
    if (hand_kind) md << "; the hand mass is not at a DOF and is shown once";
    md << "):\n\n" << md_table(header, rows) << "\n";
  }
  int number = 0;
  for (const auto& f : figures) md << figure_markdown(f, ++number, options.plots);
  md << "## How to read the heatmaps\n\n"
        "Every cell is a ratio of tremor amplitudes, with the element over without, on a logarithmic colour scale "
        "symmetric about 1: white is no change, red an increase, blue a decrease; the colour bar gives the range "
        "(values beyond it take the end colour) and each cell's value is printed in it where there is room. In a "
        "band-mean heatmap the row is the DOF where the element is added and the column the DOF where tremor is measured, "
        "so an off-diagonal red cell is tremor pushed into another joint. In a per-frequency heatmap the columns are "
        "frequencies: a red patch at the low end of the band and blue at the high end means the addition moved a "
        "resonance into the band.\n\n";
  md << files_section("sweep.json", "every ratio of the sweep (format tremor-sweep-result/1)", data, figure_files, options.plots,
                      gnuplot_text);
  folder.write("report.md", md.str());
}

}  // namespace tremor
