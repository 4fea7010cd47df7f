// Private to the report layer: the pieces of report.md for `tremor analyse`. Each analysis that
// was run becomes a Section: Markdown prose and tables, figures (gnuplot, with captions) and the
// CSV files behind them. Every claim in the prose is computed from the StudyResult.
#pragma once

#include "report_document.hpp"
#include "report_text.hpp"

#include "tremor/studies/analysis_study.hpp"
#include "tremor/report/plot.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tremor::report_detail {

/// What every section needs to know about the study.
struct Context {
  const StudyResult& r;
  bool torque = false;          ///< torque input (Davidson & Charles 2017) instead of muscle activity
  std::size_t n = 0, p = 0;     ///< DOF and inputs
  std::string input_word;       ///< "muscle" or "torque input"
  std::string inputs_word;      ///< "muscles" or "torque inputs"
  std::string input_unit;       ///< "a.u." or "N m"
  std::string mag_unit;         ///< "mrad/a.u." or "mrad/(N m)"
  std::string mag_unit_si;      ///< "rad/a.u." or "rad/(N m)"
  std::vector<std::string> dof_colours, input_colours;
  /// "TRIlong→WFE" (input, then DOF).
  std::string pair(std::size_t input, std::size_t dof) const;
  /// Index of a name in r.inputs / r.dofs, or npos.
  std::size_t input_index(const std::string& name) const;
  std::size_t dof_index(const std::string& name) const;
  /// Indices of options.distal_dofs that name DOF of the model.
  std::vector<std::size_t> distal() const;
  /// Indices of options.forearm_muscles that name inputs of the model (none for torque input).
  std::vector<std::size_t> forearm() const;
  /// Names of a list of indices into r.dofs / r.inputs.
  std::vector<std::string> dof_names(const std::vector<std::size_t>& indices) const;
  std::vector<std::string> input_names(const std::vector<std::size_t>& indices) const;
};
Context make_context(const StudyResult& r);

/// Principles 1-4 in words, from the study's verdicts and the numbers in r.principle_evidence.
std::vector<PrincipleText> principle_texts(const StudyResult& r);

/// Columns for a grid of `panels` panels about 1.6 times wider than tall overall.
int grid_columns(std::size_t panels, double aspect = 1.6);

/// The grid of one panel per input (impulse responses, magnitude ratios): rows of 225 px plus
/// 105 px for the title and legend; `height_px` receives the figure's height.
Multiplot input_grid(const Context& c, double left, double x_spacing, int& height_px);

// ---- the sections, each empty when its analysis was not run --------------------------------

std::optional<Section> time_domain_section(const Context& c);
std::optional<Section> impulse_section(const Context& c);
std::optional<Section> magnitude_section(const Context& c);
std::optional<Section> phasor_section(const Context& c);
std::optional<Section> magnitude_table_section(const Context& c);
std::optional<Section> top_contributors_section(const Context& c);
std::optional<Section> coupling_section(const Context& c);
std::optional<Section> sensitivity_section(const Context& c);
std::optional<Section> principles_section(const Context& c);
std::optional<Section> reflex_section(const Context& c);

}  // namespace tremor::report_detail
