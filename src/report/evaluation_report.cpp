// `tremor evaluate`: the JSON, CSV, figures (gnuplot) and report.md of an evaluation. Keys and
// files are documented in include/tremor/report/evaluation_report.hpp. report.md is built as
// report_detail::Sections (src/report/report_document.hpp): an untitled introduction, the summary
// (which holds the data files and the figures) and one section per design.
#include "tremor/report/evaluation_report.hpp"

#include "intervention_common.hpp"
#include "json_writer.hpp"
#include "report_document.hpp"
#include "report_text.hpp"
#include "tremor/report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace tremor {

namespace {

using ordered_json = report_detail::Json;
using namespace report_detail;

/// Joint tremor as shown (deg, peak or RMS) per rad, and its column suffix.
double dof_scale(const EvaluationResult& r) { return dof_display(r.statistic); }
std::string deg_unit(const EvaluationResult& r) { return "deg, " + statistic_word(r.statistic); }

// ---- evaluation.json -------------------------------------------------------------------------

/// evaluation.json "constraints_spec": the limits the problem set (null where it set none).
ordered_json constraints_spec_json(const ConstraintSpec& spec) {
  ordered_json cs;
  if (spec.voluntary) {
    cs["voluntary"] = {{"frequencies_hz", spec.voluntary->frequencies_hz}, {"max_loss", spec.voluntary->max_loss}};
  } else {
    cs["voluntary"] = nullptr;
  }
  cs["max_added_mass_kg"] = spec.max_added_mass_kg ? ordered_json(*spec.max_added_mass_kg) : ordered_json(nullptr);
  cs["max_weakness_N"] = spec.max_weakness_n ? ordered_json(*spec.max_weakness_n) : ordered_json(nullptr);
  cs["tolerance"] = spec.tolerance;
  return cs;
}

/// evaluation.json "baseline": the unmodified model.
ordered_json baseline_json(const EvaluationResult& r, bool hand) {
  ordered_json b;
  b["objective"] = number_json(r.baseline_objective);
  b["objective_per_frequency"] = to_json(r.baseline_objective_per_frequency);
  b["tremor_rad"] = to_json(r.baseline_tremor);
  b["tremor_band_mean_rad"] = to_json(row_means(r.baseline_tremor));
  if (hand) {
    b["hand_tremor_mm"] = to_json(Eigen::VectorXd(r.baseline_hand_tremor_mm.row(0).transpose()));
    b["hand_tremor_band_mean_mm"] = number_json(row_means(r.baseline_hand_tremor_mm)(0));
  }
  b["constraints"] = checks_json(r.baseline_constraints);
  return b;
}

/// A design's "variables": every variable of the problem's design with its value and bounds.
ordered_json variables_json(const DesignAssessment& d) {
  ordered_json vars = ordered_json::array();
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    const DesignVariable& v = d.variables[i];
    vars.push_back({{"label", d.variable_labels[i]},
                    {"unit", v.unit},
                    {"value", number_json(d.x(static_cast<Eigen::Index>(i)))},
                    {"lower", number_json(v.lower)},
                    {"upper", number_json(v.upper)}});
  }
  return vars;
}

/// A design's "postures" and "robust": the objective in each posture and combined.
void add_postures_json(const EvaluationResult& r, const DesignAssessment& d, ordered_json& dj) {
  ordered_json ps = ordered_json::array();
  for (const auto& po : d.postures)
    ps.push_back({{"label", po.label},
                  {"objective_before", number_json(po.objective_before)},
                  {"objective_after", number_json(po.objective_after)},
                  {"reduction_percent", number_json(reduction_percent(po.objective_before, po.objective_after))}});
  dj["postures"] = ps;
  dj["robust"] = {{"combine", to_string(r.combine)},
                  {"objective_before", number_json(d.robust_before)},
                  {"objective_after", number_json(d.robust_after)},
                  {"reduction_percent", number_json(reduction_percent(d.robust_before, d.robust_after))}};
}

