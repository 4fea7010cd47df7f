// Report sections on how tremor spreads and how robust the picture is: the coupling analysis,
// the sensitivity to parameters, postures and input pulses, and the principles checked.
#include "analysis_report_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tremor::report_detail {

namespace {

std::string hz(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", f);
  return buf;
}


/// "[lo:hi]" spanning the positive values of the matrices on a log axis, or "" when none.
std::string log_range(const std::vector<const Eigen::MatrixXd*>& ms, double scale) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const auto* m : ms)
    for (Eigen::Index i = 0; i < m->size(); ++i) {
      const double v = scale * m->data()[i];
      if (v > 0) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  if (!(hi > 0) || !std::isfinite(lo)) return "";
  lo = std::pow(10.0, std::floor(std::log10(lo)));
  hi = std::pow(10.0, std::ceil(std::log10(hi)));
  if (hi <= lo) hi = 10 * lo;
  return "[" + format_number(lo, 6) + ":" + format_number(hi, 6) + "]";
}

/// Left and right screen fractions of `count` equal panels side by side.
std::vector<std::pair<double, double>> row_cells(std::size_t count, double left, double right, double gap) {
  std::vector<std::pair<double, double>> out;
  const double w = (right - left - gap * static_cast<double>(count - 1)) / static_cast<double>(count);
  for (std::size_t q = 0; q < count; ++q) {
    const double l = left + static_cast<double>(q) * (w + gap);
    out.emplace_back(l, l + w);
  }
  return out;
}

/// Harmonic ratios below this are round-off: the train is a pure sinusoid (plus a constant).
constexpr double no_harmonics = 1e-9;

std::string ratio_text(double v) { return v < no_harmonics ? "0" : sig(v, 2); }

// ---- coupling --------------------------------------------------------------------------------

/// The mechanisms the two reduced models keep, in words: the inertia-only model keeps inertial
/// coupling, the geometry-only one damping and stiffness coupling (torque input) or the moment
/// arms (muscle input).
struct Mechanisms {
  std::string inertial, other;
};

Mechanisms mechanisms(const Context& c) {
  return {"inertial coupling", c.torque ? "damping and stiffness coupling" : "geometric coupling (moment arms)"};
}

void add_coupling_data(const Context& c, const CouplingAnalysis& cp, Section& s) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i)
    for (std::size_t k = 0; k < c.p; ++k) {
      const auto ii = static_cast<Eigen::Index>(i), kk = static_cast<Eigen::Index>(k);
      const double g = cp.geometry_only(ii, kk), in = cp.inertia_only(ii, kk);
      rows.push_back({c.r.dofs[i], c.r.inputs[k], format_number(cp.default_magnitude(ii, kk), 8), format_number(g, 8),
                      format_number(in, 8), format_number(g > 0 && in > 0 ? in / g : std::nan(""), 6)});
    }
  s.add_data("coupling.csv", csv_table({"dof", "input", "default", "geometry_only", "inertia_only", "inertia_over_geometry"}, rows),
             "one row per pair at the reference frequency: the magnitude ratio (" + c.mag_unit_si + ") of the default model, of '" +
                 cp.geometry_only_label + "' (geometry_only) and of '" + cp.inertia_only_label + "' (inertia_only), and their ratio");
  const std::vector<std::vector<std::string>> summary{
      {"frequency_hz", format_number(cp.frequency_hz)},
      {"inertia_dominant_fraction", format_number(cp.inertia_dominant_fraction)},
      {"median_ratio", format_number(cp.median_ratio)},
      {"inertia_dominant_fraction_band", format_number(cp.inertia_dominant_fraction_band)},
      {"median_ratio_band", format_number(cp.median_ratio_band)},
      {"inertia_dominant_fraction_spread", format_number(cp.inertia_dominant_fraction_spread)},
      {"median_ratio_spread", format_number(cp.median_ratio_spread)},
      {"damping_stiffness_coupling_median_change", format_number(cp.damping_stiffness_coupling_median_change)}};
  s.add_data("coupling_summary.csv", csv_table({"quantity", "value"}, summary),
             "the coupling numbers: fractions of pairs where the inertia-only model carries more tremor than the geometry-only one, "
             "medians of their ratio (at the reference frequency, over the band, and over spread pairs only), and the median "
             "relative change of |G| when D and K are diagonalised");
}

