// `tremor analyse`: the tremor-propagation study of a problem file, into a results folder.
#include "cli_common.hpp"

#include "tremor/io/analysis_problem.hpp"
#include "tremor/report/analysis_report.hpp"

#include <chrono>
#include <iostream>

namespace tremor::cli {

Command add_analyse(CLI::App& app) {
  auto o = std::make_shared<FolderOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyse",
      "Reproduce the tremor-propagation study (Corie & Charles 2019; torque input: Davidson & Charles 2017)\n"
      "from a problem file: time-domain progression, impulse responses and settling times, magnitude ratios\n"
      "and resonances, phasors, the magnitude table, largest contributors, coupling analysis, sensitivity,\n"
      "and principles 1-4 checked. Writes report.md, analysis.json, CSVs and figures (SVG, PNG).");
  sub->alias("analyze");
  add_folder_options(sub, *o, "Analysis problem JSON (format tremor-analysis-problem/1; problems/corie2019.json, ...)");
  return {sub, [o]() {
            const auto start = std::chrono::steady_clock::now();
            AnalysisProblem problem = load_analysis_problem(o->problem);
            const LoopSetting loop = close_loop(problem);
            const std::string out = o->out.empty() ? "results/" + problem.options.name : o->out;
            const std::vector<std::string> inputs = files_read(problem);
            ResultsFolder folder(out, o->force, {inputs.begin(), inputs.end()});
            auto say = [&](const std::string& line) {
              if (!o->quiet) progress("analyse: " + line);
            };
            StudyResult result = run_study(problem.model, problem.options, say);
            result.loop = loop;
            say("writing the report");
            AnalysisReportOptions ro;
            ro.plots = !o->no_plots;
            ro.gnuplot = o->gnuplot;
            write_analysis_report(result, folder, ro);
            folder.commit();
            if (!o->quiet) std::cerr << "\nanalyse: wrote " << folder.target().string() << " in " << seconds_since(start) << " s\n";
            return 0;
          }};
}

}  // namespace tremor::cli
