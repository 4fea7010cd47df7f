// `tremor sweep`: the JSON, CSV, heatmaps (gnuplot) and report.md of a sweep. Keys and files are
// documented in include/tremor/report/sweep_report.hpp. The CSVs and heatmaps are Sections of
// the shared report mechanism (report_document.hpp); the Markdown around them is written here.
#include "tremor/report/sweep_report.hpp"

#include "intervention_common.hpp"

#include "json_writer.hpp"
#include "report_document.hpp"
#include "report_text.hpp"
#include "tremor/report/plot.hpp"

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace tremor {

namespace {

using ordered_json = report_detail::Json;
using report_detail::number_json;
using report_detail::to_json;
using namespace report_detail;

using Cell = SweepCell;

std::string scale_text(const SweepResult& s, std::size_t k, std::size_t sc) {
  return format_number(s.scales[sc], 6) + " × own " + kind_symbol(s.kinds[k]);
}

std::string cell_text(const SweepResult& s, const Cell& c) {
  const std::string& kind = s.kinds[c.kind];
  const std::string amount = sig(s.amounts[c.kind][c.where][c.scale]) + " " + kind_unit(kind);
  if (kind == "hand_mass") return "a " + amount + " hand mass";
  return kind + " at " + s.where[c.kind][c.where] + " (" + scale_text(s, c.kind, c.scale) + " = " + amount + ")";
}

std::string cell_evidence(const SweepResult& s, const Cell& c, const std::string& what) {
  return cell_text(s, c) + " " + what + " the weighted tremor to " + ratio_text(c.weighted_ratio) + " × at " +
         hz(s.frequencies_hz[c.frequency]) + " Hz (objective ratio " + ratio_text(c.objective_ratio) + ")";
}

ordered_json cells_json(const SweepResult& s, const std::vector<Cell>& cells) {
  ordered_json a = ordered_json::array();
  for (const auto& c : cells)
    a.push_back({{"kind", s.kinds[c.kind]},
                 {"where", s.where[c.kind][c.where]},
                 {"scale", s.scales[c.scale]},
                 {"amount", number_json(s.amounts[c.kind][c.where][c.scale])},
                 {"objective_ratio", number_json(c.objective_ratio)},
                 {"weighted_ratio", number_json(c.weighted_ratio)},
                 {"frequency_hz", s.frequencies_hz[c.frequency]}});
  return a;
}

std::string sweep_statement(int id) {
  return id == 5 ? "Adding inertia can decrease or increase tremor: added to the wrong DOF, it increases it."
                 : "Adding viscoelasticity (stiffness, damping) can decrease or increase tremor: added to the wrong DOF, it increases it.";
}

std::vector<PrincipleText> principle_texts(const SweepStudy& st) {
  std::vector<PrincipleText> out;
  for (const auto& p : st.principles) {
    std::vector<std::string> ev;
    for (const auto& e : p.kinds) {
      std::string t = (e.kind == "hand_mass" ? std::string("a hand mass") : "added " + e.kind) + " raises the weighted tremor in " +
                      std::to_string(e.raising) + " of " + std::to_string(e.cells) + " cells";
      if (e.most_raising) t += " (most: " + cell_evidence(st.sweep, *e.most_raising, "raises") + ")";
      t += " and lowers it in " + std::to_string(e.lowering);
      if (e.most_lowering) t += " (most: " + cell_evidence(st.sweep, *e.most_lowering, "lowers") + ")";
      ev.push_back(t);
    }
    out.push_back({p.check.id, sweep_statement(p.check.id), p.check.holds, join(ev, "; ")});
  }
  return out;
}

/// What every part of the report needs: the study, its problem and names derived from them.
struct SweepContext {
  const SweepStudy& st;
  const SweepResult& s;
  const SweepSummary& sum;
  const InterventionProblem& problem;
  std::size_t nk = 0, ns = 0, nf = 0, n = 0;  ///< kinds, scales, frequencies, DOF
  std::vector<std::string> freq_names{};      ///< the frequencies as column names (Hz)
  std::string weighted_name{};                ///< "tremor at FPS, WFE and WRUD": the objective's DOF
  std::vector<std::size_t> joint_kinds{};     ///< kinds added at a DOF (inertia, damping, stiffness)
  std::optional<std::size_t> hand_kind{};     ///< the hand mass, when it was swept
};

SweepContext make_context(const SweepStudy& st, const InterventionProblem& problem) {
  const SweepResult& s = st.sweep;
  SweepContext c{st, s, st.summary, problem};
  c.nk = s.kinds.size();
  c.ns = s.scales.size();
  c.nf = s.frequencies_hz.size();
  c.n = s.dofs.size();
  for (double f : s.frequencies_hz) c.freq_names.push_back(hz(f));
  c.weighted_name = "tremor at " + join_and(st.summary.weighted_dofs);
  for (std::size_t k = 0; k < c.nk; ++k) {
    if (s.kinds[k] == "hand_mass") c.hand_kind = k;
    else c.joint_kinds.push_back(k);
  }
  return c;
}

// ---- the data files and heatmaps, as Sections (no headings: the Markdown prints only their figures)

/// sweep_tremor_ratio.csv and sweep_objective_ratio.csv: every ratio of the sweep, one per row.
Section sweep_data_section(const SweepContext& c) {
  const SweepResult& s = c.s;
  std::vector<std::vector<std::string>> rows, orows;
  for (std::size_t k = 0; k < c.nk; ++k)
    for (std::size_t w = 0; w < s.where[k].size(); ++w)
      for (std::size_t sc = 0; sc < c.ns; ++sc) {
        const std::string amount = format_number(s.amounts[k][w][sc]);
        orows.push_back({s.kinds[k], s.where[k][w], format_number(s.scales[sc]), amount, format_number(s.objective_ratio[k][w][sc])});
        for (std::size_t f = 0; f < c.nf; ++f)
          for (std::size_t d = 0; d < c.n; ++d)
            rows.push_back({s.kinds[k], s.where[k][w], format_number(s.scales[sc]), amount, format_number(s.frequencies_hz[f]), s.dofs[d],
                            format_number(s.tremor_ratio[k][w][sc][f][d])});
      }
  Section out;
  out.add_data("sweep_tremor_ratio.csv", csv_table({"kind", "where", "scale", "amount", "frequency_hz", "dof_measured", "ratio"}, rows),
               "tremor with / without for every kind, place, scale, frequency and measured DOF (amount in the kind's unit)");
  out.add_data("sweep_objective_ratio.csv", csv_table({"kind", "where", "scale", "amount", "objective_ratio"}, orows),
               "the objective with / without for every kind, place and scale");
  return out;
}

/// heat_objective.csv and its heatmap: the objective ratio, DOF where added x (joint kind, scale).
Section objective_overview_section(const SweepContext& c) {
  const SweepResult& s = c.s;
  std::vector<std::string> cols;
  for (std::size_t k : c.joint_kinds)
    for (std::size_t sc = 0; sc < c.ns; ++sc) cols.push_back(s.kinds[k] + " x" + format_number(s.scales[sc], 6));
  std::vector<std::vector<double>> values(c.n);
  std::vector<double> all;
  for (std::size_t w = 0; w < c.n; ++w)
    for (std::size_t k : c.joint_kinds)
      for (std::size_t sc = 0; sc < c.ns; ++sc) {
        values[w].push_back(s.objective_ratio[k][w][sc]);
        all.push_back(s.objective_ratio[k][w][sc]);
      }
  Section out;
  out.add_data("heat_objective.csv", matrix_csv("added_at", s.dofs, cols, values),
               "objective ratio: rows the DOF where the element is added, columns kind and scale");
  RatioHeatmap h;
  h.file = "heat_objective.csv";
  h.rows = c.n;
  h.columns = cols.size();
  h.range = ratio_range(all);
  h.title = "Objective with / without: red = tremor increases, blue = decreases";
  h.x_label = "kind and amount (multiple of the DOF's own diagonal value)";
  h.y_label = "added at";
  Panel p = ratio_panel(h);
  p.settings += "set lmargin 9\nset rmargin 14\nset bmargin 8\n";
  Figure f{.name = "fig_sweep_objective", .width_px = static_cast<int>(260 + 80 * cols.size()),
           .height_px = static_cast<int>(260 + 48 * c.n), .body = panel_script(p), .data_files = {h.file},
           .description = "objective ratio of every kind, place and scale"};
  out.add_figure({f, "objective ratio overview",
                  "The objective (" + c.weighted_name + ", aggregated over frequency) with the element added over without, for "
                  "each DOF where it is added (rows) and each kind and amount (columns). Red cells are where adding it "
                  "increases tremor (principles 5 and 6: the wrong DOF), blue cells where it suppresses tremor; the colour "
                  "scale is logarithmic and symmetric about 1 (white)."});
  return out;
}

/// The heatmap files of one joint kind (one band-mean and one weighted file per scale) and every
/// ratio they hold, for the colour ranges.
struct KindHeatmaps {
  std::vector<std::string> band_files, weighted_files;
  std::vector<double> band_all, weighted_all;
};

KindHeatmaps add_kind_data(const SweepContext& c, std::size_t k, Section& out) {
  const SweepResult& s = c.s;
  const std::string& kind = s.kinds[k];
  KindHeatmaps m;
  for (std::size_t sc = 0; sc < c.ns; ++sc) {
    std::vector<std::vector<double>> bv(c.n), wv(c.n);
    for (std::size_t w = 0; w < c.n; ++w) {
      bv[w] = c.sum.band_ratio[k][w][sc];
      wv[w] = c.sum.weighted_ratio[k][w][sc];
      m.band_all.insert(m.band_all.end(), bv[w].begin(), bv[w].end());
      m.weighted_all.insert(m.weighted_all.end(), wv[w].begin(), wv[w].end());
    }
    const std::string bf = "heat_band_" + kind + "_s" + std::to_string(sc + 1) + ".csv";
    const std::string wf = "heat_weighted_" + kind + "_s" + std::to_string(sc + 1) + ".csv";
    out.add_data(bf, matrix_csv("added_at", s.dofs, s.dofs, bv),
                 "band-mean tremor ratio for " + kind + " at " + scale_text(s, k, sc) + ": rows where added, columns DOF measured");
    out.add_data(wf, matrix_csv("added_at", s.dofs, c.freq_names, wv),
                 "weighted (" + c.weighted_name + ") tremor ratio for " + kind + " at " + scale_text(s, k, sc) +
                     ": rows where added, columns frequency (Hz)");
    m.band_files.push_back(bf);
    m.weighted_files.push_back(wf);
  }
  return m;
}

/// Band-mean ratio of one joint kind: where added x measured, one panel per scale side by side.
ReportFigure kind_band_figure(const SweepContext& c, std::size_t k, const KindHeatmaps& files) {
  const std::string& kind = c.s.kinds[k];
  Multiplot m;
  m.rows = 1;
  m.columns = static_cast<int>(c.ns);
  m.title = "Added " + kind + ": band-mean tremor with / without (" + band_text(c.s.frequencies_hz) + ")";
  m.left = 0.06;
  m.right = 0.92;
  m.bottom = 0.16;
  m.top = 0.86;
  m.x_spacing = 0.045;
  RatioHeatmap h;
  h.rows = c.n;
  h.columns = c.n;
  h.range = ratio_range(files.band_all, 2.0);  // a DOF's own tremor falls far: let it saturate
  for (std::size_t sc = 0; sc < c.ns; ++sc) {
    h.file = files.band_files[sc];
    h.title = scale_text(c.s, k, sc);
    h.x_label = "tremor measured at";
    h.y_label = sc == 0 ? "added at" : "";
    h.colour_box = sc + 1 == c.ns;
    m.panels.push_back(ratio_panel(h));
  }
  Figure f{.name = "fig_sweep_band_" + kind, .width_px = static_cast<int>(120 + 430 * c.ns), .height_px = 560,
           .body = multiplot_script(m), .data_files = files.band_files,
           .description = "band-mean tremor ratio of added " + kind + ", where added x measured, per scale"};
  return {f, "added " + kind + ", band-mean ratio per DOF",
          "Added " + kind + " at each DOF (rows), in the panels' multiples of that DOF's own diagonal " + kind_symbol(kind) +
              ": band-mean tremor at each DOF (columns) with it over without. Red: the " + kind +
              " increases tremor there; blue: it suppresses it; the diagonal is the DOF's own tremor."};
}

/// Weighted ratio of one joint kind: where added x frequency, one panel per scale stacked.
ReportFigure kind_weighted_figure(const SweepContext& c, std::size_t k, const KindHeatmaps& files) {
  const std::string& kind = c.s.kinds[k];
  Multiplot m;
  m.rows = static_cast<int>(c.ns);
  m.columns = 1;
  m.title = "Added " + kind + ": " + c.weighted_name + " with / without, per frequency";
  m.left = 0.07;
  m.right = 0.9;
  m.bottom = 0.06;
  m.top = 0.93;
  m.y_spacing = 0.07;
  RatioHeatmap h;
  h.rows = c.n;
  h.columns = c.nf;
  h.range = ratio_range(files.weighted_all);
  h.labels = c.nf <= 24;
  for (std::size_t sc = 0; sc < c.ns; ++sc) {
    h.file = files.weighted_files[sc];
    h.title = scale_text(c.s, k, sc);
    h.x_label = sc + 1 == c.ns ? "frequency (Hz)" : "";
    h.y_label = "added at";
    m.panels.push_back(ratio_panel(h));
  }
  Figure f{.name = "fig_sweep_weighted_" + kind, .width_px = static_cast<int>(std::max<std::size_t>(900, 200 + 58 * c.nf)),
           .height_px = static_cast<int>(120 + 300 * c.ns), .body = multiplot_script(m), .data_files = files.weighted_files,
           .description = "weighted tremor ratio of added " + kind + ", where added x frequency, per scale"};
  return {f, "added " + kind + ", objective-relevant ratio per frequency",
          "Added " + kind + " at each DOF (rows): " + c.weighted_name +
              " (the objective's DOF) with it over without, at each frequency of the band (columns), one panel "
              "per amount. Red cells are the frequencies where that DOF is the wrong place for " + kind + "."};
}

Section joint_kind_section(const SweepContext& c, std::size_t k) {
  Section out;
  const KindHeatmaps files = add_kind_data(c, k, out);
  out.add_figure(kind_band_figure(c, k, files));
  out.add_figure(kind_weighted_figure(c, k, files));
  return out;
}

/// heat_band_hand_mass.csv and heat_weighted_hand_mass.csv (rows: the mass); returns every ratio
/// they hold, for the colour range.
std::vector<double> add_hand_mass_data(const SweepContext& c, Section& out) {
  const SweepResult& s = c.s;
  const std::size_t k = *c.hand_kind;
  std::vector<std::string> rows;
  std::vector<std::vector<double>> bv, wv;
  std::vector<double> all;
  for (std::size_t sc = 0; sc < c.ns; ++sc) {
    rows.push_back(sig(s.amounts[k][0][sc]) + " kg");
    bv.push_back(c.sum.band_ratio[k][0][sc]);
    wv.push_back(c.sum.weighted_ratio[k][0][sc]);
    all.insert(all.end(), bv.back().begin(), bv.back().end());
    all.insert(all.end(), wv.back().begin(), wv.back().end());
  }
  out.add_data("heat_band_hand_mass.csv", matrix_csv("mass", rows, s.dofs, bv),
               "band-mean tremor ratio for the hand mass: rows the mass, columns DOF measured");
  out.add_data("heat_weighted_hand_mass.csv", matrix_csv("mass", rows, c.freq_names, wv),
               "weighted (" + c.weighted_name + ") tremor ratio for the hand mass: rows the mass, columns frequency (Hz)");
  return all;
}

/// The hand mass: band-mean ratio per DOF (top) and weighted ratio per frequency (bottom).
ReportFigure hand_mass_figure(const SweepContext& c, const std::vector<double>& all) {
  Multiplot m;
  m.rows = 2;
  m.columns = 1;
  m.title = "Hand mass (radius of gyration " + sig(c.problem.sweep.radius_of_gyration_m * 1000) + " mm): tremor with / without";
  m.left = 0.09;
  m.right = 0.9;
  m.bottom = 0.1;
  m.top = 0.88;
  m.y_spacing = 0.16;
  RatioHeatmap h;
  h.range = ratio_range(all, 2.0);
  h.rows = c.ns;
  h.file = "heat_band_hand_mass.csv";
  h.columns = c.n;
  h.title = "band-mean tremor per DOF";
  h.x_label = "tremor measured at";
  h.y_label = "mass";
  m.panels.push_back(ratio_panel(h));
  h.file = "heat_weighted_hand_mass.csv";
  h.columns = c.nf;
  h.labels = c.nf <= 24;
  h.title = c.weighted_name + " per frequency";
  h.x_label = "frequency (Hz)";
  m.panels.push_back(ratio_panel(h));
  Figure f{.name = "fig_sweep_hand_mass", .width_px = static_cast<int>(std::max<std::size_t>(900, 200 + 58 * c.nf)),
           .height_px = static_cast<int>(200 + 2 * (90 + 40 * c.ns)), .body = multiplot_script(m),
           .data_files = {"heat_band_hand_mass.csv", "heat_weighted_hand_mass.csv"},
           .description = "tremor ratio of a hand mass"};
  return {f, "hand mass",
          "A mass held in the hand (rows: its size): band-mean tremor at each DOF (top) and " + c.weighted_name +
              " at each frequency (bottom), with it over without."};
}

Section hand_mass_section(const SweepContext& c) {
  Section out;
  const std::vector<double> all = add_hand_mass_data(c, out);
  out.add_figure(hand_mass_figure(c, all));
  return out;
}

/// Every data file and figure, in the order of the files list and of the figure numbers.
std::vector<Section> sweep_sections(const SweepContext& c) {
  std::vector<Section> sections{sweep_data_section(c)};
  if (!c.joint_kinds.empty()) sections.push_back(objective_overview_section(c));
  for (std::size_t k : c.joint_kinds) sections.push_back(joint_kind_section(c, k));
  if (c.hand_kind) sections.push_back(hand_mass_section(c));
  return sections;
}

// ---- report.md ----------------------------------------------------------------------------------

/// The title, the problem, what was computed and the objective.
std::string intro_markdown(const SweepContext& c) {
  const SweepResult& s = c.s;
  const InterventionProblem& problem = c.problem;
  std::ostringstream md;
  md << "# Where adding inertia, damping or stiffness helps and where it hurts: " << problem.name << "\n\n";
  md << "Model **" << problem.model.name << "** (" << problem.model_path << "), problem " << problem.path << ". Written by `tremor sweep`.\n\n";
  if (!problem.description.empty()) md << problem.description << "\n\n";
  if (c.st.loop.closed)
    md << "**Reflex loop:** closed (Syndergaard et al. 2025, exact delays), spindle scale kP = " << sig(c.st.loop.spindle_scale, 4)
       << ", tendon organs " << (c.st.loop.tendon_organ_scale > 0 ? "on" : "off") << "; the limb's spindle-gain margin is "
       << sig(c.st.loop.margin.margin, 4) << ". Every ratio below is the closed loop's; every addition was checked to keep the loop stable.\n\n";
  md << "**What was computed.** Each addition is made on its own";
  if (!c.joint_kinds.empty()) {
    std::vector<std::string> scales;
    for (double x : s.scales) scales.push_back(format_number(x, 6));
    md << ": inertia, damping and stiffness at one DOF at a time, in amounts of " << join_and(scales)
       << " times that DOF's own diagonal value of I, D or K";
  }
  if (c.hand_kind) {
    std::vector<std::string> masses;
    for (std::size_t sc = 0; sc < c.ns; ++sc) masses.push_back(sig(s.amounts[*c.hand_kind][0][sc]) + " kg");
    md << "; a mass held in the hand of " << join_and(masses) << " (the same multiples of " << sig(problem.sweep.reference_mass_kg)
       << " kg; radius of gyration " << sig(problem.sweep.radius_of_gyration_m * 1000) << " mm)";
  }
  md << ". For each, the tremor at every DOF and frequency of " << band_text(s.frequencies_hz)
     << " is divided by the tremor without it: a **ratio above 1 means the addition increases tremor** (red in the figures), "
        "below 1 that it suppresses it (blue).\n\n";
  md << "**Objective:** " << objective_text(problem.objective, problem.model.muscle_names(), problem.input_scaling) << "; baseline "
     << sig(objective_display(problem.objective, problem.report_statistic) * s.baseline_objective, 4) << " " << unit_of(problem.objective) << ". The *weighted ratio* is " << c.weighted_name
     << " with over without at one frequency, the objective-relevant tremor.\n\n";
  return md.str();
}

std::string principles_markdown(const SweepContext& c) {
  std::ostringstream md;
  md << "## Principles 5 and 6\n\n";
  for (const auto& p : principle_texts(c.st))
    md << "- **Principle " << p.id << "** (" << p.statement << ") — " << (p.holds ? "**holds** in this model" : "**does not hold** here")
       << ": " << p.evidence << ".\n";
  md << "\n";
  return md.str();
}

/// One kind's row of the extremes table: its lowest and highest objective ratio and weighted
/// ratio over every place and scale (the weighted ones with their frequency).
std::vector<std::string> kind_extremes_row(const SweepContext& c, std::size_t k) {
  const SweepResult& s = c.s;
  Cell lo{}, hi{}, wlo{}, whi{};
  bool first = true;
  for (std::size_t w = 0; w < s.where[k].size(); ++w)
    for (std::size_t sc = 0; sc < c.ns; ++sc) {
      const double o = s.objective_ratio[k][w][sc];
      const auto& v = c.sum.weighted_ratio[k][w][sc];
      const auto mx = std::max_element(v.begin(), v.end()), mn = std::min_element(v.begin(), v.end());
      const Cell cell{k, w, sc, 0, o, o};
      if (first || o < lo.objective_ratio) lo = cell;
      if (first || o > hi.objective_ratio) hi = cell;
      if (first || *mx > whi.weighted_ratio) whi = {k, w, sc, static_cast<std::size_t>(mx - v.begin()), o, *mx};
      if (first || *mn < wlo.weighted_ratio) wlo = {k, w, sc, static_cast<std::size_t>(mn - v.begin()), o, *mn};
      first = false;
    }
  auto where = [&](const Cell& cell) {
    return (s.kinds[k] == "hand_mass" ? sig(s.amounts[k][0][cell.scale]) + " kg"
                                      : s.where[k][cell.where] + " ×" + format_number(s.scales[cell.scale], 6));
  };
  return {s.kinds[k], ratio_text(lo.objective_ratio) + " (" + where(lo) + ")", ratio_text(hi.objective_ratio) + " (" + where(hi) + ")",
          ratio_text(wlo.weighted_ratio) + " (" + where(wlo) + ", " + hz(s.frequencies_hz[wlo.frequency]) + " Hz)",
          ratio_text(whi.weighted_ratio) + " (" + where(whi) + ", " + hz(s.frequencies_hz[whi.frequency]) + " Hz)"};
}

std::string extremes_markdown(const SweepContext& c) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < c.nk; ++k) rows.push_back(kind_extremes_row(c, k));
  return "Extremes per kind (the place and multiple in brackets):\n\n" +
         md_table({"kind", "lowest objective ratio", "highest objective ratio", "lowest weighted ratio", "highest weighted ratio"}, rows) +
         "\n";
}

