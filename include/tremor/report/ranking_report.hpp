// Outputs of `tremor optimise`: ranking.json, ranking.csv, ranking.md and its figures.
//
// ranking.json (format "tremor-ranking/1"): name, model, postures, objective {phases,
// aggregation, frequencies_hz, outputs, weights}, constraints (with their tolerance), optimiser,
// baseline_objective, baseline_output_tremor, output_names, placement_count, ranked_count, best
// (the label of the best placement, as ranking.md's "Best" line and the command's summary name it,
// or null), evaluations, placements: the ranked ones (feasible within the tolerance, usable
// status, finite objective) best first, then the rest; each with rank (from 1; null when not
// ranked), label, interventions [{kind, where, variables [{name, unit, value, lower, upper}]}],
// objective, reduction_percent, output_reduction_percent (per objective output), status, message,
// evaluations, starts, feasible, constraint_margin, tightest_constraint, added_mass_kg,
// weakness_N, harmful, worst_increase_percent. Nothing time-dependent is in it: the same problem
// and seed give the same file.
#pragma once

#include "tremor/problem/intervention_problem.hpp"
#include "tremor/report/files.hpp"
#include "tremor/studies/ranking_study.hpp"

#include <string>

namespace tremor {

std::string ranking_json(const InterventionProblem& problem, const RankingStudy& study);
std::string ranking_csv(const SearchResult& result);

struct RankingReportOptions {
  bool plots = true;
  std::string gnuplot = "gnuplot";
  std::size_t table_rows = 25;  ///< placements listed in ranking.md (all are in the CSV and JSON)
};

/// Writes ranking.json, ranking.csv, ranking.md, tremor_band.csv, reduction.csv and the figures.
void write_ranking_report(const InterventionProblem& problem, const RankingStudy& study, const ResultsFolder& folder,
                          const RankingReportOptions& options);

}  // namespace tremor