/// Which mechanism spreads tremor, judged on the spread pairs (principle 2).
std::string coupling_text(const Context& c, const CouplingAnalysis& cp, const Mechanisms& w) {
  const std::string own = c.torque ? "the driven DOF" : "the DOF of the muscle's largest moment arm";
  std::string text = "The default model against two reductions at " + hz(cp.frequency_hz) + " Hz: '" + cp.geometry_only_label +
                     "' keeps only " + w.other + ", and '" + cp.inertia_only_label + "' keeps only " + w.inertial +
                     ". Where a reduced model still carries tremor to a DOF, the mechanism it keeps can spread tremor there. In " +
                     percent(cp.inertia_dominant_fraction_spread) + " of the spread pairs (a DOF other than " + own +
                     ") the model with only " + w.inertial + " carries more tremor than the model with only " + w.other +
                     ", with a median ratio of " + sig(cp.median_ratio_spread) + ".";
  const bool inertia_wins = cp.inertia_dominant_fraction_spread > 0.5 && cp.median_ratio_spread > 1.0;
  const bool other_wins = cp.inertia_dominant_fraction_spread < 0.5 && cp.median_ratio_spread < 1.0;
  text += inertia_wins ? " Inertial coupling is therefore the main route by which tremor spreads in this model, " + w.other + " the secondary one."
          : other_wins ? " Here " + w.other + " spreads more tremor than inertial coupling."
                       : " Neither mechanism dominates clearly.";
  const double dk = cp.damping_stiffness_coupling_median_change;
  if (!c.torque && std::isfinite(dk))
    text += " Diagonalising D and K changes |G| by a median of " + percent(dk) + ": damping and stiffness coupling matter " +
            (dk < 0.1 ? "little" : dk < 0.5 ? "moderately" : "a great deal") +
            ". The excitation-contraction stage is one filter per muscle and cannot move tremor between DOF.";
  return text;
}

std::string coupling_table(const CouplingAnalysis& cp, const Mechanisms& w) {
  return md_table({"quantity", "value"},
                  {{"pairs where " + w.inertial + " alone carries more tremor, at " + hz(cp.frequency_hz) + " Hz", percent(cp.inertia_dominant_fraction)},
                   {"median ratio " + w.inertial + " / " + w.other + ", at " + hz(cp.frequency_hz) + " Hz", sig(cp.median_ratio)},
                   {"the same over every band frequency: fraction", percent(cp.inertia_dominant_fraction_band)},
                   {"the same over every band frequency: median ratio", sig(cp.median_ratio_band)},
                   {"spread pairs only: fraction", percent(cp.inertia_dominant_fraction_spread)},
                   {"spread pairs only: median ratio", sig(cp.median_ratio_spread)},
                   {"median change of |G| with D and K diagonal", percent(cp.damping_stiffness_coupling_median_change)}});
}

/// A coupling.csv column in mrad, NaN where it is not positive (the axes are logarithmic).
std::string positive_mrad(const std::string& column) {
  return "(column(\"" + column + "\") > 0 ? column(\"" + column + "\")*1000 : NaN)";
}

/// A log-log panel of the coupling figure with the dashed y = x line; `range` on both axes.
Panel coupling_panel(const std::string& title, const std::string& x_label, const std::string& y_label, const std::string& range) {
  Panel p;
  p.title = title;
  p.x.label = x_label;
  p.y.label = y_label;
  p.x.log = p.y.log = true;
  p.x.range = p.y.range = range;
  p.x.format = p.y.format = "%g";
  p.settings = "set size ratio -1\nset tics font \",9\"\nset title font \",10\"\n";
  p.plots.push_back("x with lines dt 2 lw 1.2 lc rgb \"#777777\" title \"y = x\"");
  p.key = "top left font \",9\" samplen 1 spacing 0.9 box opaque";
  return p;
}

ReportFigure coupling_figure(const Context& c, const CouplingAnalysis& cp, const Mechanisms& w, const std::string& range) {
  Panel a = coupling_panel("(a) " + w.inertial + " alone against " + w.other + " alone", cp.geometry_only_label + " (" + c.mag_unit + ")",
                           cp.inertia_only_label + " (" + c.mag_unit + ")", range);
  for (std::size_t i = 0; i < c.n; ++i)
    a.plots.push_back(gp_quote("coupling.csv") + " using (stringcolumn(\"dof\") eq " + gp_quote(c.r.dofs[i]) + " ? " + positive_mrad("geometry_only") +
                      " : NaN):" + positive_mrad("inertia_only") + " with points pt 7 ps 0.8 lc rgb " + gp_quote(c.dof_colours[i]) +
                      " title " + gp_quote(c.r.dofs[i]));
  Panel b = coupling_panel("(b) reduced models against the default", "default model (" + c.mag_unit + ")", "reduced model (" + c.mag_unit + ")",
                           range);
  b.plots.push_back(gp_quote("coupling.csv") + " using " + positive_mrad("default") + ":" + positive_mrad("geometry_only") +
                    " with points pt 6 ps 0.9 lw 1.2 lc rgb \"#0072B2\" title " + gp_quote(cp.geometry_only_label));
  b.plots.push_back(gp_quote("coupling.csv") + " using " + positive_mrad("default") + ":" + positive_mrad("inertia_only") +
                    " with points pt 9 ps 0.9 lc rgb \"#D55E00\" title " + gp_quote(cp.inertia_only_label));
  Multiplot m;
  m.rows = 1;
  m.columns = 2;
  m.left = 0.08;
  m.right = 0.98;
  m.bottom = 0.12;
  m.top = 0.92;
  m.x_spacing = 0.09;
  m.panels = {a, b};
  ReportFigure f;
  f.figure = {.name = "fig_coupling", .width_px = 1150, .height_px = 560, .body = multiplot_script(m),
              .data_files = {"coupling.csv"}, .description = "coupling analysis"};
  f.title = "coupling analysis";
  f.caption = "Coupling analysis at " + hz(cp.frequency_hz) + " Hz, every pair one point (log-log, " + c.mag_unit + "). (a) " +
              cp.inertia_only_label + " against " + cp.geometry_only_label + ", coloured by DOF: points above the dashed y = x line "
              "are pairs where " + w.inertial + " alone carries more tremor — " + percent(cp.inertia_dominant_fraction) +
              " of all pairs here. (b) Both reduced models against the default: a reduction that keeps a pair on the line keeps the "
              "mechanism that carries it; points far below the line lost the mechanism that spread tremor there.";
  return f;
}

