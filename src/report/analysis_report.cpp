// report.md of `tremor analyse`: the title, what the problem asked, how to read the report, a table
// of contents, one section per analysis that was run (sections in analysis_sections_*.cpp), and
// the list of files; beside it analysis.json, the CSV behind every figure, the gnuplot scripts
// and (unless disabled) the figures as SVG and PNG.
#include "tremor/report/analysis_report.hpp"

#include "analysis_report_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace tremor {

namespace report_detail {

// ---- context ---------------------------------------------------------------------------------

std::string Context::pair(std::size_t input, std::size_t dof) const { return r.inputs[input] + "→" + r.dofs[dof]; }

std::size_t Context::input_index(const std::string& name) const {
  const auto it = std::find(r.inputs.begin(), r.inputs.end(), name);
  return it == r.inputs.end() ? std::string::npos : static_cast<std::size_t>(it - r.inputs.begin());
}

std::size_t Context::dof_index(const std::string& name) const {
  const auto it = std::find(r.dofs.begin(), r.dofs.end(), name);
  return it == r.dofs.end() ? std::string::npos : static_cast<std::size_t>(it - r.dofs.begin());
}

std::vector<std::size_t> Context::distal() const {
  std::vector<std::size_t> out;
  for (const auto& d : r.options.distal_dofs)
    if (const std::size_t i = dof_index(d); i != std::string::npos) out.push_back(i);
  return out;
}

std::vector<std::size_t> Context::forearm() const {
  std::vector<std::size_t> out;
  if (torque) return out;
  for (const auto& m : r.options.forearm_muscles)
    if (const std::size_t k = input_index(m); k != std::string::npos) out.push_back(k);
  return out;
}

std::vector<std::string> Context::dof_names(const std::vector<std::size_t>& indices) const {
  std::vector<std::string> out;
  for (auto i : indices) out.push_back(r.dofs[i]);
  return out;
}

std::vector<std::string> Context::input_names(const std::vector<std::size_t>& indices) const {
  std::vector<std::string> out;
  for (auto k : indices) out.push_back(r.inputs[k]);
  return out;
}

Context make_context(const StudyResult& r) {
  Context c{r, false, 0, 0, {}, {}, {}, {}, {}, {}, {}};
  c.torque = r.options.input == Submodel::impedance;
  c.n = r.dofs.size();
  c.p = r.inputs.size();
  c.input_word = c.torque ? "torque input" : "muscle";
  c.inputs_word = c.torque ? "torque inputs" : "muscles";
  c.input_unit = c.torque ? "N m" : "a.u.";
  c.mag_unit = c.torque ? "mrad/(N m)" : "mrad/a.u.";
  c.mag_unit_si = c.torque ? "rad/(N m)" : "rad/a.u.";
  c.dof_colours = palette_colours(Palette::okabe_ito, c.n);
  // Torque inputs are DOF: they keep the DOF colours.
  c.input_colours = c.torque ? c.dof_colours : palette_colours(Palette::twenty, c.p);
  return c;
}

int grid_columns(std::size_t panels, double aspect) {
  if (panels <= 1) return 1;
  const int c = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(panels) * aspect)));
  return std::clamp(c, 1, static_cast<int>(panels));
}