/// One entry of evaluation.json "designs".
ordered_json design_json(const EvaluationResult& r, const DesignAssessment& d, bool hand) {
  ordered_json dj;
  dj["label"] = d.label;
  dj["interventions"] = d.interventions;
  dj["variables"] = variables_json(d);
  dj["objective_before"] = number_json(r.baseline_objective);
  dj["objective_after"] = number_json(d.objective);
  dj["reduction_percent"] = number_json(reduction_percent(r.baseline_objective, d.objective));
  dj["objective_per_frequency"] = to_json(d.objective_per_frequency);
  dj["tremor_before_rad"] = to_json(r.baseline_tremor);
  dj["tremor_after_rad"] = to_json(d.tremor);
  const Eigen::VectorXd base_mean = row_means(r.baseline_tremor), after_mean = row_means(d.tremor);
  dj["tremor_band_mean_before_rad"] = to_json(base_mean);
  dj["tremor_band_mean_after_rad"] = to_json(after_mean);
  Eigen::VectorXd red(after_mean.size());
  for (Eigen::Index i = 0; i < red.size(); ++i) red(i) = reduction_percent(base_mean(i), after_mean(i));
  dj["tremor_band_mean_reduction_percent"] = to_json(red);
  if (hand) {
    dj["hand_tremor_after_mm"] = to_json(Eigen::VectorXd(d.hand_tremor_mm.row(0).transpose()));
    dj["hand_tremor_band_mean_after_mm"] = number_json(row_means(d.hand_tremor_mm)(0));
  }
  dj["constraints"] = checks_json(d.constraints);
  dj["feasible"] = d.feasible;
  dj["added_mass_kg"] = number_json(d.added_mass_kg);
  dj["weakness_N"] = number_json(d.weakness_n);
  if (r.robust) add_postures_json(r, d, dj);
  return dj;
}

bool has_hand(const EvaluationResult& r) { return r.baseline_hand_tremor_mm.size() > 0; }

}  // namespace

std::string evaluation_json(const EvaluationResult& r) {
  ordered_json j;
  j["format"] = "tremor-evaluation-result/1";
  j["problem"] = problem_json(r.problem_name, r.problem_description, r.problem_path, r.model_name, r.model_path);
  j["objective"] = objective_json(r.objective, r.muscles);
  if (r.input_scaling) j["input_scaling"] = input_scaling_json(*r.input_scaling);
  j["constraints_spec"] = constraints_spec_json(r.constraint_spec);
  j["dofs"] = r.dofs;
  j["report_frequencies_hz"] = r.report_frequencies_hz;
  const bool hand = has_hand(r);
  j["baseline"] = baseline_json(r, hand);
  ordered_json designs = ordered_json::array();
  for (const auto& d : r.designs) designs.push_back(design_json(r, d, hand));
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
        rows.push_back({csv_label(d.label), r.dofs[i], format_number(r.report_frequencies_hz[f]), format_number(dof_scale(r) * before),
                        format_number(dof_scale(r) * after), format_number(after / before)});
      }
  const std::string sfx = r.statistic == AmplitudeStatistic::rms ? "_deg_rms" : "_deg";
  return csv_table({"design", "dof", "frequency_hz", "tremor_before" + sfx, "tremor_after" + sfx, "ratio"}, rows);
}

namespace {

// ---- data files --------------------------------------------------------------------------------

/// The column name of design k (0-based) in the wide CSV files: design_1, design_2, ...
std::string design_column(std::size_t k) { return "design_" + std::to_string(k + 1); }

/// tremor_band_mean.csv: band-mean tremor per DOF (deg), baseline then each design.
std::string band_mean_csv(const EvaluationResult& r) {
  std::vector<std::string> header{"dof", "baseline"};
  for (std::size_t k = 0; k < r.designs.size(); ++k) header.push_back(design_column(k));
  const Eigen::VectorXd base_mean = row_means(r.baseline_tremor);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r.dofs.size(); ++i) {
    std::vector<std::string> row{r.dofs[i], format_number(dof_scale(r) * base_mean(static_cast<Eigen::Index>(i)))};
    for (const auto& d : r.designs) row.push_back(format_number(dof_scale(r) * row_means(d.tremor)(static_cast<Eigen::Index>(i))));
    rows.push_back(std::move(row));
  }
  return csv_table(header, rows);
}