// ---- sensitivity to model variants -----------------------------------------------------------

/// One kind of model change and its variants (the default model is not among them).
struct VariantGroup {
  std::string name;
  const std::vector<VariantSummary>* variants;
};

std::vector<VariantGroup> variant_groups(const Sensitivity& sn) {
  return {{"time constants", &sn.time_constants}, {"impedance scaled", &sn.impedance}, {"postures", &sn.postures}};
}

/// The rows of one variant: one per DOF in sensitivity_variants.csv, one in the Markdown table.
void add_variant_rows(const Context& c, const VariantSummary& base, const std::string& group, const VariantSummary& v,
                      std::vector<std::vector<std::string>>& csv_rows, std::vector<std::vector<std::string>>& md_rows) {
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const auto rank = std::find(v.dof_ranking.begin(), v.dof_ranking.end(), c.r.dofs[i]) - v.dof_ranking.begin() + 1;
    const double rel = base.summed_magnitude(ii) > 0 ? v.summed_magnitude(ii) / base.summed_magnitude(ii) : std::nan("");
    csv_rows.push_back({group, csv_label(v.label), c.r.dofs[i], std::to_string(i), format_number(v.summed_magnitude(ii), 8),
                        format_number(rel, 6), format_number(v.distal_dof_share, 6), std::to_string(rank)});
  }
  std::vector<std::string> md{group, v.label};
  for (std::size_t i = 0; i < c.n; ++i) md.push_back(sig(1000 * v.summed_magnitude(static_cast<Eigen::Index>(i))));
  md.push_back(percent(v.distal_dof_share));
  md.push_back(join(v.dof_ranking, " > "));
  md_rows.push_back(md);
}

/// Adds sensitivity_variants.csv (the default first) and returns the Markdown table's rows.
std::vector<std::vector<std::string>> add_variants_data(const Context& c, const VariantSummary& base,
                                                        const std::vector<VariantGroup>& groups, Section& s) {
  std::vector<std::vector<std::string>> rows, md_rows;
  add_variant_rows(c, base, "default", base, rows, md_rows);
  for (const auto& g : groups)
    for (const auto& v : *g.variants) add_variant_rows(c, base, g.name, v, rows, md_rows);
  s.add_data("sensitivity_variants.csv",
             csv_table({"group", "label", "dof", "dof_index", "summed_magnitude", "relative_to_default", "distal_share", "rank"}, rows),
             "one row per model variant and DOF: the summed magnitude over inputs at the reference frequency (" + c.mag_unit_si +
                 ", uniform input in phase), relative to the default model, the variant's distal-DOF share and the DOF's rank (1: largest)");
  return md_rows;
}

/// One sentence on a group of variants: the largest relative change of a summed magnitude, the
/// variants that rerank the DOF or move the largest tremor, and the range of the distal share.
std::string variant_group_sentence(const Context& c, const VariantSummary& base, const VariantGroup& g) {
  double worst = 0;
  std::string worst_label, worst_dof;
  std::vector<std::string> reranked, new_top;
  double share_lo = 1, share_hi = 0;
  for (const auto& v : *g.variants) {
    for (std::size_t i = 0; i < c.n; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      if (base.summed_magnitude(ii) <= 0) continue;
      const double change = std::fabs(v.summed_magnitude(ii) / base.summed_magnitude(ii) - 1.0);
      if (change > worst) {
        worst = change;
        worst_label = v.label;
        worst_dof = c.r.dofs[i];
      }
    }
    if (v.dof_ranking != base.dof_ranking) reranked.push_back(v.label);
    if (!v.dof_ranking.empty() && !base.dof_ranking.empty() && v.dof_ranking.front() != base.dof_ranking.front())
      new_top.push_back(v.label + " (" + v.dof_ranking.front() + ")");
    share_lo = std::min(share_lo, v.distal_dof_share);
    share_hi = std::max(share_hi, v.distal_dof_share);
  }
  return " **" + std::string(1, static_cast<char>(std::toupper(g.name[0]))) + g.name.substr(1) + "** (" +
         count_of(g.variants->size(), "variant", "variants") + "): summed magnitudes change by up to " + percent(worst) + " of the default's" +
         (worst_label.empty() ? "" : " (" + worst_dof + ", " + worst_label + ")") + "; the DOF ranking " +
         (reranked.empty() ? "is the default's in every variant"
                           : "differs from the default's in " + count_of(reranked.size(), "variant", "variants")) +
         (new_top.empty() ? std::string(", and the largest tremor stays in ") + (base.dof_ranking.empty() ? "–" : base.dof_ranking.front())
                          : ", and the largest tremor moves for " + join(new_top)) +
         (c.distal().empty()                       ? std::string()
          : percent(share_lo) == percent(share_hi) ? "; distal share " + percent(share_lo) + " throughout"
                                                   : "; distal share " + percent(share_lo) + "–" + percent(share_hi)) +
         ".";
}