Multiplot input_grid(const Context& c, double left, double x_spacing, int& height_px) {
  const int cols = grid_columns(c.p);
  const int rows = static_cast<int>((c.p + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  Multiplot m;
  m.rows = rows;
  m.columns = cols;
  height_px = 225 * rows + 105;
  m.left = left;
  m.right = 0.985;
  m.bottom = 50.0 / height_px;
  m.top = 1.0 - 58.0 / height_px;
  m.x_spacing = x_spacing;
  m.y_spacing = 55.0 / height_px;
  return m;
}

}  // namespace report_detail

namespace {

using namespace report_detail;

/// GitHub's heading anchor: lower case, punctuation dropped, spaces to hyphens.
std::string slug(const std::string& heading) {
  std::string s;
  for (unsigned char ch : heading) {
    if (std::isalnum(ch)) s += static_cast<char>(std::tolower(ch));
    else if (ch == ' ' || ch == '-') s += '-';
    else if (ch == '_') s += '_';
    else if (ch >= 0x80) s += static_cast<char>(ch);  // keep UTF-8 letters
  }
  return s;
}

std::string hz(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", f);
  return buf;
}


std::string input_description(const Context& c) {
  const StudyOptions& o = c.r.options;
  (void)o;
  if (c.torque)
    return "joint torque at each DOF (Davidson & Charles 2017): magnitudes are tremor displacement per 1 N m of sinusoidal "
           "torque, and uniform input means 1 N m at every DOF";
  return "tremorogenic activity in each muscle (Corie & Charles 2019): magnitudes are tremor displacement per 1 a.u. of "
         "sinusoidal activity, and uniform input means 1 a.u. in every muscle, the same fraction of each muscle's peak force";
}

std::string asked_section(const Context& c) {
  const StudyOptions& o = c.r.options;
  std::ostringstream s;
  s << "## What the problem asked\n\n";
  if (!o.description.empty()) s << o.description << "\n\n";
  s << "- **Problem:** " << o.name << "\n";
  s << "- **Model:** " << c.r.model_name << " (" << count_of(c.n, "DOF", "DOF") << ": " << join(c.r.dofs) << "; "
    << count_of(c.p, c.input_word, c.inputs_word) << (c.torque ? "" : ": " + join(c.r.inputs)) << ")\n";
  s << "- **Input:** " << input_description(c) << "\n";
  if (c.r.loop.closed)
    s << "- **Reflex loop:** closed, spindle scale kP = " << fixed(c.r.loop.spindle_scale, 4)
      << (c.r.loop.margin_fraction ? " (" + fixed(100 * *c.r.loop.margin_fraction, 0) + "% of the margin " + fixed(c.r.loop.margin.margin, 4) + ")" : std::string())
      << ", tendon organs " << (c.r.loop.tendon_organ_scale > 0 ? "on" : "off") << "; every response below is the closed loop's (exact delays; "
      << "time-domain records with the delays rounded to the time step)\n";
  s << "- **Band:** " << hz(o.band_low_hz) << "–" << hz(o.band_high_hz) << " Hz in steps of " << hz(o.band_step_hz)
    << " Hz; **reference frequency** " << hz(o.reference_frequency_hz) << " Hz (phasors, magnitude table, coupling and sensitivity)\n";
  const auto distal = c.dof_names(c.distal()), forearm = c.input_names(c.forearm());
  std::vector<std::string> groups;
  if (!distal.empty()) groups.push_back("**Distal DOF:** " + join(distal));
  if (!forearm.empty()) groups.push_back(std::string(distal.empty() ? "**Forearm muscles:** " : "**forearm muscles:** ") + join(forearm));
  if (!groups.empty()) s << "- " << join(groups, "; ") << "\n";
  std::vector<std::string> run, skipped;
  std::vector<Analysis> listed = all_analyses();
  if (std::find(o.analyses.begin(), o.analyses.end(), Analysis::reflex) != o.analyses.end()) listed.push_back(Analysis::reflex);
  for (Analysis a : listed) {
    const bool wanted = std::find(o.analyses.begin(), o.analyses.end(), a) != o.analyses.end();
    (wanted ? run : skipped).push_back(to_string(a));
  }
  auto wanted = [&](Analysis a) { return std::find(o.analyses.begin(), o.analyses.end(), a) != o.analyses.end(); };
  if (wanted(Analysis::time_domain)) {
    const PulseTrain& t = o.time_domain_train;
    const bool width = t.shape == PulseShape::triangle || t.shape == PulseShape::rectangle;
    s << "- **Time domain:** " << (c.torque ? "torque at " : "activity in ") << o.time_domain_input << ", " << to_string(t.shape)
      << (width ? " pulses " + plain(1000 * t.width_s) + " ms wide" : std::string(" pulses")) << " at " << plain(t.frequency_hz) << " Hz for "
      << plain(o.time_domain_duration_s) << " s (step " << plain(1000 * o.time_step_s) << " ms)\n";
  }
  if (wanted(Analysis::sensitivity)) {
    std::vector<std::string> parts;
    if (!c.torque && !o.time_constants_s.empty()) parts.push_back(count_of(o.time_constants_s.size(), "pair", "pairs") + " of time constants");
    if (!o.impedance_scales.empty()) {
      std::vector<std::string> scales;
      for (double x : o.impedance_scales) scales.push_back(plain(x));
      parts.push_back("I, D and K scaled by " + join_and(scales));
    }
    if (!o.postures.empty()) parts.push_back(count_of(o.postures.size(), "posture", "postures"));
    if (!o.pulse_widths_s.empty() || !o.pulse_shapes.empty())
      parts.push_back(count_of(o.pulse_widths_s.size(), "pulse width", "pulse widths") + " and " +
                      count_of(o.pulse_shapes.size(), "pulse shape", "pulse shapes") + " at " + plain(o.pulse_frequency_hz) + " Hz (" +
                      std::to_string(o.harmonics) + " harmonics)");
    if (!parts.empty()) s << "- **Sensitivity:** " << join(parts, "; ") << "\n";
  }
  s << "- **Analyses run:** " << join(run) << (skipped.empty() ? "" : "; not run: " + join(skipped)) << "\n\n";
  return s.str();
}

std::string how_to_read(const Context& c, bool plots) {
  std::ostringstream s;
  s << "## How to read this report\n\n";
  s << "Each numbered section is one analysis of the study. The model is linear, so every result is a property of the "
       "transfer matrix G(jw) from the "
    << c.inputs_word << " to the " << c.n << " joint displacements: its magnitude |G_ik| (the *magnitude ratio*) is the "
    << "amplitude of tremor in DOF i per unit amplitude of input k, reported in " << c.mag_unit << " (milliradians of "
    << "displacement per " << (c.torque ? "newton metre of torque" : "arbitrary unit of activity") << "). Where magnitudes "
    << "are summed over inputs, the inputs are taken as uniform and in phase: the paper's bound, since the relative phases "
    << "of tremorogenic inputs are unknown. Every figure draws each DOF in the same colour; each caption says what to read "
    << "from its figure. The CSV files beside this report hold each figure's data in SI units (rad, N, N m, s, Hz); the "
    << "script `fig_<name>.gp` redraws `fig_<name>.svg` and `.png` from them (`gnuplot fig_<name>.gp` in this folder), and "
    << "analysis.json holds all the numbers in one machine-readable file.";
  if (!plots)
    s << "\n\n**Figures were skipped** (plots disabled, e.g. `--no-plots`): the captions, tables, CSV files and gnuplot "
         "scripts are all here, and `gnuplot fig_<name>.gp` draws any figure from them.";
  s << "\n\n";
  return s.str();
}

std::string at_a_glance(const Context& c) {
  const StudyResult& r = c.r;
  std::vector<std::string> lines;
  if (r.magnitude) {
    const auto& m = *r.magnitude;
    lines.push_back(percent(m.decreasing_in_band_fraction) + " of the " + std::to_string(c.n * c.p) +
                    " magnitude-ratio curves fall monotonically across the band" +
                    (std::isfinite(m.resonance_below_band_fraction)
                         ? "; " + percent(m.resonance_below_band_fraction) + " of the resonances lie below it"
                         : std::string()));
  }
  if (r.table) {
    const auto& t = *r.table;
    const auto distal = c.distal();
    if (!distal.empty() && std::isfinite(t.distal_dof_share))
      lines.push_back("at " + hz(t.frequency_hz) + " Hz the distal DOF (" + join(c.dof_names(distal)) + ") carry " +
                      percent(t.distal_dof_share) + " of the summed magnitude" +
                      (std::isfinite(t.forearm_muscle_share) && !c.forearm().empty()
                           ? ", and the forearm muscles contribute " + percent(t.forearm_muscle_share) + " of it"
                           : std::string()));
  }
  if (r.coupling)
    lines.push_back("coupling: in " + percent(r.coupling->inertia_dominant_fraction_spread) +
                    " of the spread pairs the '" + r.coupling->inertia_only_label + "' model carries more tremor than the '" +
                    r.coupling->geometry_only_label + "' model");
  if (!r.principles.empty()) {
    std::vector<std::string> held, failed;
    for (const auto& p : r.principles) (p.holds ? held : failed).push_back(std::to_string(p.id));
    std::string line = "principles checked: ";
    if (!held.empty()) line += (held.size() == 1 ? "principle " : "principles ") + join_and(held) + " hold";
    if (!failed.empty()) line += std::string(held.empty() ? "" : "; ") + (failed.size() == 1 ? "principle " : "principles ") +
                                 join_and(failed) + (failed.size() == 1 ? " does" : " do") + " not hold";
    lines.push_back(line + " in this model");
  }
  if (lines.empty()) return "";
  std::string s = "**At a glance:**\n\n";
  for (auto l : lines) {
    l[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(l[0])));
    s += "- " + l + ".\n";
  }
  return s + "\n";
}


}  // namespace