/// The files-list line of tremor_band_mean.csv, which names the design behind each column.
std::string band_mean_description(const EvaluationResult& r) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < r.designs.size(); ++k) names.push_back(design_column(k) + " = " + r.designs[k].label);
  return "band-mean tremor per DOF (" + deg_unit(r) + "), baseline then each design (" + join(names, "; ") + ")";
}

/// tremor_spectrum.csv: tremor (deg) against frequency, per DOF, baseline then each design.
std::string spectrum_csv(const EvaluationResult& r) {
  const std::size_t n = r.dofs.size();
  std::vector<std::string> header{"frequency_hz"};
  for (const auto& d : r.dofs) header.push_back("baseline_" + d);
  for (std::size_t k = 0; k < r.designs.size(); ++k)
    for (const auto& d : r.dofs) header.push_back(design_column(k) + "_" + d);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < r.report_frequencies_hz.size(); ++f) {
    const auto ff = static_cast<Eigen::Index>(f);
    std::vector<std::string> row{format_number(r.report_frequencies_hz[f])};
    for (std::size_t i = 0; i < n; ++i) row.push_back(format_number(dof_scale(r) * r.baseline_tremor(static_cast<Eigen::Index>(i), ff)));
    for (const auto& d : r.designs)
      for (std::size_t i = 0; i < n; ++i) row.push_back(format_number(dof_scale(r) * d.tremor(static_cast<Eigen::Index>(i), ff)));
    rows.push_back(std::move(row));
  }
  return csv_table(header, rows);
}

/// objective_per_frequency.csv: J(w) at the objective's frequencies, baseline then each design.
std::string objective_per_frequency_csv(const EvaluationResult& r) {
  std::vector<std::string> header{"frequency_hz", "baseline"};
  for (std::size_t k = 0; k < r.designs.size(); ++k) header.push_back(design_column(k));
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < r.objective.frequencies_hz.size(); ++f) {
    const auto ff = static_cast<Eigen::Index>(f);
    const double k = objective_display(r.objective, r.statistic);
    std::vector<std::string> row{format_number(r.objective.frequencies_hz[f]), format_number(k * r.baseline_objective_per_frequency(ff))};
    for (const auto& d : r.designs) row.push_back(format_number(k * d.objective_per_frequency(ff)));
    rows.push_back(std::move(row));
  }
  return csv_table(header, rows);
}

/// constraints.csv: every constraint value of the baseline and of each design.
std::string constraints_csv(const EvaluationResult& r) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : r.baseline_constraints)
    rows.push_back({"baseline", csv_label(c.name), format_number(c.value), c.met() ? "true" : "false", to_string(c.state)});
  for (const auto& d : r.designs)
    for (const auto& c : d.constraints)
      rows.push_back({csv_label(d.label), csv_label(c.name), format_number(c.value), c.met() ? "true" : "false", to_string(c.state)});
  return csv_table({"design", "constraint", "value", "satisfied", "state"}, rows);
}

/// Every CSV file of the evaluation, in the order of the files list.
void add_data_files(const EvaluationResult& r, Section& s) {
  s.add_data("tremor.csv", evaluation_tremor_csv(r),
             "tremor per design, DOF and report frequency, before and after (" + deg_unit(r) + "), and their ratio");
  s.add_data("tremor_band_mean.csv", band_mean_csv(r), band_mean_description(r));
  s.add_data("tremor_spectrum.csv", spectrum_csv(r),
             "tremor (" + deg_unit(r) + ") against frequency: one column per DOF for the baseline and for each design");
  s.add_data("objective_per_frequency.csv", objective_per_frequency_csv(r),
             "the objective at each of its frequencies J(w) (" + unit_of(r.objective) + "), baseline then each design");
  s.add_data("constraints.csv", constraints_csv(r),
             "every constraint value c of the baseline and of each design: met (satisfied or active) when c <= " +
                 sig(r.constraint_spec.tolerance, 3) + ", the problem's tolerance");
}

// ---- figures -----------------------------------------------------------------------------------

