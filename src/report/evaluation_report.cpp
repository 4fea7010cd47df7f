// `tremor evaluate`: the JSON, CSV, figures (gnuplot) and report.md of an evaluation. Keys and
// files are documented in include/tremor/report/evaluation_report.hpp.
#include "tremor/report/evaluation_report.hpp"

#include "intervention_common.hpp"
#include "json_writer.hpp"
#include "report_text.hpp"
#include "tremor/report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

namespace tremor {

namespace {

using ordered_json = report_detail::Json;
using report_detail::number_json;
using report_detail::to_json;
using namespace report_detail;

}  // namespace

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
  if (hand) j["hand_axes"] = std::vector<std::string>{"hand_x", "hand_y", "hand_z"};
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
      dj["robust"] = {{"combine", to_string(r.combine)},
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
    if (r.robust) header.push_back(std::string("reduction over postures (") + (to_string(r.combine)) + ")");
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
      rows.push_back({std::string("combined (") + (to_string(r.combine)) + ")",
                      sig(d.robust_before, 4), sig(d.robust_after, 4), fixed(reduction_percent(d.robust_before, d.robust_after), 1) + "%"});
      md << "Objective in each posture of the problem:\n\n" << md_table({"posture", "before", "after", "reduction"}, rows) << "\n";
    }
  }
  md << files_section("evaluation.json", "every number of the evaluation (format tremor-evaluation-result/1)", data, figure_files,
                      options.plots, gnuplot_text);
  folder.write("report.md", md.str());
}

}  // namespace tremor
