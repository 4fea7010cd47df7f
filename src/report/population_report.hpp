// Private to the report layer: the population part of `tremor optimise`'s outputs (the sections of
// ranking.md, their data files and figures, and the "population" block of ranking.json).
#pragma once

#include "json_writer.hpp"
#include "report_document.hpp"
#include "tremor/problem/intervention_problem.hpp"
#include "tremor/studies/ranking_study.hpp"

#include <vector>

namespace tremor::report_detail {

/// "Virtual population" (the ranking by the robust objective, with shares helped and harmed) and
/// "Population figures" (fan plot and histogram, with population_fan.csv, population_subjects.csv
/// and population_ranking.csv). Requires study.population.
std::vector<Section> population_sections(const InterventionProblem& problem, const RankingStudy& study, std::size_t table_rows);

/// The "population" block of ranking.json.
Json population_json(const InterventionProblem& problem, const RankingStudy& study);

/// The label and scale of the population's tremor axis (one place, so that units can change):
/// the objective's weighted outputs, in degrees for DOF outputs and mm at the hand, peak or RMS.
struct TremorAxis {
  std::string label;
  double scale = 1;
};
TremorAxis population_tremor_axis(const PopulationFan& fan, AmplitudeStatistic statistic);

}  // namespace tremor::report_detail
