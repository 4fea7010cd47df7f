// `tremor optimise`: ranking.json, ranking.csv, the figures' data and scripts, and ranking.md.
// ranking.md is built as report_detail::Sections (src/report/report_document.hpp): an untitled
// introduction, the question, the answer, the ranking, the harmful placements (when there are
// any) and the figures; its files list is a fixed sentence.
#include "tremor/report/ranking_report.hpp"

#include "json_writer.hpp"
#include "population_report.hpp"
#include "report_document.hpp"
#include "report_text.hpp"
#include "units.hpp"
#include "tremor/report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace tremor {

namespace {

using namespace report_detail;
using ojson = Json;

bool is_device(InterventionKind kind) {
  return kind == InterventionKind::attached_mass || kind == InterventionKind::tuned_absorber || kind == InterventionKind::viscoelastic_link;
}

/// A variable's name as a reader says it ("tuning_hz" is the tuning, its unit says Hz).
std::string variable_name(const std::string& name) {
  if (name == "tuning_hz") return "tuning";
  if (name == "damping_ratio") return "damping ratio";
  return name;
}

/// The amounts of a design, each after the place it acts at; a device alone in its design (its
/// long site label already names the placement) without it.
std::string amounts_text(const Design& d) {
  std::string out;
  for (const auto& iv : d.interventions) {
    const bool device = is_device(iv.kind);
    const std::string where = device && d.interventions.size() == 1 ? "" : iv.where + " ";
    for (const auto& v : iv.variables)
      out += (out.empty() ? "" : "; ") + where + (device ? variable_name(v.name) : v.name) + " " + sig(v.value, 3) +
             (v.unit == "1" || v.unit.empty() ? "" : " " + v.unit);
  }
  return out;
}

std::string cost_text(const PlacementResult& p) {
  std::string out;
  if (p.added_mass_kg > 0) out += sig(p.added_mass_kg, 3) + " kg";
  if (p.weakness_n > 0) out += (out.empty() ? "" : ", ") + sig(p.weakness_n, 3) + " N weakness";
  return out.empty() ? "–" : out;
}

/// The tightest constraint's margin -c: "active" within the problem's tolerance (shown as 0),
/// "violated" beyond it.
std::string margin_text(const PlacementResult& p, double tolerance) {
  if (std::isinf(p.constraint_margin)) return "–";
  switch (constraint_state(-p.constraint_margin, tolerance)) {
    case ConstraintState::active: return "0, active (" + p.tightest_constraint + ")";
    case ConstraintState::violated: return "violated by " + sig(-p.constraint_margin, 3) + " (" + p.tightest_constraint + ")";
    case ConstraintState::satisfied: break;
  }
  return sig(p.constraint_margin, 3) + " (" + p.tightest_constraint + ")";
}

/// A placement's rank in the table and JSON: its position among the ranked placements, none for
/// the rest (listed after them).
std::optional<int> rank_of(const SearchResult& r, std::size_t k) {
  if (!r.placements[k].ranked()) return std::nullopt;
  return static_cast<int>(k) + 1;  // ranked placements come first
}

// ---- ranking.json ------------------------------------------------------------------------------

/// ranking.json "objective", "constraints" and "optimiser": what the problem asked.
void add_problem_json(const InterventionProblem& problem, ojson& j) {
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
  cons["tolerance"] = problem.constraints.tolerance;
  j["constraints"] = cons;
  const OptimiserSpec& o = problem.search->optimiser;
  j["optimiser"] = {{"library", o.library}, {"algorithm", o.library == "ipopt" ? "ipopt" : o.algorithm},
                    {"relative_tolerance", o.relative_tolerance}, {"max_evaluations", o.max_evaluations},
                    {"multistart", problem.search->multistart}, {"seed", problem.search->seed}, {"max_devices", problem.search->max_devices}};
}

/// One entry of ranking.json "placements" (rank from 1; null for a placement that is not ranked).
ojson placement_json(const PlacementResult& p, std::optional<int> rank) {
  ojson ivs = ojson::array();
  for (const auto& iv : p.design.interventions) {
    ojson vars = ojson::array();
    for (const auto& v : iv.variables)
      vars.push_back({{"name", v.name}, {"unit", v.unit}, {"value", v.value}, {"lower", v.lower}, {"upper", v.upper}});
    ivs.push_back({{"kind", to_string(iv.kind)}, {"where", iv.where}, {"variables", vars}});
  }
  return {{"rank", rank ? ojson(*rank) : ojson(nullptr)},
          {"label", p.label},
          {"interventions", ivs},
          {"objective", number_json(p.objective)},
          {"reduction_percent", number_json(p.reduction_percent)},
          {"output_reduction_percent", to_json(p.output_reduction_percent)},
          {"status", to_string(p.optimiser.status)},
          {"message", p.optimiser.message},
          {"evaluations", p.evaluations},
          {"starts", p.starts},
          {"feasible", p.feasible},
          {"constraint_margin", number_json(p.constraint_margin)},
          {"tightest_constraint", p.tightest_constraint},
          {"added_mass_kg", p.added_mass_kg},
          {"weakness_N", p.weakness_n},
          {"harmful", p.harmful},
          {"worst_increase_percent", number_json(p.worst_increase_percent)}};
}

}  // namespace

