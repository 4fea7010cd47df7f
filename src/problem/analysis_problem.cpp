#include "tremor/problem/analysis_problem.hpp"

#include <stdexcept>

namespace tremor {

std::vector<Analysis> all_analyses() {
  return {Analysis::time_domain, Analysis::impulse,  Analysis::magnitude,   Analysis::phasors,   Analysis::magnitude_table,
          Analysis::top_contributors, Analysis::coupling, Analysis::sensitivity, Analysis::principles};
}

std::vector<Analysis> known_analyses() {
  std::vector<Analysis> out = all_analyses();
  out.push_back(Analysis::reflex);
  return out;
}

std::string to_string(Analysis a) {
  switch (a) {
    case Analysis::time_domain: return "time_domain";
    case Analysis::impulse: return "impulse";
    case Analysis::magnitude: return "magnitude";
    case Analysis::phasors: return "phasors";
    case Analysis::magnitude_table: return "magnitude_table";
    case Analysis::top_contributors: return "top_contributors";
    case Analysis::coupling: return "coupling";
    case Analysis::sensitivity: return "sensitivity";
    case Analysis::principles: return "principles";
    case Analysis::reflex: return "reflex";
  }
  return "?";
}

Analysis parse_analysis(const std::string& name) {
  for (Analysis a : known_analyses())
    if (to_string(a) == name) return a;
  std::string list;
  for (Analysis a : known_analyses()) list += (list.empty() ? "" : ", ") + to_string(a);
  throw std::invalid_argument("unknown analysis '" + name + "' (expected one of " + list + ")");
}

std::vector<std::string> files_read(const AnalysisProblem& p) {
  if (!p.input_files.empty()) return p.input_files;
  return {p.path, p.model_path};
}

}  // namespace tremor
