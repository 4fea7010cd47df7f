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

}  // namespace

std::optional<Section> coupling_section(const Context& c) {
  if (!c.r.coupling) return std::nullopt;
  const CouplingAnalysis& cp = *c.r.coupling;
  const auto sized = [&](const Eigen::MatrixXd& m) {
    return static_cast<std::size_t>(m.rows()) == c.n && static_cast<std::size_t>(m.cols()) == c.p;
  };
  if (!sized(cp.default_magnitude) || !sized(cp.geometry_only) || !sized(cp.inertia_only)) return std::nullopt;
  const std::string a_word = "inertial coupling";
  const std::string b_word = c.torque ? "damping and stiffness coupling" : "geometric coupling (moment arms)";

  Section s;
  s.title = "Coupling analysis";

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

  const std::string own = c.torque ? "the driven DOF" : "the DOF of the muscle's largest moment arm";
  std::string text = "The default model against two reductions at " + hz(cp.frequency_hz) + " Hz: '" + cp.geometry_only_label +
                     "' keeps only " + b_word + ", and '" + cp.inertia_only_label + "' keeps only " + a_word +
                     ". Where a reduced model still carries tremor to a DOF, the mechanism it keeps can spread tremor there. In " +
                     percent(cp.inertia_dominant_fraction_spread) + " of the spread pairs (a DOF other than " + own +
                     ") the model with only " + a_word + " carries more tremor than the model with only " + b_word +
                     ", with a median ratio of " + sig(cp.median_ratio_spread) + ".";
  const bool inertia_wins = cp.inertia_dominant_fraction_spread > 0.5 && cp.median_ratio_spread > 1.0;
  const bool other_wins = cp.inertia_dominant_fraction_spread < 0.5 && cp.median_ratio_spread < 1.0;
  text += inertia_wins ? " Inertial coupling is therefore the main route by which tremor spreads in this model, " + b_word + " the secondary one."
          : other_wins ? " Here " + b_word + " spreads more tremor than inertial coupling."
                       : " Neither mechanism dominates clearly.";
  const double dk = cp.damping_stiffness_coupling_median_change;
  if (!c.torque && std::isfinite(dk))
    text += " Diagonalising D and K changes |G| by a median of " + percent(dk) + ": damping and stiffness coupling matter " +
            (dk < 0.1 ? "little" : dk < 0.5 ? "moderately" : "a great deal") +
            ". The excitation-contraction stage is one filter per muscle and cannot move tremor between DOF.";
  s.text(text);
  s.text(md_table({"quantity", "value"},
                  {{"pairs where " + a_word + " alone carries more tremor, at " + hz(cp.frequency_hz) + " Hz", percent(cp.inertia_dominant_fraction)},
                   {"median ratio " + a_word + " / " + b_word + ", at " + hz(cp.frequency_hz) + " Hz", sig(cp.median_ratio)},
                   {"the same over every band frequency: fraction", percent(cp.inertia_dominant_fraction_band)},
                   {"the same over every band frequency: median ratio", sig(cp.median_ratio_band)},
                   {"spread pairs only: fraction", percent(cp.inertia_dominant_fraction_spread)},
                   {"spread pairs only: median ratio", sig(cp.median_ratio_spread)},
                   {"median change of |G| with D and K diagonal", percent(dk)}}));

  const std::string range = log_range({&cp.default_magnitude, &cp.geometry_only, &cp.inertia_only}, 1000);
  if (!range.empty()) {
    Multiplot m;
    m.rows = 1;
    m.columns = 2;
    m.left = 0.08;
    m.right = 0.98;
    m.bottom = 0.12;
    m.top = 0.92;
    m.x_spacing = 0.09;
    auto positive = [](const std::string& col) { return "(column(\"" + col + "\") > 0 ? column(\"" + col + "\")*1000 : NaN)"; };
    Panel a;
    a.title = "(a) " + a_word + " alone against " + b_word + " alone";
    a.x.label = cp.geometry_only_label + " (" + c.mag_unit + ")";
    a.y.label = cp.inertia_only_label + " (" + c.mag_unit + ")";
    a.x.log = a.y.log = true;
    a.x.range = a.y.range = range;
    a.x.format = a.y.format = "%g";
    a.settings = "set size ratio -1\nset tics font \",9\"\nset title font \",10\"\n";
    a.plots.push_back("x with lines dt 2 lw 1.2 lc rgb \"#777777\" title \"y = x\"");
    for (std::size_t i = 0; i < c.n; ++i)
      a.plots.push_back(gp_quote("coupling.csv") + " using (stringcolumn(\"dof\") eq " + gp_quote(c.r.dofs[i]) + " ? " + positive("geometry_only") +
                        " : NaN):" + positive("inertia_only") + " with points pt 7 ps 0.8 lc rgb " + gp_quote(c.dof_colours[i]) +
                        " title " + gp_quote(c.r.dofs[i]));
    a.key = "top left font \",9\" samplen 1 spacing 0.9 box opaque";
    Panel b;
    b.title = "(b) reduced models against the default";
    b.x.label = "default model (" + c.mag_unit + ")";
    b.y.label = "reduced model (" + c.mag_unit + ")";
    b.x.log = b.y.log = true;
    b.x.range = b.y.range = range;
    b.x.format = b.y.format = "%g";
    b.settings = a.settings;
    b.plots.push_back("x with lines dt 2 lw 1.2 lc rgb \"#777777\" title \"y = x\"");
    b.plots.push_back(gp_quote("coupling.csv") + " using " + positive("default") + ":" + positive("geometry_only") +
                      " with points pt 6 ps 0.9 lw 1.2 lc rgb \"#0072B2\" title " + gp_quote(cp.geometry_only_label));
    b.plots.push_back(gp_quote("coupling.csv") + " using " + positive("default") + ":" + positive("inertia_only") +
                      " with points pt 9 ps 0.9 lc rgb \"#D55E00\" title " + gp_quote(cp.inertia_only_label));
    b.key = "top left font \",9\" samplen 1 spacing 0.9 box opaque";
    m.panels = {a, b};
    ReportFigure f;
    f.figure = {.name = "fig_coupling", .width_px = 1150, .height_px = 560, .body = multiplot_script(m),
                .data_files = {"coupling.csv"}, .description = "coupling analysis"};
    f.title = "coupling analysis";
    f.caption = "Coupling analysis at " + hz(cp.frequency_hz) + " Hz, every pair one point (log-log, " + c.mag_unit + "). (a) " +
                cp.inertia_only_label + " against " + cp.geometry_only_label + ", coloured by DOF: points above the dashed y = x line "
                "are pairs where " + a_word + " alone carries more tremor — " + percent(cp.inertia_dominant_fraction) +
                " of all pairs here. (b) Both reduced models against the default: a reduction that keeps a pair on the line keeps the "
                "mechanism that carries it; points far below the line lost the mechanism that spread tremor there.";
    s.add_figure(std::move(f));
  }
  return s;
}