std::string variants_text(const Context& c, const VariantSummary& base, const std::vector<VariantGroup>& groups) {
  std::string text = "Each variant of the model is summarised by the summed magnitude per DOF at " + hz(c.r.options.reference_frequency_hz) +
                     " Hz (uniform input, " + c.mag_unit + ") and the ranking of the DOF it implies.";
  for (const auto& g : groups)
    if (!g.variants->empty()) text += variant_group_sentence(c, base, g);
  if (groups[0].variants->empty() && !c.torque) text += " (No time-constant variants were asked for.)";
  return text;
}

std::string variants_table(const Context& c, const std::vector<std::vector<std::string>>& md_rows) {
  std::vector<std::string> header{"group", "variant"};
  for (const auto& d : c.r.dofs) header.push_back(d);
  header.push_back("distal share");
  header.push_back("DOF ranking");
  return "Summed magnitude per DOF at " + hz(c.r.options.reference_frequency_hz) + " Hz (" + c.mag_unit + ") for every variant:\n\n" +
         md_table(header, md_rows);
}

/// The gnuplot clause drawing one variant's summed magnitude per DOF (mrad) from sensitivity_variants.csv.
std::string variant_clause(const std::string& group, const std::string& label, const std::string& colour, const std::string& style) {
  return gp_quote("sensitivity_variants.csv") + " using (column(\"dof_index\")):(stringcolumn(\"group\") eq " + gp_quote(group) +
         " && stringcolumn(\"label\") eq " + gp_quote(csv_label(label)) +
         " && column(\"summed_magnitude\") > 0 ? column(\"summed_magnitude\")*1000 : NaN) with linespoints " + style + " lc rgb " +
         gp_quote(colour) + " title " + gp_quote(label);
}

/// Where a panel of a row of panels sits, and where its key goes below it (screen fractions).
struct PanelPlace {
  std::pair<double, double> cell;  ///< left and right
  double bottom = 0, top = 0, key_top = 0;
};

/// The variants of one group against the default model, DOF on the x axis.
Panel variant_panel(const Context& c, const VariantSummary& base, const VariantGroup& g, const PanelPlace& at) {
  Panel p;
  p.title = g.name;
  p.x.range = "[-0.3:" + format_number(static_cast<double>(c.n) - 0.7, 6) + "]";
  p.y.log = true;
  p.y.format = "%g";
  p.y.label = "summed magnitude (" + c.mag_unit + ")";
  p.settings = screen_margins(at.cell.first, at.cell.second, at.bottom, at.top) + gp_tics("x", c.r.dofs, "font \",9\"") +
               "set ytics font \",9\"\nset mytics 10\n";
  p.plots.push_back(variant_clause("default", base.label, "#000000", "lw 2.5 dt 2 pt 5 ps 0.7"));
  for (std::size_t j = 0; j < g.variants->size(); ++j)
    p.plots.push_back(variant_clause(g.name, (*g.variants)[j].label, palette_colour(Palette::twenty, j), "lw 1.5 pt 7 ps 0.6"));
  p.key = "at screen " + format_number(at.cell.first, 4) + ", screen " + format_number(at.key_top, 4) +
          " left top vertical maxcols 1 Left reverse font \",9\" samplen 2.5 spacing 0.95";
  return p;
}