/// The table rows of the first `count` cells.
std::vector<std::vector<std::string>> cell_rows(const SweepResult& s, const std::vector<Cell>& cells, std::size_t count) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < cells.size() && i < count; ++i) {
    const Cell& c = cells[i];
    rows.push_back({s.kinds[c.kind], s.where[c.kind][c.where], format_number(s.scales[c.scale], 6),
                    sig(s.amounts[c.kind][c.where][c.scale]) + " " + kind_unit(s.kinds[c.kind]), ratio_text(c.weighted_ratio),
                    hz(s.frequencies_hz[c.frequency]), ratio_text(c.objective_ratio)});
  }
  return rows;
}

/// The cells that raise the objective-relevant tremor most, and those that lower it most.
std::string cells_markdown(const SweepContext& c) {
  const std::vector<Cell>& up = c.st.increases;
  const std::vector<Cell>& down = c.st.decreases;
  const std::vector<std::string> cell_header{"kind", "added at", "scale", "amount", "weighted ratio", "at (Hz)", "objective ratio"};
  std::ostringstream md;
  md << "### Where an addition increases the objective-relevant tremor (largest first, " << up.size() << " cells in all)\n\n";
  if (up.empty()) md << "Nowhere: every addition lowers or keeps the weighted tremor at every frequency.\n\n";
  else md << md_table(cell_header, cell_rows(c.s, up, 12)) << "\n";
  md << "### Where it suppresses it most (smallest first, " << down.size() << " cells in all)\n\n";
  if (down.empty()) md << "Nowhere.\n\n";
  else md << md_table(cell_header, cell_rows(c.s, down, 8)) << "\n";
  md << "Every cell is listed in sweep.json (`increases`, `decreases`).\n\n";
  return md.str();
}

