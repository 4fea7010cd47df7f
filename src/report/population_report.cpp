// The population part of `tremor optimise`'s report: ranking.md's "Virtual population" and
// "Population figures" sections, their CSV files and figures, and ranking.json's population block.
// Shares of subjects are printed as percentages; the robust objective as a percentage of each
// subject's own tremor without intervention.
#include "population_report.hpp"

#include "units.hpp"

#include "tremor/report/plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tremor::report_detail {

namespace {

std::string pc(double fraction) { return sig(100.0 * fraction, 3) + "%"; }

std::string amounts(const Design& d) {
  std::string out;
  for (const auto& iv : d.interventions)
    for (const auto& v : iv.variables)
      out += (out.empty() ? "" : "; ") + (d.interventions.size() > 1 ? iv.where + " " : "") + v.name + " " + sig(v.value, 3) +
             (v.unit == "1" || v.unit.empty() ? "" : " " + v.unit);
  return out;
}

std::string measure_text(const RobustSpec& r) {
  switch (r.measure) {
    case RobustMeasure::mean: return "the mean over the subjects";
    case RobustMeasure::worst: return "the worst subject";
    case RobustMeasure::cvar:
      return "the conditional value at risk at " + sig(100 * r.level, 3) + "% (the mean over the " + sig(100 * (1 - r.level), 3) +
             "% of subjects the design helps least; softplus smoothing " + sig(r.smoothing, 3) + ")";
  }
  return "";
}

std::string measure_short(const RobustSpec& r) {
  if (r.measure == RobustMeasure::cvar) return "CVaR " + sig(100 * r.level, 3) + "%";
  return to_string(r.measure);
}

std::string distributions_text(const PopulationSpec& s) {
  std::vector<std::string> parts;
  if (s.t1_s) parts.push_back("t1 uniform on " + sig(1000 * s.t1_s->low, 3) + "–" + sig(1000 * s.t1_s->high, 3) + " ms");
  if (s.t2_s) parts.push_back("t2 uniform on " + sig(1000 * s.t2_s->low, 3) + "–" + sig(1000 * s.t2_s->high, 3) + " ms");
  auto lognormal = [&](const char* what, double sd) {
    if (sd > 0) parts.push_back(std::string(what) + " times a log-normal factor (sd of the log " + sig(sd, 3) + ")");
  };
  lognormal("I", s.inertia_log_sd);
  lognormal("D", s.damping_log_sd);
  lognormal("K", s.stiffness_log_sd);
  lognormal("each muscle's peak force", s.peak_force_log_sd);
  if (s.segment_length_sd > 0) parts.push_back("each segment length times 1 + " + sig(s.segment_length_sd, 3) + " z (z standard normal)");
  lognormal("each muscle's input amplitude", s.input_log_sd);
  if (parts.empty()) return "no parameter varied";
  return join(parts, "; ");
}

std::string design_column(const PopulationDesign& d) { return "reduction_" + csv_label(d.label) + "_percent"; }

std::size_t subject_designs(const PopulationResult& pop) {
  return std::min<std::size_t>(static_cast<std::size_t>(std::max(0, pop.spec.subject_table_designs)), pop.designs.size());
}

std::string ranking_table_csv(const PopulationResult& pop) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < pop.designs.size(); ++k) {
    const PopulationDesign& d = pop.designs[k];
    rows.push_back({std::to_string(k + 1), csv_label(d.label), std::to_string(d.nominal_rank), csv_label(amounts(d.design)),
                    format_number(100 * d.robust_objective), format_number(100 * d.nominal_robust_objective),
                    format_number(100 * d.helped_fraction), format_number(100 * d.harmed_fraction), format_number(d.median_percent),
                    format_number(d.p10_percent), format_number(d.p90_percent), format_number(d.mean_percent),
                    format_number(d.nominal_reduction_percent), d.reoptimised ? "true" : "false", d.feasible ? "true" : "false"});
  }
  return csv_table({"robust_rank", "label", "nominal_rank", "amounts", "robust_objective_percent_of_baseline",
                    "nominal_amounts_robust_objective_percent_of_baseline", "helped_percent", "harmed_percent",
                    "median_reduction_percent", "p10_reduction_percent", "p90_reduction_percent", "mean_reduction_percent",
                    "nominal_model_reduction_percent", "reoptimised", "feasible"},
                   rows);
}