std::string ranking_json(const InterventionProblem& problem, const RankingStudy& study) {
  const SearchResult& r = study.search;
  ojson j;
  j["format"] = "tremor-ranking/1";
  j["name"] = problem.name;
  j["model"] = problem.model.name;
  ojson postures = ojson::array();
  for (const auto& p : problem.postures) postures.push_back(p.label);
  j["postures"] = postures;
  j["posture_combination"] = to_string(problem.posture_combination);
  add_problem_json(problem, j);
  j["baseline_objective"] = r.baseline_objective;
  if (problem.input_scaling) j["input_scaling"] = input_scaling_json(*problem.input_scaling);
  j["output_names"] = r.output_names;
  j["baseline_output_tremor"] = to_json(r.baseline_output_tremor);
  j["placement_count"] = r.placements.size();
  j["ranked_count"] = std::count_if(r.placements.begin(), r.placements.end(), [](const PlacementResult& p) { return p.ranked(); });
  const PlacementResult* best = study.best_placement();
  j["best"] = best ? ojson(best->label) : ojson(nullptr);
  j["evaluations"] = r.evaluations;
  ojson placements = ojson::array();
  for (std::size_t k = 0; k < r.placements.size(); ++k) placements.push_back(placement_json(r.placements[k], rank_of(r, k)));
  j["placements"] = placements;
  if (study.loop.closed) {
    j["loop"] = {{"closed", true},
                 {"spindle_scale", study.loop.spindle_scale},
                 {"tendon_organ_scale", study.loop.tendon_organ_scale},
                 {"margin_fraction", study.loop.margin_fraction ? ojson(*study.loop.margin_fraction) : ojson(nullptr)},
                 {"margin", number_json(study.loop.margin.margin)},
                 {"margin_frequency_hz", number_json(study.loop.margin.frequency_hz)}};
  }
  if (study.open_loop) {
    const SearchResult& open = *study.open_loop;
    ojson open_placements = ojson::array();
    for (std::size_t k = 0; k < open.placements.size(); ++k) open_placements.push_back(placement_json(open.placements[k], rank_of(open, k)));
    j["open_loop"] = {{"baseline_objective", open.baseline_objective}, {"evaluations", open.evaluations}, {"placements", open_placements}};
    ojson cmp = ojson::array();
    for (const LoopComparison& c : study.comparison)
      cmp.push_back({{"placement", c.label},
                     {"closed_loop_rank", c.closed && rank_of(r, *c.closed) ? ojson(*rank_of(r, *c.closed)) : ojson(nullptr)},
                     {"open_loop_rank", c.open && rank_of(open, *c.open) ? ojson(*rank_of(open, *c.open)) : ojson(nullptr)},
                     {"open_optimum_stable_in_closed_loop", c.open_design_stable},
                     {"open_optimum_closed_loop_reduction_percent", number_json(c.open_design_closed_reduction_percent)},
                     {"closed_optimum_margin", c.closed ? number_json(c.closed_design_margin) : ojson(nullptr)},
                     {"margin_ratio", c.closed ? number_json(c.margin_ratio) : ojson(nullptr)},
                     {"sign_changes", c.sign_changes},
                     {"loses_margin", c.loses_margin}});
    j["loop_comparison"] = cmp;
  }
  if (!study.absorbers.empty()) {
    j["tremor_frequency_hz"] = study.tremor_frequency_hz;
    ojson absorbers = ojson::array();
    for (const AbsorberSummary& a : study.absorbers)
      absorbers.push_back({{"placement", r.placements[a.placement].label},
                           {"rank", rank_of(r, a.placement) ? ojson(*rank_of(r, a.placement)) : ojson(nullptr)},
                           {"absorber", a.label},
                           {"mass_kg", a.mass_kg},
                           {"tuning_hz", a.tuning_hz},
                           {"tuning_ratio", a.tuning_ratio},
                           {"damping_ratio", a.damping_ratio},
                           {"rotational", a.rotational},
                           {a.rotational ? "max_stroke_deg" : "max_stroke_mm", a.max_stroke}});
    j["absorbers"] = absorbers;
  }
  if (study.population) j["population"] = population_json(problem, study);
  return j.dump(1) + "\n";
}