void write_analysis_report(const StudyResult& result, const ResultsFolder& folder, const AnalysisReportOptions& options) {
  std::string gnuplot_text;
  // Fail before writing anything when figures are wanted and gnuplot cannot run.
  if (options.plots) gnuplot_text = gnuplot_version(options.gnuplot);

  folder.write("analysis.json", analysis_json(result));
  const Context c = make_context(result);

  std::vector<Section> sections;
  for (auto builder : {time_domain_section, impulse_section, magnitude_section, phasor_section, magnitude_table_section,
                       top_contributors_section, coupling_section, sensitivity_section, principles_section, reflex_section})
    if (auto s = builder(c)) sections.push_back(std::move(*s));
  write_data(folder, sections);
  const FigureNumbers numbers(sections);
  const std::vector<std::string> figure_files = render_section_figures(sections, folder, options.gnuplot, options.plots);

  std::ostringstream md;
  const StudyOptions& o = result.options;
  md << "# Tremor propagation study: " << o.name << "\n\n";
  md << "Model **" << result.model_name << "**, " << (c.torque ? "torque" : "muscle-activity") << " input, band " << hz(o.band_low_hz)
     << "–" << hz(o.band_high_hz) << " Hz, reference frequency " << hz(o.reference_frequency_hz) << " Hz. Written by `tremor analyse`"
     << (c.torque ? " (the torque-input study of Davidson & Charles 2017)" : " (the study of Corie & Charles 2019)") << ".\n\n";
  md << asked_section(c);
  md << how_to_read(c, options.plots);
  md << "## Contents\n\n";
  std::vector<std::string> headings;
  for (std::size_t i = 0; i < sections.size(); ++i) headings.push_back(std::to_string(i + 1) + ". " + sections[i].title);
  for (const auto& h : headings) md << "- [" << h << "](#" << slug(h) << ")\n";
  md << "- [Files in this folder](#files-in-this-folder)\n\n";
  md << at_a_glance(c);

  int number = 0;
  for (std::size_t i = 0; i < sections.size(); ++i)
    md << "<a id=\"" << slug(headings[i]) << "\"></a>\n\n## " << headings[i] << "\n\n" << blocks_markdown(sections[i], numbers, number, options.plots);

  md << "<a id=\"files-in-this-folder\"></a>\n\n## Files in this folder\n\n";
  md << files_markdown("analysis.json", "every number of the study (format tremor-analysis-result/1)", sections, figure_files, options.plots,
                       gnuplot_text);
  folder.write("report.md", md.str());
}

}  // namespace tremor