/// The objective ratio of every addition: rows the DOF where added, columns kind and scale.
std::string objective_table_markdown(const SweepContext& c) {
  const SweepResult& s = c.s;
  std::vector<std::string> header{"added at"};
  for (std::size_t k = 0; k < c.nk; ++k)
    for (std::size_t sc = 0; sc < c.ns; ++sc) header.push_back(s.kinds[k] + " ×" + format_number(s.scales[sc], 6));
  std::vector<std::vector<std::string>> rows;
  for (std::size_t w = 0; w < c.n; ++w) {
    std::vector<std::string> row{s.dofs[w]};
    for (std::size_t k = 0; k < c.nk; ++k)
      for (std::size_t sc = 0; sc < c.ns; ++sc) {
        if (s.kinds[k] == "hand_mass") {
          row.push_back(w == 0 ? ratio_text(s.objective_ratio[k][0][sc]) + " (hand)" : "");
          continue;
        }
        const double v = s.objective_ratio[k][w][sc];
        const std::string t = ratio_text(v);
        row.push_back(v > 1 + sweep_ratio_tolerance ? "**" + t + "**" : t);
      }
    rows.push_back(std::move(row));
  }
  std::ostringstream md;
  md << "## Objective ratio of every addition\n\n";
  md << "Objective with / without (bold: above 1, the addition increases tremor";
  if (c.hand_kind) md << "; the hand mass is not at a DOF and is shown once";
  md << "):\n\n" << md_table(header, rows) << "\n";
  return md.str();
}