std::string ranking_csv(const SearchResult& r) {
  std::vector<std::string> header{"rank", "label", "amounts", "objective", "reduction_percent"};
  for (const auto& o : r.output_names) header.push_back("reduction_" + o + "_percent");
  for (const char* h : {"status", "feasible", "constraint_margin", "tightest_constraint", "added_mass_kg", "weakness_N", "harmful", "worst_increase_percent"})
    header.push_back(h);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < r.placements.size(); ++k) {
    const PlacementResult& p = r.placements[k];
    const std::optional<int> rank = rank_of(r, k);
    std::vector<std::string> row{rank ? std::to_string(*rank) : "", p.label, amounts_text(p.design), format_number(p.objective),
                                 format_number(p.reduction_percent)};
    for (Eigen::Index i = 0; i < p.output_reduction_percent.size(); ++i) row.push_back(format_number(p.output_reduction_percent(i)));
    row.insert(row.end(), {to_string(p.optimiser.status), p.feasible ? "true" : "false", format_number(p.constraint_margin), p.tightest_constraint,
                           format_number(p.added_mass_kg), format_number(p.weakness_n), p.harmful ? "true" : "false",
                           format_number(p.worst_increase_percent)});
    rows.push_back(std::move(row));
  }
  return csv_table(header, rows);
}

namespace {

// ---- figures and their data --------------------------------------------------------------------

/// tremor_band.csv: tremor (deg, peak or RMS) per DOF across the report band, baseline then best placement.
std::string tremor_band_csv(const InterventionProblem& problem, const RankingStudy& study) {
  const std::vector<double>& band = study.report_frequencies_hz;
  const Eigen::MatrixXd& base_t = study.baseline_tremor_rad;
  const Eigen::MatrixXd& best_t = study.best_tremor_rad;
  std::vector<std::string> header{"frequency_hz"};
  for (const auto& d : problem.model.dof_names) header.push_back("baseline_" + d + "_deg");
  for (const auto& d : problem.model.dof_names) header.push_back("best_" + d + "_deg");
  const double k = dof_display(problem.report_statistic);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < band.size(); ++f) {
    const auto ff = static_cast<Eigen::Index>(f);
    std::vector<std::string> row{format_number(band[f])};
    for (Eigen::Index i = 0; i < base_t.rows(); ++i) row.push_back(format_number(k * base_t(i, ff)));
    for (Eigen::Index i = 0; i < best_t.rows(); ++i) row.push_back(format_number(k * best_t(i, ff)));
    rows.push_back(std::move(row));
  }
  return csv_table(header, rows);
}

/// reduction.csv: the reduction of the objective (%) of the placements listed in ranking.md.
std::string reduction_csv(const SearchResult& r, std::size_t table_rows) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < r.placements.size() && k < table_rows && r.placements[k].ranked(); ++k)
    rows.push_back({csv_label(r.placements[k].label), format_number(r.placements[k].reduction_percent)});
  return csv_table({"placement", "reduction_percent"}, rows);
}

/// fig_reduction: one bar per placement listed in ranking.md, its reduction of the objective.
ReportFigure reduction_figure(const SearchResult& r, std::size_t table_rows) {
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
  std::size_t bars = 0;
  for (; bars < r.placements.size() && bars < table_rows && r.placements[bars].ranked(); ++bars)
    lowest = std::min(lowest, r.placements[bars].reduction_percent);
  y.range = "[" + format_number(1.1 * lowest, 6) + ":*]";
  Panel panel =
      bar_chart_panel(chart, "Tremor reduction per placement (best " + std::to_string(bars) + ")", y);
  panel.settings += "set xtics rotate by -60 left font \",8\"\nset bmargin 12\n";
  Figure fig{"fig_reduction", 1100, 600, panel_script(panel), {"reduction.csv"}, "reduction of the objective per placement"};
  return {fig, "Reduction per placement",
          "Reduction of the objective for the best placements; a bar at 0 is a placement where adding nothing is best."};
}

