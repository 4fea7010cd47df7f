#include "tremor/report/ranking_report.hpp"

#include "report_text.hpp"
#include "json_writer.hpp"
#include "tremor/report/plot.hpp"
#include "tremor/response/frequency_response.hpp"

#include <cmath>

namespace tremor {

using report_detail::md_table;
using report_detail::number_json;
using report_detail::sig;
using report_detail::to_json;
using ojson = report_detail::Json;

namespace {

std::string amounts_text(const Design& d) {
  std::string out;
  for (const auto& iv : d.interventions)
    for (const auto& v : iv.variables)
      out += (out.empty() ? "" : "; ") + iv.where + " " + v.name + " " + sig(v.value, 3) + (v.unit == "1" || v.unit.empty() ? "" : " " + v.unit);
  return out;
}

std::string cost_text(const PlacementResult& p) {
  std::string out;
  if (p.added_mass_kg > 0) out += sig(p.added_mass_kg, 3) + " kg";
  if (p.weakness_n > 0) out += (out.empty() ? "" : ", ") + sig(p.weakness_n, 3) + " N weakness";
  return out.empty() ? "–" : out;
}

std::string margin_text(const PlacementResult& p) {
  if (std::isinf(p.constraint_margin)) return "–";
  // Margins within the solvers' feasibility tolerance are an active constraint, shown as 0.
  if (std::abs(p.constraint_margin) < 1e-7) return "0, active (" + p.tightest_constraint + ")";
  return sig(p.constraint_margin, 3) + " (" + p.tightest_constraint + ")";
}

}  // namespace

std::string ranking_json(const InterventionProblem& problem, const SearchResult& r) {
  ojson j;
  j["format"] = "tremor-ranking/1";
  j["name"] = problem.name;
  j["model"] = problem.model.name;
  ojson postures = ojson::array();
  for (const auto& p : problem.postures) postures.push_back(p.label);
  j["postures"] = postures;
  j["posture_combination"] = to_string(problem.posture_combination);
  j["objective"] = {{"phases", to_string(problem.objective.phases)},
                    {"aggregation", to_string(problem.objective.aggregation)},
                    {"frequencies_hz", problem.objective.frequencies_hz},
                    {"outputs", problem.objective.output_names},
                    {"weights", to_json(problem.objective.output_weights)}};
  ojson cons = ojson::object();
  if (problem.constraints.voluntary)
    cons["voluntary"] = {{"frequencies_hz", problem.constraints.voluntary->frequencies_hz}, {"max_loss", problem.constraints.voluntary->max_loss}};
  if (problem.constraints.max_added_mass_kg) cons["max_added_mass_kg"] = *problem.constraints.max_added_mass_kg;
  if (problem.constraints.max_weakness_n) cons["max_weakness_N"] = *problem.constraints.max_weakness_n;
  j["constraints"] = cons;
  const OptimiserSpec& o = problem.search->optimiser;
  j["optimiser"] = {{"library", o.library}, {"algorithm", o.library == "ipopt" ? "ipopt" : o.algorithm},
                    {"relative_tolerance", o.relative_tolerance}, {"max_evaluations", o.max_evaluations},
                    {"multistart", problem.search->multistart}, {"seed", problem.search->seed}, {"max_devices", problem.search->max_devices}};
  j["baseline_objective"] = r.baseline_objective;
  j["output_names"] = r.output_names;
  j["baseline_output_tremor"] = to_json(r.baseline_output_tremor);
  j["placement_count"] = r.placements.size();
  j["evaluations"] = r.evaluations;
  ojson placements = ojson::array();
  int rank = 0;
  for (const auto& p : r.placements) {
    ojson ivs = ojson::array();
    for (const auto& iv : p.design.interventions) {
      ojson vars = ojson::array();
      for (const auto& v : iv.variables)
        vars.push_back({{"name", v.name}, {"unit", v.unit}, {"value", v.value}, {"lower", v.lower}, {"upper", v.upper}});
      ivs.push_back({{"kind", to_string(iv.kind)}, {"where", iv.where}, {"variables", vars}});
    }
    placements.push_back({{"rank", ++rank},
                          {"label", p.label},
                          {"interventions", ivs},
                          {"objective", number_json(p.objective)},
                          {"reduction_percent", number_json(p.reduction_percent)},
                          {"output_reduction_percent", to_json(p.output_reduction_percent)},
                          {"status", to_string(p.optimiser.status)},
                          {"message", p.optimiser.message},
                          {"evaluations", p.evaluations},
                          {"starts", p.starts},
                          {"constraint_margin", number_json(p.constraint_margin)},
                          {"tightest_constraint", p.tightest_constraint},
                          {"added_mass_kg", p.added_mass_kg},
                          {"weakness_N", p.weakness_n},
                          {"harmful", p.harmful},
                          {"worst_increase_percent", number_json(p.worst_increase_percent)}});
  }
  j["placements"] = placements;
  return j.dump(1) + "\n";
}

std::string ranking_csv(const SearchResult& r) {
  std::vector<std::string> header{"rank", "label", "amounts", "objective", "reduction_percent"};
  for (const auto& o : r.output_names) header.push_back("reduction_" + o + "_percent");
  for (const char* h : {"status", "constraint_margin", "tightest_constraint", "added_mass_kg", "weakness_N", "harmful", "worst_increase_percent"})
    header.push_back(h);
  std::vector<std::vector<std::string>> rows;
  int rank = 0;
  for (const auto& p : r.placements) {
    std::vector<std::string> row{std::to_string(++rank), p.label, amounts_text(p.design), format_number(p.objective),
                                 format_number(p.reduction_percent)};
    for (Eigen::Index i = 0; i < p.output_reduction_percent.size(); ++i) row.push_back(format_number(p.output_reduction_percent(i)));
    row.insert(row.end(), {to_string(p.optimiser.status), format_number(p.constraint_margin), p.tightest_constraint,
                           format_number(p.added_mass_kg), format_number(p.weakness_n), p.harmful ? "true" : "false",
                           format_number(p.worst_increase_percent)});
    rows.push_back(std::move(row));
  }
  return csv_table(header, rows);
}

void write_ranking_report(const InterventionProblem& problem, const RankingStudy& study, const ResultsFolder& folder,
                          const RankingReportOptions& options) {
  const SearchResult& r = study.search;
  folder.write("ranking.json", ranking_json(problem, r));
  folder.write("ranking.csv", ranking_csv(r));
  PlotOptions po;
  po.gnuplot = options.gnuplot;
  if (options.plots) gnuplot_version(options.gnuplot);

  // Baseline vs best across the report band, per DOF (the primary model).
  const PlacementResult* best = study.best_placement();
  const std::vector<double>& band = study.report_frequencies_hz;
  const Eigen::MatrixXd& base_t = study.baseline_tremor_rad;
  const Eigen::MatrixXd& best_t = study.best_tremor_rad;
  {
    std::vector<std::string> header{"frequency_hz"};
    for (const auto& d : problem.model.dof_names) header.push_back("baseline_" + d + "_mrad");
    for (const auto& d : problem.model.dof_names) header.push_back("best_" + d + "_mrad");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t f = 0; f < band.size(); ++f) {
      std::vector<std::string> row{format_number(band[f])};
      for (Eigen::Index i = 0; i < base_t.rows(); ++i) row.push_back(format_number(1e3 * base_t(i, static_cast<Eigen::Index>(f))));
      for (Eigen::Index i = 0; i < best_t.rows(); ++i) row.push_back(format_number(1e3 * best_t(i, static_cast<Eigen::Index>(f))));
      rows.push_back(std::move(row));
    }
    folder.write("tremor_band.csv", csv_table(header, rows));
  }
  {
    std::vector<std::vector<std::string>> rows;
    std::size_t shown = 0;
    for (const auto& p : r.placements) {
      if (shown++ >= options.table_rows) break;
      rows.push_back({report_detail::csv_label(p.label), format_number(p.reduction_percent)});
    }
    folder.write("reduction.csv", csv_table({"placement", "reduction_percent"}, rows));
  }
  std::vector<std::string> figures;
  {
    BarChart chart;
    chart.file = "reduction.csv";
    chart.label_column = "placement";
    chart.value_columns = {"reduction_percent"};
    chart.titles = {"tremor reduction (%)"};
    chart.colours = {palette_colour(Palette::okabe_ito, 1)};
    Axis y;
    y.label = "reduction of the objective (%)";
    // Bars start at zero (or below, for placements that make tremor worse).
    double lowest = 0;
    for (std::size_t k = 0; k < r.placements.size() && k < options.table_rows; ++k) lowest = std::min(lowest, r.placements[k].reduction_percent);
    y.range = "[" + format_number(1.1 * lowest, 6) + ":*]";
    Panel panel = bar_chart_panel(chart, "Tremor reduction per placement (best " + std::to_string(std::min(options.table_rows, r.placements.size())) + ")", y);
    panel.settings += "set xtics rotate by -60 left font \",8\"\nset bmargin 12\n";
    Figure fig{"fig_reduction", 1100, 600, panel_script(panel), {"reduction.csv"}, "reduction of the objective per placement"};
    render_figure(fig, folder.staging(), po, options.plots);
    figures.push_back("fig_reduction");
  }
  {
    Multiplot mp;
    mp.title = "Tremor per DOF across the band: baseline (dashed) and best placement (solid)";
    const std::size_t n = problem.model.dof_names.size();
    mp.columns = 4;
    mp.rows = static_cast<int>((n + 3) / 4);
    mp.top = 0.88;
    mp.bottom = 0.09;
    mp.y_spacing = 0.16;
    const auto colours = palette_colours(Palette::okabe_ito, n);
    for (std::size_t i = 0; i < n; ++i) {
      Panel p;
      p.title = problem.model.dof_names[i];
      p.x.label = "frequency (Hz)";
      p.y.label = i % 4 == 0 ? "tremor (mrad)" : "";
      LineSeries b{"tremor_band.csv", "frequency_hz", "baseline_" + problem.model.dof_names[i] + "_mrad", "baseline", colours[i]};
      b.dash = 2;
      LineSeries s{"tremor_band.csv", "frequency_hz", "best_" + problem.model.dof_names[i] + "_mrad", "best", colours[i]};
      p.plots = {line_clause(b), line_clause(s)};
      mp.panels.push_back(p);
    }
    Figure fig{"fig_tremor_band", 1200, 300 * mp.rows + 60, multiplot_script(mp), {"tremor_band.csv"}, "baseline vs best tremor per DOF"};
    render_figure(fig, folder.staging(), po, options.plots);
    figures.push_back("fig_tremor_band");
  }