std::string subjects_csv(const PopulationResult& pop) {
  std::vector<std::string> header{"subject", "posture", "t1_ms", "t2_ms", "inertia_scale", "damping_scale", "stiffness_scale",
                                  "upper_arm_scale", "forearm_scale", "hand_scale", "baseline_objective"};
  const std::size_t designs = subject_designs(pop);
  for (std::size_t k = 0; k < designs; ++k) header.push_back(design_column(pop.designs[k]));
  std::vector<std::vector<std::string>> rows;
  for (std::size_t s = 0; s < pop.subjects.size(); ++s) {
    const SubjectParameters& p = pop.subjects[s];
    const auto i = static_cast<Eigen::Index>(s);
    auto ms = [](double v) { return std::isfinite(v) ? format_number(1000 * v) : std::string(""); };
    std::vector<std::string> row{std::to_string(s + 1), csv_label(pop.posture_labels[p.posture]), ms(p.t1_s), ms(p.t2_s),
                                 format_number(p.inertia_scale), format_number(p.damping_scale), format_number(p.stiffness_scale),
                                 format_number(p.length_scale(0)), format_number(p.length_scale(1)), format_number(p.length_scale(2)),
                                 format_number(pop.baseline_objective(i))};
    for (std::size_t k = 0; k < designs; ++k) row.push_back(format_number(pop.designs[k].reduction_percent(i)));
    rows.push_back(row);
  }
  return csv_table(header, rows);
}

std::string fan_csv(const PopulationResult& pop, const TremorAxis& axis) {
  const PopulationFan& f = pop.fan;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < f.frequencies_hz.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    rows.push_back({format_number(f.frequencies_hz[k]), format_number(axis.scale * f.without_p10(i)), format_number(axis.scale * f.without_p50(i)),
                    format_number(axis.scale * f.without_p90(i)), format_number(axis.scale * f.with_p10(i)),
                    format_number(axis.scale * f.with_p50(i)), format_number(axis.scale * f.with_p90(i))});
  }
  return csv_table({"frequency_hz", "without_p10", "without_median", "without_p90", "with_p10", "with_median", "with_p90"}, rows);
}

ReportFigure fan_figure(const PopulationResult& pop, const TremorAxis& axis) {
  Panel p;
  const std::string best = pop.designs.empty() ? "no design" : pop.designs.front().label;
  p.title = "Tremor over " + std::to_string(pop.subjects.size()) + " virtual subjects: median and 10-90% band";
  p.x.label = "frequency (Hz)";
  p.y.label = axis.label;
  p.key = "top right";
  const std::string grey = "#999999", blue = palette_colour(Palette::okabe_ito, 1);
  p.plots = {"'population_fan.csv' using 1:(column(\"without_p10\")):(column(\"without_p90\")) with filledcurves fs transparent solid 0.25 "
             "noborder lc rgb " + gp_quote(grey) + " title \"without: 10-90%\"",
             "'population_fan.csv' using 1:(column(\"with_p10\")):(column(\"with_p90\")) with filledcurves fs transparent solid 0.3 "
             "noborder lc rgb " + gp_quote(blue) + " title " + gp_quote("with " + best + ": 10-90%"),
             line_clause({"population_fan.csv", "frequency_hz", "without_median", "without: median", grey, 1, 1, "lines", 2.0, 2}),
             line_clause({"population_fan.csv", "frequency_hz", "with_median", "with: median", blue, 1, 1, "lines", 2.0, 1})};
  Figure fig{"fig_population_fan", 1000, 600, panel_script(p), {"population_fan.csv"}, "population fan: tremor without and with the robust best design"};
  return {fig, "Population fan",
          "Tremor across the report band over the virtual subjects without intervention (grey) and with the best design by the robust "
          "objective (" + best + ", blue): the median and the band from the 10th to the 90th percentile at each frequency."};
}