/// fig_tremor_band: one panel per DOF, tremor across the band, baseline (dashed) and best (solid).
ReportFigure tremor_band_figure(const InterventionProblem& problem) {
  const std::vector<std::string>& dofs = problem.model.dof_names;
  Multiplot mp;
  mp.title = "Tremor per DOF across the band: baseline (dashed) and best placement (solid)";
  mp.columns = 4;
  mp.rows = static_cast<int>((dofs.size() + 3) / 4);
  mp.top = 0.88;
  mp.bottom = 0.09;
  mp.y_spacing = 0.16;
  const auto colours = palette_colours(Palette::okabe_ito, dofs.size());
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    Panel p;
    p.title = dofs[i];
    p.x.label = "frequency (Hz)";
    p.y.label = i % 4 == 0 ? "tremor (deg, " + statistic_word(problem.report_statistic) + ")" : "";
    LineSeries b{"tremor_band.csv", "frequency_hz", "baseline_" + dofs[i] + "_deg", "baseline", colours[i]};
    b.dash = 2;
    LineSeries s{"tremor_band.csv", "frequency_hz", "best_" + dofs[i] + "_deg", "best", colours[i]};
    p.plots = {line_clause(b), line_clause(s)};
    mp.panels.push_back(p);
  }
  Figure fig{"fig_tremor_band", 1200, 300 * mp.rows + 60, multiplot_script(mp), {"tremor_band.csv"}, "baseline vs best tremor per DOF"};
  return {fig, "Baseline vs best",
          "Tremor in every DOF across the band without intervention (dashed) and with the best placement (solid): where the "
          "device helps, and whether it moves tremor elsewhere."};
}

/// "## Figures": the two figures and the data they are drawn from.
Section figures_section(const InterventionProblem& problem, const RankingStudy& study, std::size_t table_rows) {
  Section s;
  s.title = "Figures";
  s.add_data("tremor_band.csv", tremor_band_csv(problem, study),
             "tremor (deg, " + statistic_word(problem.report_statistic) +
                 ") per DOF across the report band, without intervention and with the best placement");
  s.add_data("reduction.csv", reduction_csv(study.search, table_rows), "the reduction of the objective (%) of each placement listed");
  s.add_figure(reduction_figure(study.search, table_rows));
  s.add_figure(tremor_band_figure(problem));
  return s;
}

// ---- ranking.md --------------------------------------------------------------------------------

std::size_t harmful_count(const SearchResult& r) {
  std::size_t harmful = 0;
  for (const auto& p : r.placements) harmful += p.harmful;
  return harmful;
}

/// The question's first paragraph: the model, its postures and the objective.
std::string model_paragraph(const InterventionProblem& problem) {
  std::ostringstream md;
  md << "Model `" << problem.model.name << "`";
  if (!problem.postures.empty()) {
    md << ", robust over " << problem.postures.size() << " postures (" << to_string(problem.posture_combination) << " of the objective):";
    for (const auto& p : problem.postures) md << " `" << p.label << "`";
  }
  const TremorObjectiveSpec& o = problem.objective;
  md << ". Objective: tremor with the `" << to_string(o.phases) << "` phase assumption, outputs";
  for (Eigen::Index i = 0; i < o.output_weights.size(); ++i)
    if (o.output_weights(i) != 0) md << " " << o.output_names[static_cast<std::size_t>(i)] << " (weight " << sig(o.output_weights(i), 3) << ")";
  if (o.frequencies_hz.size() == 1) md << ", at " << sig(o.frequencies_hz[0], 3) << " Hz";
  else md << ", " << to_string(o.aggregation) << " over " << o.frequencies_hz.size() << " frequencies from " << sig(o.frequencies_hz.front(), 3)
          << " to " << sig(o.frequencies_hz.back(), 3) << " Hz";
  md << ".";
  return md.str();
}

/// The question's "Constraints:" paragraph.
std::string constraints_paragraph(const ConstraintSpec& c) {
  std::ostringstream md;
  md << "Constraints:";
  if (c.voluntary)
    md << " voluntary movement (the response to torque at each DOF from " << sig(c.voluntary->frequencies_hz.front(), 3) << " to "
       << sig(c.voluntary->frequencies_hz.back(), 3) << " Hz may fall by at most " << sig(100 * c.voluntary->max_loss, 3) << "%);";
  if (c.max_added_mass_kg) md << " added mass at most " << sig(*c.max_added_mass_kg, 3) << " kg;";
  if (c.max_weakness_n) md << " weakness at most " << sig(*c.max_weakness_n, 3) << " N;";
  if (c.max_stroke_mm) md << " a translational absorber's stroke at most " << sig(*c.max_stroke_mm, 3) << " mm;";
  if (c.max_stroke_deg) md << " a rotational absorber's stroke at most " << sig(*c.max_stroke_deg, 3) << " degrees;";
  if (c.min_reflex_margin) md << " the closed loop with the design keeps a spindle-gain margin of at least " << sig(*c.min_reflex_margin, 3) << " times kP;";
  if (!c.voluntary && !c.max_added_mass_kg && !c.max_weakness_n && !c.max_stroke_mm && !c.max_stroke_deg && !c.min_reflex_margin) md << " none;";
  md << " bounds on every amount. Feasibility tolerance " << sig(c.tolerance, 3)
     << " in each constraint's own units: a constraint within it of its limit is active, beyond it violated.";
  return md.str();
}