/// One panel per group that has variants, each with the default; keys below the panels.
std::optional<ReportFigure> variants_figure(const Context& c, const VariantSummary& base, const std::vector<VariantGroup>& groups) {
  std::vector<const VariantGroup*> drawn;
  std::size_t entries = 1;
  for (const auto& g : groups)
    if (!g.variants->empty()) {
      drawn.push_back(&g);
      entries = std::max(entries, g.variants->size() + 1);
    }
  if (drawn.empty()) return std::nullopt;
  const int width = std::max(640, 430 * static_cast<int>(drawn.size()));
  const int key_px = 15 * static_cast<int>(entries) + 15;
  const int height = 430 + key_px;
  const auto cells = row_cells(drawn.size(), 75.0 / width, 1.0 - 20.0 / width, 85.0 / width);
  Multiplot m;
  m.rows = 0;
  for (std::size_t q = 0; q < drawn.size(); ++q)
    m.panels.push_back(variant_panel(c, base, *drawn[q], {cells[q], (key_px + 40.0) / height, 1.0 - 35.0 / height, (key_px + 2.0) / height}));
  ReportFigure f;
  f.figure = {.name = "fig_sensitivity_variants", .width_px = width, .height_px = height, .body = multiplot_script(m),
              .data_files = {"sensitivity_variants.csv"},
              .description = "sensitivity of the summed magnitude per DOF to model variants"};
  f.title = "sensitivity to model variants";
  f.caption = "Summed magnitude per DOF at " + hz(c.r.options.reference_frequency_hz) + " Hz (" + c.mag_unit + ", log scale) for each model variant, "
              "one panel per kind of change; black dashed: the default model. Read whether the lines keep the default's shape "
              "(the same DOF ranking and distal dominance) and how far they shift: parallel shifts change how much tremor there is, "
              "crossings change where it goes.";
  return f;
}

// ---- sensitivity to the input pulse ------------------------------------------------------------

/// The pulse trains: the triangle widths, then the shapes (pulse_index in sensitivity_pulses.csv).
std::vector<const PulseInputSummary*> pulse_trains(const Sensitivity& sn) {
  std::vector<const PulseInputSummary*> pulses;
  for (const auto& p : sn.pulse_widths) pulses.push_back(&p);
  for (const auto& p : sn.pulse_shapes) pulses.push_back(&p);
  return pulses;
}

/// A train's Markdown row: the summed fundamental per DOF (mrad), the input's harmonic ratio and
/// the range of the output's over DOF.
std::vector<std::string> pulse_md_row(const Context& c, const std::string& group, const PulseInputSummary& p) {
  std::vector<std::string> md{group, p.label};
  for (std::size_t i = 0; i < c.n; ++i) md.push_back(sig(1000 * p.fundamental_summed(static_cast<Eigen::Index>(i))));
  md.push_back(p.input_harmonic_ratio.size() ? ratio_text(p.input_harmonic_ratio(0)) : "–");
  md.push_back(!p.harmonic_ratio.size() ? "–"
               : p.harmonic_ratio.maxCoeff() < no_harmonics
                   ? "0"
                   : ratio_text(p.harmonic_ratio.minCoeff()) + "–" + ratio_text(p.harmonic_ratio.maxCoeff()));
  return md;
}

