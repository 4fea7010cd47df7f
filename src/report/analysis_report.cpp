#include "tremor/report/analysis_report.hpp"

namespace tremor {

void write_analysis_report(const StudyResult& result, const ResultsFolder& folder, const AnalysisReportOptions&) {
  folder.write("analysis.json", analysis_json(result));
}

}  // namespace tremor