/// The question's "Search:" paragraph: candidates, devices at once, optimiser, evaluations.
std::string search_paragraph(const SearchSpec& s, const SearchResult& r) {
  std::ostringstream md;
  md << "Search: " << r.placements.size() << " placements (candidates:";
  for (const auto& c : s.candidates)
    md << " " << c.name << " (" << to_string(c.kind) << ", " << c.places.size() << (c.places.size() == 1 ? " place" : " places")
       << (c.max_places > 1 ? ", up to " + std::to_string(c.max_places) + " at once" : "") << ")";
  md << "; up to " << s.max_devices << " device" << (s.max_devices > 1 ? "s" : "") << " at once), amounts optimised by "
     << (s.optimiser.library == "ipopt" ? std::string("Ipopt") : "NLopt " + s.optimiser.algorithm) << " with " << s.multistart << " start"
     << (s.multistart > 1 ? "s" : "") << " each (seed " << s.seed << "); " << r.evaluations << " objective evaluations.";
  return md.str();
}

/// "## The question": model and objective, constraints, the search.
/// The closed loop's paragraph: the scales, the margin, and how designs are judged.
std::string loop_paragraph(const LoopSetting& loop) {
  std::ostringstream md;
  md << "Reflex loop: **closed** (muscle spindles and tendon organs of Syndergaard et al. 2025, exact delays), spindle scale kP = "
     << sig(loop.spindle_scale, 4);
  if (loop.margin_fraction) md << " (" << sig(100 * *loop.margin_fraction, 3) << "% of the limb's margin)";
  md << ", tendon organs " << (loop.tendon_organ_scale > 0 ? "on" : "off") << ". Without intervention the loop stays stable up to kP = "
     << sig(loop.margin.margin, 4) << " (it would oscillate at " << sig(loop.margin.frequency_hz, 3) << " Hz), "
     << sig(loop.margin_factor(), 3) << " times the kP used. Every tremor below is the closed loop's; a placement whose optimum "
     << "destabilises the loop is not ranked. The same search in open loop is beside it in \"Open and closed loop\".";
  return md.str();
}

Section question_section(const InterventionProblem& problem, const SearchResult& r, const LoopSetting& loop) {
  Section s;
  s.title = "The question";
  s.text(model_paragraph(problem));
  if (loop.closed) s.text(loop_paragraph(loop));
  s.text(constraints_paragraph(problem.constraints));
  s.text(search_paragraph(*problem.search, r));
  return s;
}

/// The answer's sentence on the best placement (or that there is none).
std::string best_paragraph(const InterventionProblem& problem, const RankingStudy& study) {
  const PlacementResult* best = study.best_placement();
  if (!best) return "No placement reduces tremor within the constraints.";
  std::ostringstream md;
  md << "**Best: " << best->label << "** — " << amounts_text(best->design) << ": the objective falls by **" << sig(best->reduction_percent, 3)
     << "%**";
  md << " (per output:";
  for (Eigen::Index i = 0; i < best->output_reduction_percent.size(); ++i)
    if (problem.objective.output_weights(i) != 0)
      md << " " << study.search.output_names[static_cast<std::size_t>(i)] << " " << sig(best->output_reduction_percent(i), 3) << "%";
  md << "); cost " << cost_text(*best) << "; tightest constraint margin " << margin_text(*best, problem.constraints.tolerance) << ".";
  return md.str();
}

/// The baseline in a person's units: the objective (deg or mm), the input (%MVC, and the patient's
/// tremor it was scaled to), and the hand's tremor with and without the best placement.
std::string baseline_paragraph(const InterventionProblem& problem, const RankingStudy& study) {
  const AmplitudeStatistic st = problem.report_statistic;
  const std::string word = statistic_word(st);
  std::string t = "Baseline objective: " + sig(objective_display(problem.objective, st) * study.search.baseline_objective, 4) + " " +
                  unit_of(problem.objective) + " (" + word + "), with the " +
                  input_text(problem.objective, problem.model.muscle_count(), problem.input_scaling) + ".";
  if (problem.measurement)
    t += fitted_input_sentence(problem.measurement->path);
  else if (!problem.input_scaling)
    t += " Without a measured tremor to scale it to (objective/input/match), read the relative changes: the amplitudes are those of "
         "that input.";
  if (study.baseline_hand_mm && study.best_hand_mm) {
    const double f = study.tremor_frequency_hz, k = hand_display(st);
    t += " The hand at " + sig(f, 3) + " Hz: " + sig(k * *study.baseline_hand_mm, 3) + " mm (" +
         sig(k * hand_acceleration_m_s2(*study.baseline_hand_mm, f), 3) + " m/s^2) " + word + " without intervention";
    if (study.best_placement())
      t += ", " + sig(k * *study.best_hand_mm, 3) + " mm (" + sig(k * hand_acceleration_m_s2(*study.best_hand_mm, f), 3) +
           " m/s^2) with the best placement";
    t += ".";
  }
  return t;
}