ReportFigure histogram_figure(const PopulationResult& pop, const std::vector<std::size_t>& shown, double bin_percent) {
  Panel p;
  p.title = "Reduction of the objective over the subjects";
  p.x.label = "reduction of the objective (%)";
  p.y.label = "subjects (%)";
  p.key = "top left";
  const double n = static_cast<double>(pop.subjects.size());
  p.settings = "bw = " + format_number(bin_percent, 6) + "\nbin(x) = bw * floor(x / bw) + bw / 2\nset boxwidth bw * 0.9 absolute\n"
               "set style fill transparent solid 0.5 noborder\nset arrow from 0, graph 0 to 0, graph 1 nohead dt 2 lc rgb \"#555555\"\n";
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const PopulationDesign& d = pop.designs[shown[k]];
    p.plots.push_back("'population_subjects.csv' using (bin(column(" + gp_quote(design_column(d)) + "))):(100.0 / " + format_number(n) +
                      ") smooth frequency with boxes lc rgb " + gp_quote(palette_colour(Palette::okabe_ito, k + 1)) + " title " +
                      gp_quote(d.label + (shown[k] == 0 ? " (robust best)" : pop.nominal_winner && shown[k] == *pop.nominal_winner ? " (nominal best)" : "")));
  }
  Figure fig{"fig_population_histogram", 1000, 600, panel_script(p), {"population_subjects.csv"}, "histogram of the reduction over subjects"};
  return {fig, "Reduction histogram",
          "How the reduction of the objective spreads over the subjects (bins of " + sig(bin_percent, 3) +
              " percentage points), for the best design by the robust objective and the nominal winner; left of the dashed line a "
              "subject is made worse."};
}

}  // namespace

TremorAxis population_tremor_axis(const PopulationFan& fan, AmplitudeStatistic statistic) {
  const std::string word = statistic_word(statistic);
  if (fan.hand) return {"tremor at the hand (mm, " + word + ")", hand_display(statistic)};
  return {"distal tremor, weighted sum of " + join(fan.outputs) + " (deg, " + word + ")", dof_display(statistic)};
}