const char* const baseline_colour = "#999999";

/// One colour per design (the baseline is grey).
std::vector<std::string> design_colours(const EvaluationResult& r) { return palette_colours(Palette::okabe_ito, r.designs.size() + 1); }

/// fig_tremor_band_mean: clustered bars of band-mean tremor per DOF, baseline and each design.
ReportFigure band_mean_figure(const EvaluationResult& r) {
  const std::vector<std::string> colours = design_colours(r);
  BarChart c;
  c.file = "tremor_band_mean.csv";
  c.label_column = "dof";
  c.value_columns.push_back("baseline");
  c.titles.push_back("baseline");
  c.colours.push_back(baseline_colour);
  for (std::size_t k = 0; k < r.designs.size(); ++k) {
    c.value_columns.push_back(design_column(k));
    c.titles.push_back(r.designs[k].label);
    c.colours.push_back(colours[k]);
  }
  Axis y;
  y.label = "band-mean tremor (" + deg_unit(r) + ")";
  y.range = "[0:*]";
  Panel p = bar_chart_panel(c, "Tremor per DOF, mean over " + band_text(r.report_frequencies_hz), y);
  p.key = "top left";
  Figure f{.name = "fig_tremor_band_mean", .width_px = 1000, .height_px = 560, .body = panel_script(p),
           .data_files = {c.file}, .description = "band-mean tremor per DOF, baseline and each design"};
  return {f, "band-mean tremor per DOF",
          "Band-mean tremor at each DOF without intervention (grey) and with each design (colours): the "
          "objective's DOF should fall; watch the others for tremor moved rather than removed."};
}

/// The panel of DOF i in fig_tremor_spectrum; `key_here` puts the legend into it.
Panel spectrum_panel(const EvaluationResult& r, std::size_t i, std::size_t columns, bool key_here) {
  const std::vector<std::string> colours = design_colours(r);
  Panel p;
  p.title = r.dofs[i];
  p.x.label = "frequency (Hz)";
  p.y.label = i % columns == 0 ? "tremor (" + deg_unit(r) + ")" : "";
  p.y.log = true;
  p.y.format = "%g";
  LineSeries base{"tremor_spectrum.csv", "frequency_hz", "baseline_" + r.dofs[i], key_here ? "baseline" : "", baseline_colour};
  base.width = 2.5;
  p.plots.push_back(line_clause(base));
  for (std::size_t k = 0; k < r.designs.size(); ++k) {
    LineSeries s{"tremor_spectrum.csv", "frequency_hz", design_column(k) + "_" + r.dofs[i], key_here ? r.designs[k].label : "",
                 colours[k]};
    s.dash = k == 0 ? 1 : 2;
    p.plots.push_back(line_clause(s));
  }
  if (key_here) p.key = "top right font \",8\"";
  return p;
}

/// The legend of fig_tremor_spectrum, drawn in the grid's empty slot.
Panel spectrum_legend(const EvaluationResult& r) {
  const std::vector<std::string> colours = design_colours(r);
  Panel legend;
  legend.settings = "unset border\nunset tics\nunset grid\nset xrange [0:1]\nset yrange [0:1]\n";
  legend.key = "center center";
  legend.plots.push_back(std::string("NaN with lines lw 2.5 lc rgb ") + gp_quote(baseline_colour) + " title " + gp_quote("baseline"));
  for (std::size_t k = 0; k < r.designs.size(); ++k)
    legend.plots.push_back("NaN with lines lw 1.5 dt " + std::to_string(k == 0 ? 1 : 2) + " lc rgb " + gp_quote(colours[k]) + " title " +
                           gp_quote(r.designs[k].label));
  return legend;
}