/// "## The answer": the baseline, the best placement, how many placements are harmful.
Section answer_section(const InterventionProblem& problem, const RankingStudy& study) {
  const SearchResult& r = study.search;
  Section s;
  s.title = "The answer";
  s.text(baseline_paragraph(problem, study));
  s.text(best_paragraph(problem, study));
  const std::size_t harmful = harmful_count(r);
  const auto unranked = static_cast<std::size_t>(
      std::count_if(r.placements.begin(), r.placements.end(), [](const PlacementResult& p) { return !p.ranked(); }));
  if (harmful > 0)
    s.text(std::to_string(harmful) + " of " + std::to_string(r.placements.size()) +
           " placements are harmful: no amount within the constraints lowers the objective (the optimum within them is to add "
           "nothing, and every probe, pulled back within the constraints, makes tremor worse; principles 5 and 6: added at the "
           "wrong place, the device makes tremor worse). They are listed below.");
  else if (unranked < r.placements.size())
    s.text("No placement is harmful: each ranked one has some amount within the constraints that the probes or the optimiser found "
           "not to make the objective worse.");
  if (unranked > 0)
    s.text(std::to_string(unranked) + " of " + std::to_string(r.placements.size()) +
           " placements are not ranked: the optimiser ended outside the constraints (beyond the tolerance) or failed. They are "
           "listed after the ranked ones, without a rank, with their status.");
  return s;
}

/// The ranking table: the best `table_rows` placements, the objective's outputs as columns.
std::string ranking_table(const InterventionProblem& problem, const SearchResult& r, std::size_t table_rows) {
  const Eigen::VectorXd& weights = problem.objective.output_weights;
  std::vector<std::string> header{"rank", "placement", "amounts", "reduction"};
  for (Eigen::Index i = 0; i < weights.size(); ++i)
    if (weights(i) != 0) header.push_back(r.output_names[static_cast<std::size_t>(i)]);
  header.insert(header.end(), {"constraint margin", "cost", "status"});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < r.placements.size() && k < table_rows; ++k) {
    const auto& p = r.placements[k];
    const std::optional<int> rank = rank_of(r, k);
    const std::string flag = p.harmful ? " (harmful)" : !p.feasible ? " (infeasible)" : !rank ? " (not ranked)" : "";
    std::vector<std::string> row{rank ? std::to_string(*rank) : "–", p.label + flag, amounts_text(p.design),
                                 sig(p.reduction_percent, 3) + "%"};
    for (Eigen::Index i = 0; i < p.output_reduction_percent.size(); ++i)
      if (weights(i) != 0) row.push_back(sig(p.output_reduction_percent(i), 3) + "%");
    row.insert(row.end(), {margin_text(p, problem.constraints.tolerance), cost_text(p), to_string(p.optimiser.status)});
    rows.push_back(std::move(row));
  }
  return table_block(header, rows);
}

/// "## Ranking": the table, where the other placements are, and ranking.csv.
Section ranking_section(const InterventionProblem& problem, const SearchResult& r, std::size_t table_rows) {
  Section s;
  s.title = "Ranking";
  s.text(ranking_table(problem, r, table_rows));
  if (r.placements.size() > table_rows)
    s.text("The other " + std::to_string(r.placements.size() - table_rows) + " placements are in `ranking.csv` and `ranking.json`.");
  s.add_data("ranking.csv", ranking_csv(r), "every placement: the ranked ones best first, then the rest (no rank)");
  return s;
}

std::string percent_or_dash(double v) { return std::isfinite(v) ? sig(v, 3) + "%" : "-"; }