std::vector<Section> population_sections(const InterventionProblem& problem, const RankingStudy& study, std::size_t table_rows) {
  const PopulationResult& pop = *study.population;
  const PopulationProblem& spec = pop.spec;
  Section s;
  s.title = "Virtual population";
  std::ostringstream md;
  md << "The ranking is judged again over " << pop.subjects.size() << " virtual subjects (seed " << spec.sample.seed << "), each drawn from "
     << (pop.posture_labels.size() == 1 ? "the posture `" + pop.posture_labels.front() + "`" : "one of the postures (uniformly) " + [&] {
          std::vector<std::string> l;
          for (const auto& p : pop.posture_labels) l.push_back("`" + p + "`");
          return join_and(l);
        }())
     << " with " << distributions_text(spec.sample) << ". "
     << (pop.redraws == 0 ? "No draw was unphysical."
                          : count_of(pop.redraws, "draw was", "draws were") + " unphysical and redrawn (first: " + pop.redraw_reasons.front() + ").")
     << " The same subjects judge every placement.";
  s.text(md.str());
  std::ostringstream how;
  how << "Each subject's objective is taken relative to its own without intervention (r = J(x) / J(0)); the robust objective is "
      << measure_text(spec.robust) << " of r, printed as a percentage of the baseline (100%: no change). The "
      << count_of(static_cast<std::size_t>(std::max(0, spec.reoptimise)), "best placement", "best placements")
      << " of the nominal ranking had their amounts re-optimised for it (from the nominal optimum, at most " << spec.max_evaluations
      << " evaluations); the constraints (voluntary movement, budgets) are those of the nominal model, not of each subject. The others are "
         "judged at their nominal optimum. A subject is helped when its objective falls by at least "
      << sig(spec.helped_reduction_percent, 3) << "%, harmed when it rises.";
  s.text(how.str());
  if (!pop.designs.empty()) {
    const PopulationDesign& best = pop.designs.front();
    std::ostringstream ans;
    ans << "**Robust best: " << best.label << "** (" << amounts(best.design) << "): " << measure_short(spec.robust) << " "
        << sig(100 * best.robust_objective, 3) << "% of baseline; it helps " << pc(best.helped_fraction) << " of the subjects and harms "
        << pc(best.harmed_fraction) << "; median reduction " << sig(best.median_percent, 3) << "% (10-90%: " << sig(best.p10_percent, 3)
        << "% to " << sig(best.p90_percent, 3) << "%). ";
    if (const PlacementResult* nb = study.best_placement()) {
      if (pop.nominal_winner && *pop.nominal_winner == 0)
        ans << "The nominal winner stays the winner.";
      else if (pop.nominal_winner) {
        const PopulationDesign& w = pop.designs[*pop.nominal_winner];
        ans << "The nominal winner, " << nb->label << ", ranks " << *pop.nominal_winner + 1 << " by the robust objective ("
            << sig(100 * w.robust_objective, 3) << "% of baseline; it harms " << pc(w.harmed_fraction) << " of the subjects).";
      }
    }
    s.text(ans.str());
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < pop.designs.size() && k < table_rows; ++k) {
    const PopulationDesign& d = pop.designs[k];
    rows.push_back({std::to_string(k + 1), d.label + (d.feasible ? "" : " (infeasible)"), std::to_string(d.nominal_rank), amounts(d.design),
                    sig(100 * d.robust_objective, 4) + "%", pc(d.helped_fraction), pc(d.harmed_fraction), sig(d.median_percent, 3) + "%",
                    sig(d.p10_percent, 3) + "% to " + sig(d.p90_percent, 3) + "%", sig(d.nominal_reduction_percent, 3) + "%",
                    d.reoptimised ? (d.moved ? "yes" : "tried, nominal kept") : "no"});
  }
  s.text(table_block({"robust rank", "placement", "nominal rank", "amounts", measure_short(spec.robust) + " (of baseline)",
                      "helped (≥" + sig(spec.helped_reduction_percent, 3) + "%)", "harmed", "median reduction", "10-90% of the reduction",
                      "nominal model's reduction", "re-optimised"},
                     rows));
  s.text("`population_ranking.csv` lists every ranked placement so; `population_subjects.csv` each subject's parameters, its objective "
         "without intervention and its reduction (%) under the best " +
         std::to_string(subject_designs(pop)) + " designs; `population_fan.csv` the fan's quantiles; ranking.json's `population` block all of it.");

  Section f;
  f.title = "Population figures";
  const TremorAxis axis = population_tremor_axis(pop.fan, problem.report_statistic);
  f.add_data("population_ranking.csv", ranking_table_csv(pop), "every ranked placement judged over the population, by the robust objective");
  f.add_data("population_subjects.csv", subjects_csv(pop), "per subject: its parameters and the reduction (%) of the best designs");
  f.add_data("population_fan.csv", fan_csv(pop, axis), "quantiles over the subjects of the tremor across the band, without and with the robust best");
  if (!pop.designs.empty()) {
    f.add_figure(fan_figure(pop, axis));
    std::vector<std::size_t> shown{0};
    if (pop.nominal_winner && *pop.nominal_winner != 0 && *pop.nominal_winner < subject_designs(pop)) shown.push_back(*pop.nominal_winner);
    double lo = 0, hi = 0;
    for (std::size_t k : shown) {
      lo = std::min(lo, pop.designs[k].reduction_percent.minCoeff());
      hi = std::max(hi, pop.designs[k].reduction_percent.maxCoeff());
    }
    // About 40 bins over the range, at a round width.
    const double raw = std::max(1e-3, (hi - lo) / 40);
    const double step = std::pow(10.0, std::floor(std::log10(raw)));
    const double bin = raw / step < 2 ? 2 * step : raw / step < 5 ? 5 * step : 10 * step;
    f.add_figure(histogram_figure(pop, shown, bin));
  }
  (void)problem;
  return {s, f};
}