std::string heatmaps_reading() {
  return "## How to read the heatmaps\n\n"
         "Every cell is a ratio of tremor amplitudes, with the element over without, on a logarithmic colour scale "
         "symmetric about 1: white is no change, red an increase, blue a decrease; the colour bar gives the range "
         "(values beyond it take the end colour) and each cell's value is printed in it where there is room. In a "
         "band-mean heatmap the row is the DOF where the element is added and the column the DOF where tremor is measured, "
         "so an off-diagonal red cell is tremor pushed into another joint. In a per-frequency heatmap the columns are "
         "frequencies: a red patch at the low end of the band and blue at the high end means the addition moved a "
         "resonance into the band.\n\n";
}

}  // namespace

std::string sweep_json(const SweepStudy& st, const InterventionProblem& problem) {
  const SweepResult& s = st.sweep;
  const SweepSummary& sum = st.summary;
  ordered_json j;
  j["format"] = "tremor-sweep-result/1";
  j["problem"] = problem_json(problem.name, problem.description, problem.path, problem.model.name, problem.model_path);
  j["objective"] = objective_json(problem.objective, problem.model.muscle_names());
  j["kinds"] = s.kinds;
  ordered_json units = ordered_json::array();
  for (const auto& k : s.kinds) units.push_back(kind_unit(k));
  j["units"] = units;
  j["dofs"] = s.dofs;
  j["where"] = s.where;
  j["own_diagonal"] = st.own_diagonal;
  j["scales"] = s.scales;
  j["amounts"] = s.amounts;
  j["frequencies_hz"] = s.frequencies_hz;
  j["baseline_tremor_rad"] = to_json(Eigen::MatrixXd(s.baseline_tremor.transpose()));
  j["baseline_objective"] = number_json(s.baseline_objective);
  auto nested = [](const auto& v) { return ordered_json(v); };  // NaN prints as null
  j["tremor_ratio"] = nested(s.tremor_ratio);
  j["objective_ratio"] = nested(s.objective_ratio);
  j["band_ratio"] = nested(sum.band_ratio);
  j["weighted_dofs"] = sum.weighted_dofs;
  j["weighted_dof_weights"] = to_json(sum.weighted_dof_weights);
  j["weighted_ratio"] = nested(sum.weighted_ratio);
  j["increases"] = cells_json(s, st.increases);
  j["decreases"] = cells_json(s, st.decreases);
  ordered_json ps = ordered_json::array();
  for (const auto& p : principle_texts(st))
    ps.push_back({{"id", p.id}, {"statement", p.statement}, {"holds", p.holds}, {"evidence", p.evidence}});
  j["principles"] = ps;
  return j.dump(1) + "\n";
}

void write_sweep_report(const SweepStudy& st, const InterventionProblem& problem, const ResultsFolder& folder,
                        const InterventionReportOptions& options) {
  std::string gnuplot_text;
  // Fail before writing anything when figures are wanted and gnuplot cannot run.
  if (options.plots) gnuplot_text = gnuplot_version(options.gnuplot);
  folder.write("sweep.json", sweep_json(st, problem));
  const SweepContext c = make_context(st, problem);
  const std::vector<Section> sections = sweep_sections(c);
  write_data(folder, sections);
  const std::vector<std::string> figure_files = render_section_figures(sections, folder, options.gnuplot, options.plots);
  const FigureNumbers numbers(sections);

  std::string md = intro_markdown(c) + principles_markdown(c) + extremes_markdown(c) + cells_markdown(c) + objective_table_markdown(c);
  int number = 0;
  for (const auto& section : sections) md += blocks_markdown(section, numbers, number, options.plots);
  md += heatmaps_reading();
  md += "## Files in this folder\n\n" + files_markdown("sweep.json", "every ratio of the sweep (format tremor-sweep-result/1)", sections,
                                                      figure_files, options.plots, gnuplot_text);
  folder.write("report.md", md);
}

}  // namespace tremor