/// Adds sensitivity_pulses.csv and returns the Markdown table's rows.
std::vector<std::vector<std::string>> add_pulses_data(const Context& c, const Sensitivity& sn,
                                                      const std::vector<const PulseInputSummary*>& pulses, Section& s) {
  std::vector<std::vector<std::string>> prow, pmd;
  for (std::size_t j = 0; j < pulses.size(); ++j) {
    const PulseInputSummary& p = *pulses[j];
    const std::string group = j < sn.pulse_widths.size() ? "width" : "shape";
    for (std::size_t i = 0; i < c.n && static_cast<Eigen::Index>(i) < p.fundamental_summed.size(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      prow.push_back({group, csv_label(p.label), std::to_string(j), to_string(p.train.shape), format_number(p.train.frequency_hz),
                      format_number(p.train.width_s), c.r.dofs[i], std::to_string(i), format_number(p.fundamental_summed(ii), 8),
                      format_number(p.harmonic_ratio(ii), 6), format_number(p.input_harmonic_ratio(ii), 6)});
    }
    pmd.push_back(pulse_md_row(c, group, p));
  }
  s.add_data("sensitivity_pulses.csv",
             csv_table({"group", "label", "pulse_index", "shape", "frequency_hz", "width_s", "dof", "dof_index", "fundamental_summed",
                        "output_harmonic_ratio", "input_harmonic_ratio"},
                       prow),
             "one row per pulse train and DOF: the summed magnitude of the fundamental at the output (" + c.mag_unit_si +
                 " of the train's fundamental amplitude, uniform input in phase), and the rms of harmonics 2 to " +
                 std::to_string(c.r.options.harmonics) + " over the fundamental at the output and at the input");
  return pmd;
}

/// How the summed fundamental and the DOF ranking follow the triangle's width (two widths or more).
std::string pulse_width_sentence(const Sensitivity& sn) {
  const auto& first = sn.pulse_widths.front();
  const auto& last = sn.pulse_widths.back();
  const double a = first.fundamental_summed.sum(), b = last.fundamental_summed.sum();
  bool monotonic_up = true, monotonic_down = true;
  for (std::size_t j = 1; j < sn.pulse_widths.size(); ++j) {
    const double prev = sn.pulse_widths[j - 1].fundamental_summed.sum(), cur = sn.pulse_widths[j].fundamental_summed.sum();
    monotonic_up = monotonic_up && cur > prev;
    monotonic_down = monotonic_down && cur < prev;
  }
  bool same_rank = true;
  std::size_t peak = 0;
  for (std::size_t j = 0; j < sn.pulse_widths.size(); ++j) {
    same_rank = same_rank && sn.pulse_widths[j].dof_ranking == first.dof_ranking;
    if (sn.pulse_widths[j].fundamental_summed.sum() > sn.pulse_widths[peak].fundamental_summed.sum()) peak = j;
  }
  return " Widening the triangle from " + plain(1000 * first.train.width_s) + " to " + plain(1000 * last.train.width_s) +
         " ms changes the summed fundamental by a factor of " + sig(a > 0 ? b / a : std::nan("")) +
         (monotonic_up     ? std::string(" (growing with width)")
          : monotonic_down ? std::string(" (shrinking with width)")
                           : " (largest at " + plain(1000 * sn.pulse_widths[peak].train.width_s) + " ms)") +
         (same_rank ? ", and the DOF ranking stays the same: the width sets how much tremor there is, not where it goes."
                    : "; the DOF ranking changes with width.");
}

/// Whether the limb reduces the harmonics of the trains that have them (a pure sinusoid has none).
std::string pulse_harmonics_sentence(const std::vector<const PulseInputSummary*>& pulses) {
  double in_min = std::numeric_limits<double>::infinity(), out_max = 0;
  bool all_below = true;
  std::vector<std::string> pure;
  for (const auto* p : pulses) {
    if (!p->input_harmonic_ratio.size() || !p->harmonic_ratio.size()) continue;
    if (p->input_harmonic_ratio(0) < no_harmonics) {
      pure.push_back(p->label);
      continue;
    }
    in_min = std::min(in_min, p->input_harmonic_ratio(0));
    out_max = std::max(out_max, p->harmonic_ratio.maxCoeff());
    all_below = all_below && p->harmonic_ratio.maxCoeff() < p->input_harmonic_ratio(0);
  }
  std::string text;
  if (std::isfinite(in_min))
    text += all_below ? " For every train with harmonics the output's harmonic ratio (at most " + sig(out_max, 2) +
                            ") is below the input's (at least " + sig(in_min, 2) +
                            "): the limb removes the harmonics, so the steady tremor is nearly sinusoidal and the frequency response at "
                            "the fundamental describes it."
                      : " For some trains the output keeps harmonics comparable to the input's (output ratio up to " + sig(out_max, 2) +
                            "), so the fundamental alone does not describe the steady tremor there.";
  if (!pure.empty())
    text += " The " + join_and(pure) + (pure.size() == 1 ? " train is" : " trains are") + " a pure sinusoid plus a constant (no harmonics).";
  return text;
}

std::string pulses_text(const Context& c, const Sensitivity& sn, const std::vector<const PulseInputSummary*>& pulses) {
  std::string text = "Pulse trains at " + hz(c.r.options.pulse_frequency_hz) + " Hz: the fundamental of each train, passed through the model, "
                     "gives the summed tremor per DOF (" + c.mag_unit + "); the harmonic ratio is the rms of harmonics 2 to " +
                     std::to_string(c.r.options.harmonics) + " over the fundamental.";
  if (sn.pulse_widths.size() >= 2) text += pulse_width_sentence(sn);
  return text + pulse_harmonics_sentence(pulses);
}

std::string pulses_table(const Context& c, const std::vector<std::vector<std::string>>& pmd) {
  std::vector<std::string> ph{"group", "pulse"};
  for (const auto& d : c.r.dofs) ph.push_back(d);
  ph.push_back("input harmonic ratio");
  ph.push_back("output harmonic ratio");
  return "Summed fundamental per DOF (" + c.mag_unit + " times the train's fundamental amplitude) and harmonic ratios (output: range over DOF):\n\n" +
         md_table(ph, pmd);
}

/// The summed fundamental per DOF against the triangle's width.
Panel pulse_width_panel(const Context& c, const Sensitivity& sn) {
  const std::size_t widths = sn.pulse_widths.size();
  Panel p;
  p.title = "(a) triangle width";
  p.x.label = "pulse width (ms)";
  p.y.label = "summed fundamental (" + c.mag_unit + ")";
  p.y.log = true;
  p.y.format = "%g";
  p.settings = "set tics font \",9\"\nset mytics 10\nset offsets graph 0.04, graph 0.04, 0, 0\n";
  // Rows are pulse by pulse, DOF by DOF: DOF i of the widths is every n-th row from row i.
  for (std::size_t i = 0; i < c.n; ++i)
    p.plots.push_back(gp_quote("sensitivity_pulses.csv") + " every " + std::to_string(c.n) + "::" + std::to_string(i) + "::" +
                      std::to_string(i + (widths - 1) * c.n) + " using (column(\"width_s\")*1000):(column(\"fundamental_summed\") > 0 ? "
                      "column(\"fundamental_summed\")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb " + gp_quote(c.dof_colours[i]) +
                      " title " + gp_quote(c.r.dofs[i]));
  return p;
}

/// The summed fundamental per DOF, one line per pulse shape.
Panel pulse_shape_panel(const Context& c, const Sensitivity& sn, const std::string& letter) {
  const std::size_t widths = sn.pulse_widths.size();
  Panel p;
  p.title = letter + " pulse shape";
  p.x.range = "[-0.3:" + format_number(static_cast<double>(c.n) - 0.7, 6) + "]";
  p.y.label = "summed fundamental (" + c.mag_unit + ")";
  p.y.log = true;
  p.y.format = "%g";
  p.settings = gp_tics("x", c.r.dofs, "font \",9\"") + "set ytics font \",9\"\nset mytics 10\n";
  for (std::size_t j = 0; j < sn.pulse_shapes.size(); ++j)
    p.plots.push_back(gp_quote("sensitivity_pulses.csv") + " using (stringcolumn(\"group\") eq \"shape\" && column(\"pulse_index\") == " +
                      std::to_string(widths + j) + " ? column(\"dof_index\") : NaN):(column(\"fundamental_summed\") > 0 ? "
                      "column(\"fundamental_summed\")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb " +
                      gp_quote(palette_colour(Palette::twenty, j)) + " title " + gp_quote(sn.pulse_shapes[j].label));
  return p;
}

/// The harmonic ratio of every train's input and of its output per DOF (trains without
/// harmonics fall off the log axis).
Panel pulse_harmonics_panel(const Context& c, const std::vector<const PulseInputSummary*>& pulses, const std::string& letter) {
  Panel p;
  p.title = letter + " harmonics: input and output";
  std::vector<std::string> labels;
  for (const auto* q : pulses) labels.push_back(q->label);
  p.x.range = "[-0.6:" + format_number(static_cast<double>(pulses.size()) - 0.4, 6) + "]";
  p.y.label = "rms of harmonics 2-" + std::to_string(c.r.options.harmonics) + " / fundamental";
  p.y.log = true;
  p.y.format = "%g";
  p.settings = gp_tics("x", labels, "rotate by 40 right font \",8\"") + "set ytics font \",9\"\nset mytics 10\n";
  const std::string floor = format_number(no_harmonics, 3);
  p.plots.push_back(gp_quote("sensitivity_pulses.csv") + " using (column(\"dof_index\") == 0 && column(\"input_harmonic_ratio\") > " + floor +
                    " ? column(\"pulse_index\") : NaN):(column(\"input_harmonic_ratio\")) with points pt 5 ps 1.2 lc rgb \"#000000\" title \"input\"");
  for (std::size_t i = 0; i < c.n; ++i)
    p.plots.push_back(gp_quote("sensitivity_pulses.csv") + " using (column(\"dof_index\") == " + std::to_string(i) +
                      " && column(\"output_harmonic_ratio\") > " + floor + " ? column(\"pulse_index\") : NaN):(column(\"output_harmonic_ratio\")) "
                      "with points pt 7 ps 0.7 lc rgb " + gp_quote(c.dof_colours[i]) + " title " + gp_quote(c.r.dofs[i]));
  return p;
}

/// "(a)", "(b)", ... for the panel that comes after `before` others.
std::string panel_letter(std::size_t before) { return "(" + std::string(1, static_cast<char>('a' + before)) + ")"; }

/// The width panel (two widths or more), the shape panel (any shapes) and the harmonics panel, side
/// by side with their keys below them (the last panel's tic labels need room too).
ReportFigure pulses_figure(const Context& c, const Sensitivity& sn, const std::vector<const PulseInputSummary*>& pulses) {
  std::vector<Panel> pp;
  if (sn.pulse_widths.size() >= 2) pp.push_back(pulse_width_panel(c, sn));
  if (!sn.pulse_shapes.empty()) pp.push_back(pulse_shape_panel(c, sn, panel_letter(pp.size())));
  pp.push_back(pulse_harmonics_panel(c, pulses, panel_letter(pp.size())));
  const int width = std::max(640, 430 * static_cast<int>(pp.size()));
  std::size_t entries = std::max<std::size_t>(c.n + 1, sn.pulse_shapes.size());
  const int key_px = 15 * static_cast<int>(std::min<std::size_t>(entries, 8)) + 15;
  const int height = 430 + key_px + 90;
  const auto cells = row_cells(pp.size(), 70.0 / width, 1.0 - 20.0 / width, 85.0 / width);
  const double bottom = (key_px + 110.0) / height, top = 1.0 - 35.0 / height;
  Multiplot m;
  m.rows = 0;
  for (std::size_t q = 0; q < pp.size(); ++q) {
    pp[q].settings = screen_margins(cells[q].first, cells[q].second, bottom, top) + pp[q].settings;
    pp[q].key = "at screen " + format_number(cells[q].first, 4) + ", screen " + format_number((key_px + 2.0) / height, 4) +
                " left top vertical maxrows 8 Left reverse font \",9\" samplen 2 spacing 0.95";
  }
  m.panels = pp;
  ReportFigure f;
  f.figure = {.name = "fig_sensitivity_pulses", .width_px = width, .height_px = height, .body = multiplot_script(m),
              .data_files = {"sensitivity_pulses.csv"},
              .description = "sensitivity to the input pulse width and shape"};
  f.title = "sensitivity to input pulse width and shape";
  std::vector<std::string> shown;
  if (sn.pulse_widths.size() >= 2) shown.push_back("each triangle width");
  if (!sn.pulse_shapes.empty()) shown.push_back("each pulse shape");
  f.caption = "Input pulse trains at " + hz(c.r.options.pulse_frequency_hz) + " Hz: " +
              (shown.empty() ? std::string() : "the summed tremor at the fundamental per DOF for " + join_and(shown) + ", and ") +
              "the harmonic content of the input (black squares) and of each DOF's output (DOF colours) for every train (trains "
              "without harmonics are left out of the log axis). Read DOF curves that stay parallel as the pulse changing how much "
              "tremor there is but not where it goes, and the gap between black and coloured points as the harmonics the limb removes.";
  return f;
}

}  // namespace