Json population_json(const InterventionProblem& problem, const RankingStudy& study) {
  (void)problem;
  const PopulationResult& pop = *study.population;
  const PopulationSpec& s = pop.spec.sample;
  Json dist;
  auto range = [](const std::optional<UniformRange>& r) { return r ? Json{{"low", r->low}, {"high", r->high}} : Json(nullptr); };
  dist["t1_s"] = range(s.t1_s);
  dist["t2_s"] = range(s.t2_s);
  dist["log_sd"] = Json{{"inertia", s.inertia_log_sd}, {"damping", s.damping_log_sd}, {"stiffness", s.stiffness_log_sd}, {"peak_force", s.peak_force_log_sd}};
  dist["segment_length_sd"] = s.segment_length_sd;
  dist["input_log_sd"] = s.input_log_sd;
  Json j;
  j["subjects"] = pop.subjects.size();
  j["seed"] = static_cast<long long>(s.seed);
  j["postures"] = pop.posture_labels;
  j["distributions"] = dist;
  j["redraws"] = pop.redraws;
  j["robust"] = Json{{"measure", to_string(pop.spec.robust.measure)}, {"level", pop.spec.robust.level}, {"smoothing", pop.spec.robust.smoothing}};
  j["helped_reduction_percent"] = pop.spec.helped_reduction_percent;
  j["reoptimise"] = pop.spec.reoptimise;
  j["max_evaluations"] = pop.spec.max_evaluations;
  j["constraints_on"] = "nominal model";
  j["robust_best"] = pop.designs.empty() ? Json(nullptr) : Json(pop.designs.front().label);
  const PlacementResult* nb = study.best_placement();
  j["nominal_best"] = nb ? Json(nb->label) : Json(nullptr);
  j["nominal_best_robust_rank"] = pop.nominal_winner ? Json(*pop.nominal_winner + 1) : Json(nullptr);
  Json designs = Json::array();
  for (std::size_t k = 0; k < pop.designs.size(); ++k) {
    const PopulationDesign& d = pop.designs[k];
    Json amounts_json = Json::array();
    for (const auto& iv : d.design.interventions)
      for (const auto& v : iv.variables)
        amounts_json.push_back(Json{{"where", iv.where}, {"name", v.name}, {"unit", v.unit}, {"value", v.value}});
    designs.push_back(Json{{"robust_rank", k + 1},
                           {"label", d.label},
                           {"nominal_rank", d.nominal_rank},
                           {"amounts", amounts_json},
                           {"reoptimised", d.reoptimised},
                           {"amounts_changed", d.moved},
                           {"optimiser_status", d.reoptimised ? Json(d.optimiser_status) : Json(nullptr)},
                           {"evaluations", d.evaluations},
                           {"feasible", d.feasible},
                           {"robust_objective_percent_of_baseline", number_json(100 * d.robust_objective)},
                           {"nominal_amounts_robust_objective_percent_of_baseline", number_json(100 * d.nominal_robust_objective)},
                           {"nominal_model_reduction_percent", number_json(d.nominal_reduction_percent)},
                           {"helped_percent", number_json(100 * d.helped_fraction)},
                           {"harmed_percent", number_json(100 * d.harmed_fraction)},
                           {"median_reduction_percent", number_json(d.median_percent)},
                           {"p10_reduction_percent", number_json(d.p10_percent)},
                           {"p90_reduction_percent", number_json(d.p90_percent)},
                           {"mean_reduction_percent", number_json(d.mean_percent)}});
  }
  j["designs"] = designs;
  return j;
}

}  // namespace tremor::report_detail