/// fig_tremor_spectrum: one panel per DOF, tremor against frequency, baseline and each design.
ReportFigure spectrum_figure(const EvaluationResult& r) {
  const std::size_t n = r.dofs.size();
  const std::size_t cols = n > 4 ? 4 : n;
  Multiplot m;
  m.columns = static_cast<int>(cols);
  m.rows = static_cast<int>((n + cols - 1) / cols);
  m.title = "Tremor against frequency (" + deg_unit(r) + "): baseline (grey) and designs";
  m.top = 0.9;
  m.bottom = 0.1;
  m.y_spacing = 0.12;
  // The legend goes into the grid's empty slot when there is one, else into the first panel.
  const bool full_grid = n % cols == 0;
  for (std::size_t i = 0; i < n; ++i) m.panels.push_back(spectrum_panel(r, i, cols, i == 0 && full_grid));
  if (!full_grid) m.panels.push_back(spectrum_legend(r));
  Figure f{.name = "fig_tremor_spectrum", .width_px = 1200, .height_px = 300 * m.rows + 80, .body = multiplot_script(m),
           .data_files = {"tremor_spectrum.csv"}, .description = "tremor against frequency at each DOF, baseline and designs"};
  return {f, "tremor against frequency",
          "Tremor at each DOF across the report band without intervention (grey, thick) and with each "
          "design: where a curve rises above the grey one, the design increases tremor there."};
}

/// fig_objective: J(w) at each of the objective's frequencies, baseline and each design.
ReportFigure objective_figure(const EvaluationResult& r) {
  const std::vector<std::string> colours = design_colours(r);
  Panel p;
  p.title = "Objective at each of its frequencies";
  p.x.label = "frequency (Hz)";
  p.y.label = "J(w) (" + unit_of(r.objective) + ")";
  p.y.range = "[0:*]";
  LineSeries base{"objective_per_frequency.csv", "frequency_hz", "baseline", "baseline", baseline_colour};
  base.width = 2.5;
  base.style = "linespoints";
  p.plots.push_back(line_clause(base));
  for (std::size_t k = 0; k < r.designs.size(); ++k) {
    LineSeries s{"objective_per_frequency.csv", "frequency_hz", design_column(k), r.designs[k].label, colours[k]};
    s.style = "linespoints";
    p.plots.push_back(line_clause(s));
  }
  p.key = "outside right";
  Figure f{.name = "fig_objective", .width_px = 1000, .height_px = 480, .body = panel_script(p),
           .data_files = {"objective_per_frequency.csv"}, .description = "the objective per frequency, baseline and designs"};
  return {f, "objective per frequency",
          "The objective J(w) at each of its frequencies, before (grey) and with each design; the "
          "objective itself aggregates these (" + to_string(r.objective.aggregation) + ")."};
}

// ---- report.md -------------------------------------------------------------------------------

/// The "**Constraints:**" paragraph: the limits the problem set.
std::string constraints_paragraph(const ConstraintSpec& spec) {
  std::vector<std::string> cons;
  if (spec.voluntary)
    cons.push_back("voluntary movement: the driving-point response |G3_ii| at every DOF may fall by at most " +
                   fixed(100 * spec.voluntary->max_loss, 0) + "% at " + band_text(spec.voluntary->frequencies_hz));
  if (spec.max_added_mass_kg) cons.push_back("added mass at most " + sig(*spec.max_added_mass_kg) + " kg");
  if (spec.max_weakness_n) cons.push_back("weakness (peak force removed, sum of r_k C_k) at most " + sig(*spec.max_weakness_n) + " N");
  if (spec.max_stroke_mm) cons.push_back("a translational absorber's stroke (its motion relative to its attachment) at most " + sig(*spec.max_stroke_mm) + " mm");
  if (spec.max_stroke_deg) cons.push_back("a rotational absorber's stroke at most " + sig(*spec.max_stroke_deg) + " degrees");
  if (spec.min_reflex_margin) cons.push_back("the closed loop keeps a spindle-gain margin of at least " + sig(*spec.min_reflex_margin) + " times kP");
  return "**Constraints:** " + (cons.empty() ? std::string("none") : join(cons, "; ")) + ".";
}