std::optional<Section> coupling_section(const Context& c) {
  if (!c.r.coupling) return std::nullopt;
  const CouplingAnalysis& cp = *c.r.coupling;
  const auto sized = [&](const Eigen::MatrixXd& m) {
    return static_cast<std::size_t>(m.rows()) == c.n && static_cast<std::size_t>(m.cols()) == c.p;
  };
  if (!sized(cp.default_magnitude) || !sized(cp.geometry_only) || !sized(cp.inertia_only)) return std::nullopt;
  const Mechanisms w = mechanisms(c);
  Section s;
  s.title = "Coupling analysis";
  add_coupling_data(c, cp, s);
  s.text(coupling_text(c, cp, w));
  s.text(coupling_table(cp, w));
  const std::string range = log_range({&cp.default_magnitude, &cp.geometry_only, &cp.inertia_only}, 1000);
  if (!range.empty()) s.add_figure(coupling_figure(c, cp, w, range));
  return s;
}

std::optional<Section> sensitivity_section(const Context& c) {
  if (!c.r.sensitivity) return std::nullopt;
  const Sensitivity& sn = *c.r.sensitivity;
  if (sn.baseline.empty()) return std::nullopt;
  const VariantSummary& base = sn.baseline.front();
  if (static_cast<std::size_t>(base.summed_magnitude.size()) != c.n) return std::nullopt;

  Section s;
  s.title = "Sensitivity";
  const std::vector<VariantGroup> groups = variant_groups(sn);
  const auto md_rows = add_variants_data(c, base, groups, s);
  s.text(variants_text(c, base, groups));
  s.text(variants_table(c, md_rows));
  if (auto f = variants_figure(c, base, groups)) s.add_figure(std::move(*f));

  const std::vector<const PulseInputSummary*> pulses = pulse_trains(sn);
  if (!pulses.empty()) {
    const auto pmd = add_pulses_data(c, sn, pulses, s);
    s.text(pulses_text(c, sn, pulses));
    s.text(pulses_table(c, pmd));
    s.add_figure(pulses_figure(c, sn, pulses));
  }
  return s;
}

std::optional<Section> principles_section(const Context& c) {
  if (c.r.principles.empty()) return std::nullopt;
  Section s;
  s.title = "Principles of tremor propagation";
  std::vector<std::vector<std::string>> rows, md;
  std::size_t held = 0;
  for (const auto& p : principle_texts(c.r)) {
    rows.push_back({std::to_string(p.id), p.statement, p.holds ? "yes" : "no", p.evidence});
    md.push_back({std::to_string(p.id), p.statement, p.holds ? "**yes**" : "**no**", p.evidence});
    held += p.holds;
  }
  s.add_data("principles.csv", csv_table({"id", "statement", "holds", "evidence"}, rows),
             "each principle checked: id, statement, whether it holds in this model (yes/no) and the numbers that decide it");
  s.text("The principles of Corie & Charles (2019) and Davidson & Charles (2017) that this study can test, checked on this model with "
         "the thresholds named in the evidence: " + std::to_string(held) + " of " + std::to_string(c.r.principles.size()) +
         " hold. Principles 5 and 6 (added inertia or viscoelasticity can decrease or increase tremor) concern interventions and are "
         "not checked here.");
  s.text(md_table({"#", "principle", "holds", "evidence"}, md));
  return s;
}

}  // namespace tremor::report_detail