/// "## Open and closed loop": the closed-loop ranking beside the same search in open loop.
Section loop_comparison_section(const InterventionProblem& problem, const RankingStudy& study, std::size_t table_rows) {
  Section s;
  s.title = "Open and closed loop";
  const SearchResult& open = *study.open_loop;
  std::size_t sign = 0, lose = 0, unstable = 0;
  for (const LoopComparison& c : study.comparison) {
    sign += c.sign_changes;
    lose += c.closed && c.loses_margin;
    unstable += c.open && !c.open_design_stable;
  }
  std::ostringstream intro;
  intro << "Each placement optimised in closed loop (its rank and reduction of the closed-loop objective) beside the same placement "
           "optimised in open loop (its rank and reduction of the open-loop objective), and that open-loop optimum judged in closed "
           "loop: what a design chosen on the open-loop model would do with the reflexes active. Margin: the closed-loop optimum's "
           "spindle-gain margin over the limb's own ("
        << sig(study.loop.margin.margin, 4) << "); below 1 the design brings the loop nearer to oscillation. Flags: **sign** where the "
        << "open-loop optimum's benefit changes sign in closed loop, **margin** where the closed-loop optimum loses margin, "
        << "**unstable** where the open-loop optimum destabilises the loop. " << sign << " placement" << (sign == 1 ? "" : "s")
        << " change sign, " << lose << " lose margin, " << unstable << " open-loop optim" << (unstable == 1 ? "um destabilises" : "a destabilise")
        << " the loop. The open-loop baseline objective is "
        << sig(objective_display(problem.objective, problem.report_statistic) * open.baseline_objective, 4) << " "
        << unit_of(problem.objective) << ", the closed-loop one "
        << sig(objective_display(problem.objective, problem.report_statistic) * study.search.baseline_objective, 4) << " "
        << unit_of(problem.objective) << ".";
  s.text(intro.str());
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < study.comparison.size() && i < table_rows; ++i) {
    const LoopComparison& c = study.comparison[i];
    auto rank = [](const SearchResult& r, std::optional<std::size_t> k) {
      if (!k) return std::string("-");
      const auto n = rank_of(r, *k);
      return n ? std::to_string(*n) : std::string("not ranked");
    };
    std::vector<std::string> flags;
    if (c.sign_changes) flags.push_back("sign");
    if (c.closed && c.loses_margin) flags.push_back("margin");
    if (c.open && !c.open_design_stable) flags.push_back("unstable");
    rows.push_back({c.label, rank(study.search, c.closed),
                    c.closed ? percent_or_dash(study.search.placements[*c.closed].reduction_percent) : "-", rank(open, c.open),
                    c.open ? percent_or_dash(open.placements[*c.open].reduction_percent) : "-",
                    c.open ? (c.open_design_stable ? percent_or_dash(c.open_design_closed_reduction_percent) : "unstable") : "-",
                    c.closed ? sig(c.margin_ratio, 3) : "-", join(flags)});
  }
  s.text(table_block({"placement", "closed-loop rank", "closed-loop reduction", "open-loop rank", "open-loop reduction",
                      "open-loop optimum in closed loop", "margin ratio", "flags"},
                     rows));
  if (study.comparison.size() > table_rows)
    s.text(std::to_string(study.comparison.size() - table_rows) + " more placements are in ranking.json (\"loop_comparison\").");
  return s;
}

/// "## Tuned absorbers": each ranked absorber's tuning, damping and largest stroke.
Section absorbers_section(const InterventionProblem& problem, const RankingStudy& study, std::size_t table_rows) {
  Section s;
  s.title = "Tuned absorbers";
  s.text("Each ranked placement's absorbers at their optimum. The tuning is the absorber's own natural frequency sqrt(k/m)/(2 pi), "
         "and its ratio is to the tremor's frequency, " + sig(study.tremor_frequency_hz, 3) +
         " Hz (where the objective is largest without intervention); the damping ratio c/(2 sqrt(k m)) is of the absorber's own "
         "frequency. The stroke is the amplitude of the absorber's motion relative to its attachment under the objective's input, "
         "the largest over the objective's frequencies" +
         (problem.constraints.max_stroke_mm || problem.constraints.max_stroke_deg
              ? std::string(" (bounded by the constraints: ") +
                    (problem.constraints.max_stroke_mm ? sig(*problem.constraints.max_stroke_mm, 3) + " mm" : std::string("none")) +
                    " translational, " +
                    (problem.constraints.max_stroke_deg ? sig(*problem.constraints.max_stroke_deg, 3) + " degrees" : std::string("none")) +
                    " rotational)."
              : std::string(" (not bounded)."))) ;
  std::vector<std::vector<std::string>> rows;
  for (const AbsorberSummary& a : study.absorbers) {
    if (rows.size() >= table_rows) break;
    const std::optional<int> rank = rank_of(study.search, a.placement);
    const std::string site = a.label.substr(a.label.find('@') + 1);
    rows.push_back({rank ? std::to_string(*rank) : "–", study.search.placements[a.placement].label, site, sig(a.mass_kg * 1000, 3) + " g",
                    sig(a.tuning_hz, 4) + " Hz", sig(a.tuning_ratio, 4), sig(a.damping_ratio, 3),
                    sig(a.max_stroke, 3) + (a.rotational ? " deg" : " mm")});
  }
  s.text(table_block({"rank", "placement", "absorber", "mass", "tuning", "tuning ratio", "damping ratio", "largest stroke"}, rows));
  if (study.best_model)
    s.text("`best_model.json` is the limb with the best placement, each absorber an extra DOF (its displacement), in the limb-model "
           "format: `tremor modes`, `impulse` and `simulate --model` read it, so the absorbers' effect can be seen in the time domain.");
  return s;
}