/// The untitled introduction: model and problem, description, objective, constraints, band.
Section introduction(const EvaluationResult& r) {
  Section s;
  s.text("Model **" + r.model_name + "** (" + r.model_path + "), problem " + r.problem_path + ". Written by `tremor evaluate`.");
  if (!r.problem_description.empty()) s.text(r.problem_description);
  s.text("**Objective:** " + objective_text(r.objective, r.muscles, r.input_scaling) + ". Baseline value **" +
         sig(objective_display(r.objective, r.statistic) * r.baseline_objective, 4) + " " +
         unit_of(r.objective) + "**." +
         (r.measurement_path ? fitted_input_sentence(*r.measurement_path) : std::string()));
  s.text(constraints_paragraph(r.constraint_spec));
  if (r.loop.closed) {
    std::string margins;
    for (const DesignAssessment& d : r.designs)
      margins += (margins.empty() ? "" : "; ") + d.label + " " + sig(d.reflex_margin, 4) + " (lost at " + sig(d.reflex_margin_hz, 3) + " Hz)";
    s.text("**Reflex loop:** closed (muscle spindles and tendon organs of Syndergaard et al. 2025, exact delays), spindle scale kP = " +
           sig(r.loop.spindle_scale, 4) +
           (r.loop.margin_fraction ? " (" + sig(100 * *r.loop.margin_fraction, 3) + "% of the limb's margin)" : std::string()) +
           ", tendon organs " + (r.loop.tendon_organ_scale > 0 ? "on" : "off") + ". The limb's spindle-gain margin is " +
           sig(r.loop.margin.margin, 4) + " (lost at " + sig(r.loop.margin.frequency_hz, 3) + " Hz); with each design: " + margins +
           ". Every tremor below is the closed loop's; a design that destabilised the loop would have been refused.");
  }
  s.text("Tremor is reported over " + band_text(r.report_frequencies_hz) + "; the band mean is the mean over those frequencies. " +
         "A constraint value c is met when c ≤ " + sig(r.constraint_spec.tolerance, 3) +
             " (the problem's tolerance, in the constraint's own units): satisfied below −" + sig(r.constraint_spec.tolerance, 3) +
             ", active (at its limit) within the tolerance of 0, violated above it.");
  return s;
}

/// The summary table: one row per design, objective before and after, cost, constraints.
std::string summary_table(const EvaluationResult& r) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& d : r.designs) {
    std::size_t violated = 0, active = 0;
    for (const auto& c : d.constraints) {
      violated += c.state == ConstraintState::violated;
      active += c.state == ConstraintState::active;
    }
    const std::string met = active ? "met, " + std::to_string(active) + " active" : "all satisfied";
    const double k = objective_display(r.objective, r.statistic);
    std::vector<std::string> row{d.label, sig(k * r.baseline_objective, 4), sig(k * d.objective, 4),
                                 fixed(reduction_percent(r.baseline_objective, d.objective), 1) + "%", sig(d.added_mass_kg),
                                 sig(d.weakness_n),
                                 d.constraints.empty() ? "–" : (d.feasible ? met : std::to_string(violated) + " violated")};
    if (r.robust) row.push_back(fixed(reduction_percent(d.robust_before, d.robust_after), 1) + "%");
    rows.push_back(std::move(row));
  }
  std::vector<std::string> header{"design", "objective before (" + unit_of(r.objective) + ")", "after", "reduction",
                                  "added mass (kg)", "weakness (N)", "constraints"};
  if (r.robust) header.push_back("reduction over postures (" + to_string(r.combine) + ")");
  return table_block(header, rows);
}

/// The sentence naming the design with the lowest objective.
std::string best_design_sentence(const EvaluationResult& r) {
  const auto best = std::min_element(r.designs.begin(), r.designs.end(),
                                     [](const DesignAssessment& a, const DesignAssessment& b) { return a.objective < b.objective; });
  return "The lowest objective comes from **" + best->label + "** (" + fixed(reduction_percent(r.baseline_objective, best->objective), 1) +
         "% below the baseline)" + (best->feasible ? "" : ", but it violates a constraint") + ".";
}

