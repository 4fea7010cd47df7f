// `tremor optimise`: where to intervene and how much, ranked.
#include "cli_common.hpp"

#include "tremor/io/intervention_problem.hpp"
#include "tremor/io/model_io.hpp"
#include "tremor/optimise/placement_search.hpp"
#include "tremor/report/ranking_report.hpp"
#include "tremor/studies/fit_input_study.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

namespace tremor::cli {

Command add_optimise(CLI::App& app) {
  struct Opts : FolderOptions {
    std::string library, algorithm;
    int threads = 0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "optimise",
      "Search where to intervene and how much: enumerate the placements of the problem's candidate devices\n"
      "(within the device limits), optimise the amounts of each with NLopt or Ipopt, and rank them.\n"
      "Writes ranking.md, ranking.csv, ranking.json and figures into the results folder.");
  sub->alias("optimize");
  add_folder_options(sub, *o, "Intervention problem JSON with \"candidates\" and \"search\" (problems/default.json, ...)");
  sub->add_option("--library", o->library, "Override the problem's optimiser library: nlopt or ipopt");
  sub->add_option("--algorithm", o->algorithm, "Override the NLopt algorithm (LD_SLSQP, LD_MMA, LN_COBYLA, LN_BOBYQA, GN_DIRECT_L, ...)");
  sub->add_option("--threads", o->threads, "Placements optimised at once (default: the problem's, 2)")->check(integer_in(1, 64));
  return {sub, [o]() {
            const auto start = std::chrono::steady_clock::now();
            InterventionProblem problem = load_problem_in_patient_units(o->problem);
            if (!problem.search)
              throw InputError(o->problem, "/candidates", "a list of candidate interventions for optimise", "none");
            if (!o->library.empty()) {
              if (o->library != "nlopt" && o->library != "ipopt") throw UsageError("--library: expected nlopt or ipopt, found '" + o->library + "'");
              problem.search->optimiser.library = o->library;
            }
            if (!o->algorithm.empty()) {
              if (problem.search->optimiser.library == "ipopt")
                throw UsageError("--algorithm: expected no NLopt algorithm with the Ipopt library, found '" + o->algorithm + "'");
              if (!known_nlopt_algorithm(o->algorithm))
                throw UsageError("--algorithm: expected an NLopt algorithm name (offered: " + nlopt_algorithm_list() + "), found '" +
                                 o->algorithm + "'");
              problem.search->optimiser.algorithm = o->algorithm;
            }
            if (o->threads > 0) problem.search->threads = o->threads;
            const std::string out = o->out.empty() ? "results/" + problem.name : o->out;
            const std::vector<std::string> inputs = files_read(problem);
            ResultsFolder folder(out, o->force, {inputs.begin(), inputs.end()});
            auto last = std::chrono::steady_clock::now();
            const auto progress_cb = [&](std::size_t done, std::size_t total) {
              if (o->quiet) return;
              const auto now = std::chrono::steady_clock::now();
              const double elapsed = std::chrono::duration<double>(now - start).count();
              // Progress only for runs over a second, at most a few lines a second.
              if ((elapsed > 1.0 && std::chrono::duration<double>(now - last).count() > 0.25) || (done == total && elapsed > 1.0)) {
                last = now;
                char line[128];
                std::snprintf(line, sizeof line, "optimise: %zu of %zu placements (%.1f s)", done, total, elapsed);
                progress(line);
              }
            };
            const RankingStudy study = run_ranking_study(problem, progress_cb);
            const SearchResult& result = study.search;
            RankingReportOptions ro;
            ro.plots = !o->no_plots;
            ro.gnuplot = o->gnuplot;
            write_ranking_report(problem, study, folder, ro);
            // The limb with the best placement's absorbers as extra DOF, for the time-domain commands.
            if (study.best_model) folder.write("best_model.json", model_to_json(*study.best_model));
            folder.commit();
            const double seconds = seconds_since(start);
            if (!o->quiet) {
              std::cerr << "\n";
              if (const PlacementResult* best = study.best_placement())
                std::cerr << "optimise: best " << best->label << ", objective reduced by " << best->reduction_percent << "%\n";
              else
                std::cerr << "optimise: no placement reduces tremor within the constraints\n";
              const auto ranked = std::count_if(result.placements.begin(), result.placements.end(), [](const PlacementResult& p) { return p.ranked(); });
              std::cerr << "optimise: " << result.placements.size() << " placements (" << ranked << " ranked, "
                        << result.placements.size() - static_cast<std::size_t>(ranked) << " outside the constraints or failed), "
                        << result.evaluations << " evaluations, wrote " << folder.target().string() << " in " << seconds << " s\n";
              if (const auto& pop = study.population; pop && !pop->designs.empty())
                std::cerr << "optimise: over " << pop->subjects.size() << " virtual subjects (" << pop->redraws << " draws redrawn) the robust best is "
                          << pop->designs.front().label << " (helps " << 100 * pop->designs.front().helped_fraction << "%, harms "
                          << 100 * pop->designs.front().harmed_fraction << "%); " << pop->subject_evaluations << " subject evaluations in "
                          << pop->seconds << " s (" << 1e6 * pop->seconds / static_cast<double>(pop->subject_evaluations) << " us each, wall)\n";
            }
            return 0;
          }};
}

}  // namespace tremor::cli