/// "## Harmful placements": each harmful placement's largest increase among the probes.
Section harmful_section(const SearchResult& r) {
  Section s;
  s.title = "Harmful placements";
  s.text("No amount within the constraints lowers the objective: the optimum within them adds nothing, and every probe (10%, 50% "
         "and 100% of the range, each halved toward no intervention until the constraints hold) increases it:");
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : r.placements)
    if (p.harmful) rows.push_back({p.label, "+" + sig(p.worst_increase_percent, 3) + "%"});
  s.text(table_block({"placement", "largest increase among the feasible probes"}, rows));
  return s;
}

/// The Markdown of the figures section: each figure with its caption in italics, or, without
/// figures, where their data and scripts are.
std::string figures_markdown(const Section& s, bool plots) {
  std::string md;
  std::vector<std::string> data;
  for (const auto& b : s.blocks) {
    if (!b.figure) continue;
    const Figure& f = b.figure->figure;
    md += "![" + b.figure->title + "](" + f.name + ".svg)\n\n*" + b.figure->caption + "*\n\n";
    for (const auto& d : f.data_files) data.push_back("`" + d + "`");
  }
  if (plots) return md;
  return "Figures were skipped (--no-plots); their data are in " + join_and(data) +
         ", and the gnuplot scripts beside them redraw them.\n\n";
}

/// ranking.md: the title, each section under its heading, then the files sentence.
std::string ranking_markdown(const InterventionProblem& problem, const std::vector<Section>& sections, bool plots) {
  const FigureNumbers numbers(sections);
  std::ostringstream md;
  md << "# Where to intervene: " << problem.name << "\n\n";
  int figure_number = 0;
  for (const auto& s : sections) {
    if (!s.title.empty()) md << "## " << s.title << "\n\n";
    const bool has_figures = std::any_of(s.blocks.begin(), s.blocks.end(), [](const Block& b) { return b.figure.has_value(); });
    md << (has_figures ? figures_markdown(s, plots) : blocks_markdown(s, numbers, figure_number, plots));
  }
  md << "## Files\n\n`ranking.json` (every placement: the ranked ones best first, then the rest), `ranking.csv`, `tremor_band.csv`, `reduction.csv`, and the figures' gnuplot "
        "scripts (`*.gp`).\n";
  return md.str();
}

}  // namespace

void write_ranking_report(const InterventionProblem& problem, const RankingStudy& study, const ResultsFolder& folder,
                          const RankingReportOptions& options) {
  // Fail before writing anything when figures are wanted and gnuplot cannot run.
  if (options.plots) gnuplot_version(options.gnuplot);
  folder.write("ranking.json", ranking_json(problem, study));

  std::vector<Section> sections(1);  // the untitled introduction: the problem's description
  if (!problem.description.empty()) sections[0].text(problem.description);
  sections.push_back(question_section(problem, study.search, study.loop));
  sections.push_back(answer_section(problem, study));
  sections.push_back(ranking_section(problem, study.search, options.table_rows));
  if (!study.absorbers.empty()) sections.push_back(absorbers_section(problem, study, options.table_rows));
  if (study.open_loop) sections.push_back(loop_comparison_section(problem, study, options.table_rows));
  if (harmful_count(study.search) > 0) sections.push_back(harmful_section(study.search));
  std::vector<Section> population;
  if (study.population) population = population_sections(problem, study, options.table_rows);
  if (!population.empty()) sections.push_back(population.front());
  sections.push_back(figures_section(problem, study, options.table_rows));
  if (population.size() > 1) sections.push_back(population[1]);
  write_data(folder, sections);
  render_section_figures(sections, folder, options.gnuplot, options.plots);
  folder.write("ranking.md", ranking_markdown(problem, sections, options.plots));
}

}  // namespace tremor