/// "## Summary": the table, the best design, the figures (all of them) and every data file.
Section summary_section(const EvaluationResult& r) {
  Section s;
  s.title = "Summary";
  s.text(summary_table(r));
  s.text(best_design_sentence(r));
  add_data_files(r, s);
  s.add_figure(band_mean_figure(r));
  if (r.report_frequencies_hz.size() > 1) s.add_figure(spectrum_figure(r));
  if (r.objective.frequencies_hz.size() > 1) s.add_figure(objective_figure(r));
  return s;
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

/// A design's variables: value, bounds and unit of each.
std::string variables_table(const DesignAssessment& d) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    const DesignVariable& var = d.variables[i];
    rows.push_back({d.variable_labels[i], sig(d.x(static_cast<Eigen::Index>(i)), 4), "[" + sig(var.lower) + ", " + sig(var.upper) + "]",
                    var.unit});
  }
  return table_block({"variable", "value", "bounds", "unit"}, rows);
}

/// A design's objective before and after, its added mass and weakness.
std::string design_objective_line(const EvaluationResult& r, const DesignAssessment& d) {
  const double k = objective_display(r.objective, r.statistic);
  return "Objective " + sig(k * r.baseline_objective, 4) + " → " + sig(k * d.objective, 4) + " " + unit_of(r.objective) + " (" +
         fixed(reduction_percent(r.baseline_objective, d.objective), 1) + "% reduction); added mass " + sig(d.added_mass_kg) +
         " kg; weakness " + sig(d.weakness_n) + " N.";
}

/// A row of the tremor table: band means before and after, their change, the shown frequencies.
std::vector<std::string> tremor_row(const std::string& name, const Eigen::MatrixXd& before, const Eigen::MatrixXd& after, Eigen::Index i,
                                    double scale, const std::vector<std::size_t>& shown) {
  const double mean_before = row_means(before)(i), mean_after = row_means(after)(i);
  std::vector<std::string> row{name, sig(scale * mean_before), sig(scale * mean_after), fixed(-reduction_percent(mean_before, mean_after), 1) + "%"};
  for (std::size_t f : shown) {
    const auto ff = static_cast<Eigen::Index>(f);
    row.push_back(sig(scale * before(i, ff)) + " → " + sig(scale * after(i, ff)));
  }
  return row;
}

/// A design's tremor per DOF (deg) and, with a hand Jacobian, hand displacement (mm).
std::string tremor_table(const EvaluationResult& r, const DesignAssessment& d, const std::vector<std::size_t>& shown) {
  std::vector<std::string> header{"DOF", "band mean before (" + deg_unit(r) + ")", "after", "change"};
  for (std::size_t f : shown) header.push_back(hz(r.report_frequencies_hz[f]) + " Hz before → after");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r.dofs.size(); ++i)
    rows.push_back(tremor_row(r.dofs[i], r.baseline_tremor, d.tremor, static_cast<Eigen::Index>(i), dof_scale(r), shown));
  if (has_hand(r)) {
    rows.push_back(tremor_row("hand (mm, " + statistic_word(r.statistic) + ")", r.baseline_hand_tremor_mm, d.hand_tremor_mm, 0,
                              hand_display(r.statistic), shown));
  }
  return table_block(header, rows);
}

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

/// Indices of the voluntary constraints shown: the largest c of each DOF, DOF in first-seen order.
std::vector<std::size_t> worst_voluntary(const std::vector<ConstraintCheck>& constraints) {
  std::map<std::string, std::size_t> worst;  // DOF -> index of its largest c
  std::vector<std::string> order;
  for (std::size_t c = 0; c < constraints.size(); ++c) {
    const std::string& name = constraints[c].name;
    if (name.rfind("voluntary ", 0) != 0) continue;
    const std::string dof = name.substr(10, name.find(" at ") - 10);
    const auto it = worst.find(dof);
    if (it == worst.end()) {
      worst[dof] = c;
      order.push_back(dof);
    } else if (constraints[c].value > constraints[it->second].value) {
      it->second = c;
    }
  }
  std::vector<std::size_t> out;
  for (const auto& dof : order) out.push_back(worst[dof]);
  return out;
}