  // ranking.md
  std::ostringstream md;
  md << "# Where to intervene: " << problem.name << "\n\n";
  if (!problem.description.empty()) md << problem.description << "\n\n";
  md << "## The question\n\n";
  md << "Model `" << problem.model.name << "`";
  if (!problem.postures.empty()) {
    md << ", robust over " << problem.postures.size() << " postures (" << to_string(problem.posture_combination)
       << " of the objective):";
    for (const auto& p : problem.postures) md << " `" << p.label << "`";
  }
  md << ". Objective: tremor with the `" << to_string(problem.objective.phases) << "` phase assumption, outputs";
  for (Eigen::Index i = 0; i < problem.objective.output_weights.size(); ++i)
    if (problem.objective.output_weights(i) != 0)
      md << " " << problem.objective.output_names[static_cast<std::size_t>(i)] << " (weight " << sig(problem.objective.output_weights(i), 3) << ")";
  if (problem.objective.frequencies_hz.size() == 1) md << ", at " << sig(problem.objective.frequencies_hz[0], 3) << " Hz";
  else md << ", " << to_string(problem.objective.aggregation) << " over " << problem.objective.frequencies_hz.size() << " frequencies from "
          << sig(problem.objective.frequencies_hz.front(), 3) << " to " << sig(problem.objective.frequencies_hz.back(), 3) << " Hz";
  md << ".\n\nConstraints:";
  if (problem.constraints.voluntary)
    md << " voluntary movement (the response to torque at each DOF from " << sig(problem.constraints.voluntary->frequencies_hz.front(), 3) << " to "
       << sig(problem.constraints.voluntary->frequencies_hz.back(), 3) << " Hz may fall by at most "
       << sig(100 * problem.constraints.voluntary->max_loss, 3) << "%);";
  if (problem.constraints.max_added_mass_kg) md << " added mass at most " << sig(*problem.constraints.max_added_mass_kg, 3) << " kg;";
  if (problem.constraints.max_weakness_n) md << " weakness at most " << sig(*problem.constraints.max_weakness_n, 3) << " N;";
  if (!problem.constraints.voluntary && !problem.constraints.max_added_mass_kg && !problem.constraints.max_weakness_n) md << " none;";
  md << " bounds on every amount.\n\n";
  const SearchSpec& s = *problem.search;
  md << "Search: " << r.placements.size() << " placements (candidates:";
  for (const auto& c : s.candidates) md << " " << c.name << " (" << to_string(c.kind) << ", " << c.places.size() << (c.places.size() == 1 ? " place" : " places") << (c.max_places > 1 ? ", up to " + std::to_string(c.max_places) + " at once" : "") << ")";
  md << "; up to " << s.max_devices << " device" << (s.max_devices > 1 ? "s" : "") << " at once), amounts optimised by "
     << (s.optimiser.library == "ipopt" ? std::string("Ipopt") : "NLopt " + s.optimiser.algorithm) << " with " << s.multistart
     << " start" << (s.multistart > 1 ? "s" : "") << " each (seed " << s.seed << "); " << r.evaluations << " objective evaluations.\n\n";
  md << "## The answer\n\n";
  md << "Baseline objective: " << sig(r.baseline_objective, 4) << (problem.objective.hand_output ? " mm" : " rad")
     << " (tremor per a.u. of input; a.u. 1 is each muscle's full peak force, so read the relative changes).\n\n";
  if (best) {
    md << "**Best: " << best->label << "** — " << amounts_text(best->design) << ": the objective falls by **" << sig(best->reduction_percent, 3)
       << "%**";
    md << " (per output:";
    for (Eigen::Index i = 0; i < best->output_reduction_percent.size(); ++i)
      if (problem.objective.output_weights(i) != 0)
        md << " " << r.output_names[static_cast<std::size_t>(i)] << " " << sig(best->output_reduction_percent(i), 3) << "%";
    md << "); cost " << cost_text(*best) << "; tightest constraint margin " << margin_text(*best) << ".\n\n";
  } else {
    md << "No placement reduces tremor within the constraints.\n\n";
  }
  std::size_t harmful = 0;
  for (const auto& p : r.placements) harmful += p.harmful;
  if (harmful > 0)
    md << harmful << " of " << r.placements.size()
       << " placements are harmful: every amount tried makes the objective worse, so the optimum there is to add nothing "
          "(principles 5 and 6: added at the wrong place, the device makes tremor worse). They are listed below.\n\n";
  else
    md << "No placement is harmful: each has some amount that does not make the objective worse.\n\n";
  md << "## Ranking\n\n";
  std::vector<std::string> header{"rank", "placement", "amounts", "reduction"};
  for (Eigen::Index i = 0; i < problem.objective.output_weights.size(); ++i)
    if (problem.objective.output_weights(i) != 0) header.push_back(r.output_names[static_cast<std::size_t>(i)]);
  header.insert(header.end(), {"constraint margin", "cost", "status"});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < r.placements.size() && k < options.table_rows; ++k) {
    const auto& p = r.placements[k];
    std::vector<std::string> row{std::to_string(k + 1), p.label + (p.harmful ? " (harmful)" : ""), amounts_text(p.design), sig(p.reduction_percent, 3) + "%"};
    for (Eigen::Index i = 0; i < p.output_reduction_percent.size(); ++i)
      if (problem.objective.output_weights(i) != 0) row.push_back(sig(p.output_reduction_percent(i), 3) + "%");
    row.insert(row.end(), {margin_text(p), cost_text(p), to_string(p.optimiser.status)});
    rows.push_back(std::move(row));
  }
  md << md_table(header, rows) << "\n";
  if (r.placements.size() > options.table_rows)
    md << "The other " << r.placements.size() - options.table_rows << " placements are in `ranking.csv` and `ranking.json`.\n\n";
  if (harmful > 0) {
    md << "## Harmful placements\n\nEvery probed amount (10%, 50% and 100% of the range) increases the objective:\n\n";
    std::vector<std::vector<std::string>> hrows;
    for (const auto& p : r.placements)
      if (p.harmful) hrows.push_back({p.label, "+" + sig(p.worst_increase_percent, 3) + "%"});
    md << md_table({"placement", "largest increase among the probes"}, hrows) << "\n";
  }
  md << "## Figures\n\n";
  if (options.plots) {
    md << "![Reduction per placement](fig_reduction.svg)\n\n*Reduction of the objective for the best placements; a bar at 0 is a placement "
          "where adding nothing is best.*\n\n";
    md << "![Baseline vs best](fig_tremor_band.svg)\n\n*Tremor in every DOF across the band without intervention (dashed) and with the best "
          "placement (solid): where the device helps, and whether it moves tremor elsewhere.*\n\n";
  } else {
    md << "Figures were skipped (--no-plots); their data are in `reduction.csv` and `tremor_band.csv`, and the gnuplot scripts beside them redraw them.\n\n";
  }
  md << "## Files\n\n`ranking.json` (every placement, best first), `ranking.csv`, `tremor_band.csv`, `reduction.csv`, and the figures' gnuplot "
        "scripts (`*.gp`).\n";
  folder.write("ranking.md", md.str());
}

}  // namespace tremor