std::optional<Section> sensitivity_section(const Context& c) {
  if (!c.r.sensitivity) return std::nullopt;
  const Sensitivity& sn = *c.r.sensitivity;
  const StudyOptions& o = c.r.options;

  Section s;
  s.title = "Sensitivity";
  if (sn.baseline.empty()) return std::nullopt;
  const VariantSummary& base = sn.baseline.front();
  if (static_cast<std::size_t>(base.summed_magnitude.size()) != c.n) return std::nullopt;

  struct Group {
    std::string name;
    const std::vector<VariantSummary>* variants;
  };
  std::vector<Group> groups{{"time constants", &sn.time_constants}, {"impedance scaled", &sn.impedance}, {"postures", &sn.postures}};

  // Data and table of every variant, the default first.
  std::vector<std::vector<std::string>> rows, md_rows;
  auto add_variant = [&](const std::string& group, const VariantSummary& v) {
    for (std::size_t i = 0; i < c.n; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      const auto rank = std::find(v.dof_ranking.begin(), v.dof_ranking.end(), c.r.dofs[i]) - v.dof_ranking.begin() + 1;
      const double rel = base.summed_magnitude(ii) > 0 ? v.summed_magnitude(ii) / base.summed_magnitude(ii) : std::nan("");
      rows.push_back({group, csv_label(v.label), c.r.dofs[i], std::to_string(i), format_number(v.summed_magnitude(ii), 8), format_number(rel, 6),
                      format_number(v.distal_dof_share, 6), std::to_string(rank)});
    }
    std::vector<std::string> md{group, v.label};
    for (std::size_t i = 0; i < c.n; ++i) md.push_back(sig(1000 * v.summed_magnitude(static_cast<Eigen::Index>(i))));
    md.push_back(percent(v.distal_dof_share));
    md.push_back(join(v.dof_ranking, " > "));
    md_rows.push_back(md);
  };
  add_variant("default", base);
  for (const auto& g : groups)
    for (const auto& v : *g.variants) add_variant(g.name, v);
  s.add_data("sensitivity_variants.csv",
             csv_table({"group", "label", "dof", "dof_index", "summed_magnitude", "relative_to_default", "distal_share", "rank"}, rows),
             "one row per model variant and DOF: the summed magnitude over inputs at the reference frequency (" + c.mag_unit_si +
                 ", uniform input in phase), relative to the default model, the variant's distal-DOF share and the DOF's rank (1: largest)");

  std::string text = "Each variant of the model is summarised by the summed magnitude per DOF at " + hz(o.reference_frequency_hz) +
                     " Hz (uniform input, " + c.mag_unit + ") and the ranking of the DOF it implies.";
  for (const auto& g : groups) {
    if (g.variants->empty()) continue;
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
    text += " **" + std::string(1, static_cast<char>(std::toupper(g.name[0]))) + g.name.substr(1) + "** (" +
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
  if (groups[0].variants->empty() && !c.torque) text += " (No time-constant variants were asked for.)";
  s.text(text);
  std::vector<std::string> header{"group", "variant"};
  for (const auto& d : c.r.dofs) header.push_back(d);
  header.push_back("distal share");
  header.push_back("DOF ranking");
  s.text("Summed magnitude per DOF at " + hz(o.reference_frequency_hz) + " Hz (" + c.mag_unit + ") for every variant:\n\n" +
         md_table(header, md_rows));

  // Figure: one panel per group of variants, each with the default; keys below the panels.
  std::vector<const Group*> drawn;
  std::size_t entries = 1;
  for (const auto& g : groups)
    if (!g.variants->empty()) {
      drawn.push_back(&g);
      entries = std::max(entries, g.variants->size() + 1);
    }
  if (!drawn.empty()) {
    const int width = std::max(640, 430 * static_cast<int>(drawn.size()));
    const int key_px = 15 * static_cast<int>(entries) + 15;
    const int height = 430 + key_px;
    const auto cells = row_cells(drawn.size(), 75.0 / width, 1.0 - 20.0 / width, 85.0 / width);
    const double bottom = (key_px + 40.0) / height, top = 1.0 - 35.0 / height;
    Multiplot m;
    m.rows = 0;
    for (std::size_t q = 0; q < drawn.size(); ++q) {
      const Group& g = *drawn[q];
      Panel p;
      p.title = g.name;
      p.x.range = "[-0.3:" + format_number(static_cast<double>(c.n) - 0.7, 6) + "]";
      p.y.log = true;
      p.y.format = "%g";
      p.y.label = "summed magnitude (" + c.mag_unit + ")";
      p.settings = screen_margins(cells[q].first, cells[q].second, bottom, top) + gp_tics("x", c.r.dofs, "font \",9\"") +
                   "set ytics font \",9\"\nset mytics 10\n";
      auto clause = [&](const std::string& group, const std::string& label, const std::string& colour, const std::string& extra) {
        return gp_quote("sensitivity_variants.csv") + " using (column(\"dof_index\")):(stringcolumn(\"group\") eq " + gp_quote(group) +
               " && stringcolumn(\"label\") eq " + gp_quote(csv_label(label)) +
               " && column(\"summed_magnitude\") > 0 ? column(\"summed_magnitude\")*1000 : NaN) with linespoints " + extra + " lc rgb " +
               gp_quote(colour) + " title " + gp_quote(label);
      };
      p.plots.push_back(clause("default", base.label, "#000000", "lw 2.5 dt 2 pt 5 ps 0.7"));
      for (std::size_t j = 0; j < g.variants->size(); ++j)
        p.plots.push_back(clause(g.name, (*g.variants)[j].label, palette_colour(Palette::twenty, j), "lw 1.5 pt 7 ps 0.6"));
      p.key = "at screen " + format_number(cells[q].first, 4) + ", screen " + format_number((key_px + 2.0) / height, 4) +
              " left top vertical maxcols 1 Left reverse font \",9\" samplen 2.5 spacing 0.95";
      m.panels.push_back(p);
    }
    ReportFigure f;
    f.figure = {.name = "fig_sensitivity_variants", .width_px = width, .height_px = height, .body = multiplot_script(m),
                .data_files = {"sensitivity_variants.csv"},
                .description = "sensitivity of the summed magnitude per DOF to model variants"};
    f.title = "sensitivity to model variants";
    f.caption = "Summed magnitude per DOF at " + hz(o.reference_frequency_hz) + " Hz (" + c.mag_unit + ", log scale) for each model variant, "
                "one panel per kind of change; black dashed: the default model. Read whether the lines keep the default's shape "
                "(the same DOF ranking and distal dominance) and how far they shift: parallel shifts change how much tremor there is, "
                "crossings change where it goes.";
    s.add_figure(std::move(f));
  }

  // Pulse width and shape.
  std::vector<const PulseInputSummary*> pulses;
  for (const auto& p : sn.pulse_widths) pulses.push_back(&p);
  for (const auto& p : sn.pulse_shapes) pulses.push_back(&p);
  if (!pulses.empty()) {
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
      std::vector<std::string> md{group, p.label};
      for (std::size_t i = 0; i < c.n; ++i) md.push_back(sig(1000 * p.fundamental_summed(static_cast<Eigen::Index>(i))));
      md.push_back(p.input_harmonic_ratio.size() ? ratio_text(p.input_harmonic_ratio(0)) : "–");
      md.push_back(!p.harmonic_ratio.size() ? "–"
                   : p.harmonic_ratio.maxCoeff() < no_harmonics
                       ? "0"
                       : ratio_text(p.harmonic_ratio.minCoeff()) + "–" + ratio_text(p.harmonic_ratio.maxCoeff()));
      pmd.push_back(md);
    }
    s.add_data("sensitivity_pulses.csv",
               csv_table({"group", "label", "pulse_index", "shape", "frequency_hz", "width_s", "dof", "dof_index", "fundamental_summed",
                          "output_harmonic_ratio", "input_harmonic_ratio"},
                         prow),
               "one row per pulse train and DOF: the summed magnitude of the fundamental at the output (" + c.mag_unit_si +
                   " of the train's fundamental amplitude, uniform input in phase), and the rms of harmonics 2 to " +
                   std::to_string(o.harmonics) + " over the fundamental at the output and at the input");

    std::string ptext = "Pulse trains at " + hz(o.pulse_frequency_hz) + " Hz: the fundamental of each train, passed through the model, "
                        "gives the summed tremor per DOF (" + c.mag_unit + "); the harmonic ratio is the rms of harmonics 2 to " +
                        std::to_string(o.harmonics) + " over the fundamental.";
    if (sn.pulse_widths.size() >= 2) {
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
      ptext += " Widening the triangle from " + plain(1000 * first.train.width_s) + " to " + plain(1000 * last.train.width_s) +
               " ms changes the summed fundamental by a factor of " + sig(a > 0 ? b / a : std::nan("")) +
               (monotonic_up     ? std::string(" (growing with width)")
                : monotonic_down ? std::string(" (shrinking with width)")
                                 : " (largest at " + plain(1000 * sn.pulse_widths[peak].train.width_s) + " ms)") +
               (same_rank ? ", and the DOF ranking stays the same: the width sets how much tremor there is, not where it goes."
                          : "; the DOF ranking changes with width.");
    }
    // Trains with harmonics: does the limb reduce them? (A pure sinusoid has none to reduce.)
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
    if (std::isfinite(in_min))
      ptext += all_below ? " For every train with harmonics the output's harmonic ratio (at most " + sig(out_max, 2) +
                               ") is below the input's (at least " + sig(in_min, 2) +
                               "): the limb removes the harmonics, so the steady tremor is nearly sinusoidal and the frequency response at "
                               "the fundamental describes it."
                         : " For some trains the output keeps harmonics comparable to the input's (output ratio up to " + sig(out_max, 2) +
                               "), so the fundamental alone does not describe the steady tremor there.";
    if (!pure.empty())
      ptext += " The " + join_and(pure) + (pure.size() == 1 ? " train is" : " trains are") + " a pure sinusoid plus a constant (no harmonics).";
    s.text(ptext);
    std::vector<std::string> ph{"group", "pulse"};
    for (const auto& d : c.r.dofs) ph.push_back(d);
    ph.push_back("input harmonic ratio");
    ph.push_back("output harmonic ratio");
    s.text("Summed fundamental per DOF (" + c.mag_unit + " times the train's fundamental amplitude) and harmonic ratios (output: range over DOF):\n\n" +
           md_table(ph, pmd));

    std::vector<Panel> pp;
    const std::size_t W = sn.pulse_widths.size();
    if (W >= 2) {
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
                          std::to_string(i + (W - 1) * c.n) + " using (column(\"width_s\")*1000):(column(\"fundamental_summed\") > 0 ? "
                          "column(\"fundamental_summed\")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb " + gp_quote(c.dof_colours[i]) +
                          " title " + gp_quote(c.r.dofs[i]));
      pp.push_back(p);
    }
    if (!sn.pulse_shapes.empty()) {
      Panel p;
      p.title = std::string(W >= 2 ? "(b)" : "(a)") + " pulse shape";
      p.x.range = "[-0.3:" + format_number(static_cast<double>(c.n) - 0.7, 6) + "]";
      p.y.label = "summed fundamental (" + c.mag_unit + ")";
      p.y.log = true;
      p.y.format = "%g";
      p.settings = gp_tics("x", c.r.dofs, "font \",9\"") + "set ytics font \",9\"\nset mytics 10\n";
      for (std::size_t j = 0; j < sn.pulse_shapes.size(); ++j)
        p.plots.push_back(gp_quote("sensitivity_pulses.csv") + " using (stringcolumn(\"group\") eq \"shape\" && column(\"pulse_index\") == " +
                          std::to_string(W + j) + " ? column(\"dof_index\") : NaN):(column(\"fundamental_summed\") > 0 ? "
                          "column(\"fundamental_summed\")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb " +
                          gp_quote(palette_colour(Palette::twenty, j)) + " title " + gp_quote(sn.pulse_shapes[j].label));
      pp.push_back(p);
    }
    {
      Panel p;
      p.title = "(" + std::string(1, static_cast<char>('a' + pp.size())) + ") harmonics: input and output";
      std::vector<std::string> labels;
      for (const auto* q : pulses) labels.push_back(q->label);
      p.x.range = "[-0.6:" + format_number(static_cast<double>(pulses.size()) - 0.4, 6) + "]";
      p.y.label = "rms of harmonics 2-" + std::to_string(o.harmonics) + " / fundamental";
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
      pp.push_back(p);
    }
    // Panels side by side, keys below them (the last panel's tic labels need room too).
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
    if (W >= 2) shown.push_back("each triangle width");
    if (!sn.pulse_shapes.empty()) shown.push_back("each pulse shape");
    f.caption = "Input pulse trains at " + hz(o.pulse_frequency_hz) + " Hz: " +
                (shown.empty() ? std::string() : "the summed tremor at the fundamental per DOF for " + join_and(shown) + ", and ") +
                "the harmonic content of the input (black squares) and of each DOF's output (DOF colours) for every train (trains "
                "without harmonics are left out of the log axis). Read DOF curves that stay parallel as the pulse changing how much "
                "tremor there is but not where it goes, and the gap between black and coloured points as the harmonics the limb removes.";
    s.add_figure(std::move(f));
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