/// A design's constraints: the worst frequency of each voluntary one, the others in full.
std::string constraints_table(const EvaluationResult& r, const DesignAssessment& d) {
  auto row = [&](std::size_t c, const std::string& suffix) {
    const ConstraintCheck& k = d.constraints[c];
    const std::string state = k.state == ConstraintState::violated ? "**violated**" : to_string(k.state);
    return std::vector<std::string>{k.name + suffix, sig(k.value, 4), state, constraint_note(r, c, k)};
  };
  std::vector<std::vector<std::string>> rows;
  for (std::size_t c : worst_voluntary(d.constraints)) rows.push_back(row(c, " (worst frequency)"));
  for (std::size_t c = 0; c < d.constraints.size(); ++c)
    if (d.constraints[c].name.rfind("voluntary ", 0) != 0) rows.push_back(row(c, ""));
  return table_block({"constraint", "value c", "state", "meaning"}, rows);
}

/// A design's objective in each posture of the problem and combined.
std::string postures_table(const EvaluationResult& r, const DesignAssessment& d) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& po : d.postures)
    rows.push_back({po.label, sig(po.objective_before, 4), sig(po.objective_after, 4),
                    fixed(reduction_percent(po.objective_before, po.objective_after), 1) + "%"});
  rows.push_back({"combined (" + to_string(r.combine) + ")", sig(d.robust_before, 4), sig(d.robust_after, 4),
                  fixed(reduction_percent(d.robust_before, d.robust_after), 1) + "%"});
  return table_block({"posture", "before", "after", "reduction"}, rows);
}

/// "## Design k: <label>": variables, objective, tremor, constraints and postures of one design.
Section design_section(const EvaluationResult& r, std::size_t k, const std::vector<std::size_t>& shown) {
  const DesignAssessment& d = r.designs[k];
  Section s;
  s.title = "Design " + std::to_string(k + 1) + ": " + d.label;
  s.text("Interventions switched on: " + join(d.interventions) + ".");
  s.text(variables_table(d));
  s.text(design_objective_line(r, d));
  s.text("Tremor per DOF (" + deg_unit(r) + (has_hand(r) ? "; hand displacement in mm" : "") +
         "), band mean and at some report frequencies (every frequency is in tremor.csv and evaluation.json):");
  s.text(tremor_table(r, d, shown));
  if (!d.constraints.empty()) {
    s.text(std::string("Constraints (") + (d.feasible ? "all met" : "**some violated**") + "; every frequency in constraints.csv):");
    s.text(constraints_table(r, d));
  }
  if (r.robust) {
    s.text("Objective in each posture of the problem:");
    s.text(postures_table(r, d));
  }
  return s;
}

/// report.md: the title, each section (a heading when it has a title) and the files list.
std::string report_markdown(const EvaluationResult& r, const std::vector<Section>& sections, const std::vector<std::string>& figure_files,
                            bool plots, const std::string& gnuplot_text) {
  const FigureNumbers numbers(sections);
  std::ostringstream md;
  md << "# Intervention evaluation: " << r.problem_name << "\n\n";
  int figure_number = 0;
  for (const auto& s : sections) {
    if (!s.title.empty()) md << "## " << s.title << "\n\n";
    md << blocks_markdown(s, numbers, figure_number, plots);
  }
  md << "## Files in this folder\n\n";
  md << files_markdown("evaluation.json", "every number of the evaluation (format tremor-evaluation-result/1)", sections, figure_files,
                       plots, gnuplot_text);
  return md.str();
}

}  // namespace

void write_evaluation_report(const EvaluationResult& r, const ResultsFolder& folder, const InterventionReportOptions& options) {
  std::string gnuplot_text;
  // Fail before writing anything when figures are wanted and gnuplot cannot run.
  if (options.plots) gnuplot_text = gnuplot_version(options.gnuplot);
  folder.write("evaluation.json", evaluation_json(r));

  std::vector<Section> sections{introduction(r), summary_section(r)};
  const std::vector<std::size_t> shown = shown_frequencies(r.report_frequencies_hz);
  for (std::size_t k = 0; k < r.designs.size(); ++k) sections.push_back(design_section(r, k, shown));
  write_data(folder, sections);
  const std::vector<std::string> figure_files = render_section_figures(sections, folder, options.gnuplot, options.plots);
  folder.write("report.md", report_markdown(r, sections, figure_files, options.plots, gnuplot_text));
}

}  // namespace tremor
