// Report sections of the frequency-domain analyses: magnitude ratios over the band with their
// resonances, phasors at the reference frequency, the magnitude table, and the largest
// contributors per input and per DOF.
#include "analysis_report_detail.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numeric>

namespace tremor::report_detail {

namespace {

std::string hz(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", f);
  return buf;
}

std::string header_of(const Context& c) { return "DOF \\ " + c.input_word; }

/// The smallest of 1, 1.5, 2, 2.5, 3, 4, 5, 6, 8 times a power of ten at least v (v > 0).
double nice_ceiling(double v) {
  if (!(v > 0) || !std::isfinite(v)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
    if (m * p >= v * (1 - 1e-12)) return m * p;
  return 10 * p;
}

/// Band frequencies for compact tables: every whole hertz when that gives 2 to 13 columns, else
/// about nine evenly spaced (always including both ends).
std::vector<std::size_t> table_frequencies(const std::vector<double>& f) {
  std::vector<std::size_t> whole;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::fabs(f[i] - std::round(f[i])) < 1e-9) whole.push_back(i);
  if (whole.size() >= 2 && whole.size() <= 13) return whole;
  std::vector<std::size_t> out;
  const std::size_t want = std::min<std::size_t>(f.size(), 9);
  for (std::size_t j = 0; j < want; ++j) {
    const std::size_t i = want == 1 ? 0 : static_cast<std::size_t>(std::llround(static_cast<double>(j) * static_cast<double>(f.size() - 1) / static_cast<double>(want - 1)));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

}  // namespace

std::optional<Section> magnitude_section(const Context& c) {
  if (!c.r.magnitude) return std::nullopt;
  const MagnitudeRatios& mr = *c.r.magnitude;
  const std::size_t F = mr.frequencies_hz.size();
  if (F == 0 || mr.magnitude.size() != F) return std::nullopt;
  const StudyOptions& o = c.r.options;

  Section s;
  s.title = "Magnitude ratios over the band";

  std::vector<std::string> header{"frequency_hz"};
  for (std::size_t k = 0; k < c.p; ++k)
    for (std::size_t i = 0; i < c.n; ++i) header.push_back(c.r.inputs[k] + "->" + c.r.dofs[i]);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < F; ++f) {
    std::vector<std::string> row{format_number(mr.frequencies_hz[f], 10)};
    for (std::size_t k = 0; k < c.p; ++k)
      for (std::size_t i = 0; i < c.n; ++i) row.push_back(format_number(mr.magnitude[f](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)), 8));
    rows.push_back(std::move(row));
  }
  s.add_data("magnitude_ratios.csv", csv_table(header, rows),
             "frequency_hz over the band, then the magnitude ratio `<input>-><dof>` of every pair (" + c.mag_unit_si + ")");

  // Per-curve summary.
  std::vector<std::vector<std::string>> curves, res_rows;
  std::size_t decreasing = 0, at_zero = 0, in_band = 0, counted = 0;
  double highest = -1;
  std::size_t hi_i = 0, hi_k = 0;
  std::vector<std::string> rising;
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> rr{c.r.dofs[i]};
    for (std::size_t k = 0; k < c.p; ++k) {
      const auto ii = static_cast<Eigen::Index>(i), kk = static_cast<Eigen::Index>(k);
      const double res = mr.resonance_hz(ii, kk);
      const bool dec = mr.decreasing(ii, kk);
      decreasing += dec;
      if (!dec) rising.push_back(c.pair(k, i));
      if (!std::isnan(res)) {
        ++counted;
        at_zero += res == 0.0;
        in_band += res >= o.band_low_hz && res <= o.band_high_hz;
        if (res > highest) { highest = res; hi_i = i; hi_k = k; }
      }
      rr.push_back(std::isnan(res) ? "–" : res == 0.0 ? "0" : fixed(res, 2));
      const double lo = mr.magnitude.front()(ii, kk), hi = mr.magnitude.back()(ii, kk);
      curves.push_back({c.r.inputs[k], c.r.dofs[i], format_number(res, 8), dec ? "1" : "0", format_number(lo, 8), format_number(hi, 8),
                        format_number(hi > 0 ? lo / hi : std::nan(""), 6)});
    }
    res_rows.push_back(rr);
  }
  s.add_data("magnitude_curves.csv",
             csv_table({"input", "dof", "resonance_hz", "decreasing_in_band", "magnitude_band_low", "magnitude_band_high", "fall_ratio"}, curves),
             "one row per pair: the resonance (peak) frequency of its magnitude curve (Hz; 0: the curve peaks at 0 Hz), whether it "
             "falls monotonically across the band (1/0), its magnitude at the band's ends (" + c.mag_unit_si + ") and their ratio");

  const double total_lo = mr.magnitude.front().sum(), total_hi = mr.magnitude.back().sum();
  const std::size_t pairs = c.n * c.p;
  std::string text = "The magnitude ratio of every pair over " + hz(mr.frequencies_hz.front()) + "–" + hz(mr.frequencies_hz.back()) + " Hz (" +
                     count_of(F, "frequency", "frequencies") + "). " + std::to_string(decreasing) + " of the " + std::to_string(pairs) +
                     " curves (" + percent(mr.decreasing_in_band_fraction) + ") fall monotonically across the band";
  if (!rising.empty() && rising.size() <= 8) text += "; the others rise somewhere in it (" + join(rising) + ")";
  text += ". Summed over all pairs, the magnitude falls " + sig(total_hi > 0 ? total_lo / total_hi : std::nan("")) + "-fold from " +
          hz(mr.frequencies_hz.front()) + " to " + hz(mr.frequencies_hz.back()) + " Hz. ";
  if (counted)
    text += "Resonance frequencies (the peak of each curve over all frequencies): " + percent(mr.resonance_below_band_fraction) +
            " lie below the band, " + count_of(in_band, "lies", "lie") + " within it, " + count_of(at_zero, "curve peaks", "curves peak") +
            " at 0 Hz; the highest is " + fixed(highest, 2) + " Hz (" + c.pair(hi_k, hi_i) + ").";
  s.text(text);

  // Figure: one panel per input, log magnitude against frequency.
  int height = 0;
  Multiplot m = input_grid(c, 0.07, 0.045, height);
  const int cols = m.columns;
  const double fref = o.reference_frequency_hz;
  const bool ref_in_band = fref >= mr.frequencies_hz.front() && fref <= mr.frequencies_hz.back();
  for (std::size_t k = 0; k < c.p; ++k) {
    Panel p;
    p.title = c.r.inputs[k];
    p.x.range = "[" + format_number(mr.frequencies_hz.front(), 8) + ":" + format_number(mr.frequencies_hz.back(), 8) + "]";
    p.y.log = true;
    p.y.format = "%g";
    p.settings = "set tics font \",9\"\nset mytics 10\n";
    if (ref_in_band)
      p.settings += "set arrow from " + format_number(fref, 8) + ", graph 0 to " + format_number(fref, 8) +
                    ", graph 1 nohead dt 2 lc rgb \"#888888\" back\n";
    if (static_cast<int>(k) + cols >= static_cast<int>(c.p)) p.x.label = "frequency (Hz)";
    if (k % static_cast<std::size_t>(cols) == 0) p.y.label = c.mag_unit;
    for (std::size_t i = 0; i < c.n; ++i) {
      const std::string column = c.r.inputs[k] + "->" + c.r.dofs[i];
      // Zero magnitudes (no path at all) cannot be drawn on a log axis: leave them out.
      p.plots.push_back(gp_quote("magnitude_ratios.csv") + " using (column(\"frequency_hz\")):(column(" + gp_quote(column) +
                        ") > 0 ? column(" + gp_quote(column) + ")*1000 : NaN) with lines lw 1.5 lc rgb " + gp_quote(c.dof_colours[i]) +
                        " notitle");
    }
    m.panels.push_back(p);
  }
  std::vector<std::pair<std::string, std::string>> key;
  for (std::size_t i = 0; i < c.n; ++i) key.emplace_back(c.r.dofs[i], "lines lw 2 lc rgb " + gp_quote(c.dof_colours[i]));
  if (ref_in_band) key.emplace_back(hz(fref) + " Hz", "lines dt 2 lc rgb \"#888888\"");
  m.after = panel_script(legend_panel(key, 0.1, 0.9, 1.0 - 28.0 / height, 1.0, 0));
  ReportFigure f;
  f.figure = {.name = "fig_magnitude_ratios", .width_px = 1200, .height_px = height, .body = multiplot_script(m),
              .data_files = {"magnitude_ratios.csv"}, .description = "magnitude ratios over the band"};
  f.title = "magnitude ratios over the band";
  std::string lead;
  if (decreasing == pairs)
    lead = "Every curve falls across the band: the model is a strong low-pass filter here";
  else if (decreasing * 2 >= pairs)
    lead = percent(mr.decreasing_in_band_fraction) + " of the curves fall across the band: the model mostly low-pass filters";
  else
    lead = "Only " + percent(mr.decreasing_in_band_fraction) + " of the curves fall across the band: the model does not simply low-pass filter here";
  if (counted && highest >= 0) {
    if (highest < o.band_low_hz) lead += "; all resonances lie below " + sig(std::ceil(highest * 10) / 10, 2) + " Hz, under the band";
    else lead += "; resonances reach " + fixed(highest, 2) + " Hz (" + c.pair(hi_k, hi_i) + ")";
  }
  f.caption = lead + ". Magnitude ratio of every pair (" + c.mag_unit + ", log scale) against frequency, one panel per " + c.input_word +
              " and one colour per DOF" + (ref_in_band ? "; dashed: the reference frequency " + hz(fref) + " Hz" : std::string()) +
              ". Read, per " + c.input_word + ", which DOF it moves most (the top curve) and how steeply its tremor falls with frequency.";
  s.add_figure(std::move(f));

  std::vector<std::string> md_header{header_of(c)};
  for (const auto& in : c.r.inputs) md_header.push_back(in);
  s.text("Resonance frequency (Hz) of each curve (0: the magnitude is largest at 0 Hz):\n\n" + md_table(md_header, res_rows));
  return s;
}

std::optional<Section> phasor_section(const Context& c) {
  if (!c.r.phasors) return std::nullopt;
  const Phasors& ph = *c.r.phasors;
  const Eigen::MatrixXcd& g = ph.value;
  if (static_cast<std::size_t>(g.rows()) != c.n || static_cast<std::size_t>(g.cols()) != c.p) return std::nullopt;
  constexpr double deg = 180.0 / 3.14159265358979323846;

  Section s;
  s.title = "Phasors at " + hz(ph.frequency_hz) + " Hz";

  std::vector<std::string> header{"input"};
  for (const auto& d : c.r.dofs)
    for (const char* part : {"_re_rad", "_im_rad", "_magnitude_rad", "_phase_deg"}) header.push_back(d + part);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < c.p; ++k) {
    std::vector<std::string> row{c.r.inputs[k]};
    for (std::size_t i = 0; i < c.n; ++i) {
      const Complex v = g(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      row.push_back(format_number(v.real(), 8));
      row.push_back(format_number(v.imag(), 8));
      row.push_back(format_number(std::abs(v), 8));
      row.push_back(format_number(std::arg(v) * deg, 6));
    }
    rows.push_back(std::move(row));
  }
  s.add_data("phasors.csv", csv_table(header, rows),
             "one row per input: for every DOF the real and imaginary parts (" + c.mag_unit_si + "), magnitude and phase (deg) of its "
             "contribution G_ik at the reference frequency");

  // Per DOF: the dominant contributors, the input most opposed to the largest, and the
  // cancellation that in-phase inputs would produce.
  std::vector<std::vector<std::string>> md_rows;
  double worst_ratio = 2, best_ratio = -1;
  std::size_t worst = 0;
  std::vector<std::string> opposite_notes;
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    std::vector<std::size_t> order(c.p);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::abs(g(ii, static_cast<Eigen::Index>(a))) > std::abs(g(ii, static_cast<Eigen::Index>(b)));
    });
    const Complex top = g(ii, static_cast<Eigen::Index>(order[0]));
    Complex sum = 0;
    double sum_abs = 0;
    for (std::size_t k = 0; k < c.p; ++k) {
      sum += g(ii, static_cast<Eigen::Index>(k));
      sum_abs += std::abs(g(ii, static_cast<Eigen::Index>(k)));
    }
    const double ratio = sum_abs > 0 ? std::abs(sum) / sum_abs : std::nan("");
    if (ratio < worst_ratio) { worst_ratio = ratio; worst = i; }
    best_ratio = std::max(best_ratio, ratio);
    // The largest contributor more than 90 deg away from the top one.
    std::string opposed = "–";
    for (std::size_t j = 1; j < c.p; ++j) {
      const Complex v = g(ii, static_cast<Eigen::Index>(order[j]));
      if (std::abs(v) == 0) break;
      const double diff = std::fabs(std::arg(v / top)) * deg;
      if (diff > 90) {
        opposed = c.r.inputs[order[j]] + " (" + fixed(diff, 0) + "°)";
        break;
      }
    }
    md_rows.push_back({c.r.dofs[i], c.r.inputs[order[0]], sig(1000 * std::abs(top)), fixed(std::arg(top) * deg, 0),
                       c.p > 1 ? c.r.inputs[order[1]] : "–", c.p > 1 ? sig(1000 * std::abs(g(ii, static_cast<Eigen::Index>(order[1])))) : "–",
                       opposed, fixed(ratio, 2)});
  }
  std::string text = "Each " + c.input_word + "'s contribution to each DOF at " + hz(ph.frequency_hz) + " Hz for unit input: magnitude (" +
                     c.mag_unit + ") and phase relative to the input. The total tremor in a DOF depends on the unknown relative phases of the "
                     "inputs, so the study reasons with the magnitudes; the phasors show how far in-phase inputs would cancel. "
                     "|Σ G| / Σ |G| (the in-phase sum over the sum of magnitudes) ranges from " + fixed(worst_ratio, 2) + " (" +
                     c.r.dofs[worst] + ") to " + fixed(best_ratio, 2) + " across DOF; 1 would mean all contributions point the same way.";
  s.text(text);

  // Figure: one square panel per DOF, each contribution an arrow from the origin.
  const int cols = grid_columns(c.n, 1.9);
  const int rows_n = static_cast<int>((c.n + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  const int panel_px = 300;
  Multiplot m;
  m.rows = rows_n;
  m.columns = cols;
  const int width = std::max(panel_px * cols + 80, 420), height = (panel_px + 30) * rows_n + 30;
  m.left = 50.0 / width;
  m.right = 1.0 - 15.0 / width;
  m.bottom = 40.0 / height;
  m.top = 1.0 - 25.0 / height;
  m.x_spacing = 60.0 / width;
  m.y_spacing = 60.0 / height;
  const std::string colours = gp_colour_array("input_colour", c.input_colours);
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const double largest = 1000 * g.row(ii).cwiseAbs().maxCoeff();
    const double range = nice_ceiling(largest > 0 ? 1.15 * largest : 1.0);
    const std::string re = gp_column(c.r.dofs[i] + "_re_rad", 1000), im = gp_column(c.r.dofs[i] + "_im_rad", 1000);
    const std::string mag = gp_column(c.r.dofs[i] + "_magnitude_rad", 1000);
    Panel p;
    p.title = c.r.dofs[i] + " (" + c.mag_unit + ")";
    p.x.range = "[" + format_number(-range, 6) + ":" + format_number(range, 6) + "]";
    p.y.range = p.x.range;
    p.x.label = "Re";
    p.y.label = "Im";
    p.settings = colours + "set size ratio -1\nset tics font \",8\"\nset xtics " + format_number(range / 2, 6) + "\nset ytics " +
                 format_number(range / 2, 6) + "\nset format x \"%g\"\nset format y \"%g\"\n"
                 "set xzeroaxis lc rgb \"#999999\"\nset yzeroaxis lc rgb \"#999999\"\nset xlabel offset 0,0.5\nset ylabel offset 1.5,0\n";
    // Label the arrows longer than 15% of the panel's largest, just beyond their tips.
    const std::string threshold = format_number(0.15 * largest, 6);
    p.plots.push_back(gp_quote("phasors.csv") + " using (0):(0):" + re + ":" + im +
                      ":(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle");
    p.plots.push_back(gp_quote("phasors.csv") + " using (" + re + "*1.1):(" + im + "*1.1):(" + mag + " > " + threshold +
                      " ? stringcolumn(\"input\") : \"\") with labels font \",8\" tc rgb \"#222222\" notitle");
    m.panels.push_back(p);
  }
  ReportFigure f;
  f.figure = {.name = "fig_phasors", .width_px = width, .height_px = height, .body = multiplot_script(m),
              .data_files = {"phasors.csv"}, .description = "phasors at the reference frequency"};
  f.title = "phasors at " + hz(ph.frequency_hz) + " Hz";
  f.caption = "Phasors at " + hz(ph.frequency_hz) + " Hz, one panel per DOF: each arrow is one " + c.input_word +
              "'s contribution G_ik for unit input (length: magnitude in " + c.mag_unit + "; angle: phase, counter-clockwise from the "
              "positive real axis), coloured by " + c.input_word + (c.torque ? " (the DOF colours)" : "") +
              ". Read which inputs dominate each DOF and which oppose each other: arrows about 180° apart (typically antagonists) "
              "cancel when their inputs are in phase. Labels mark arrows longer than 15% of the panel's largest; axes are equal, so "
              "angles are true.";
  s.add_figure(std::move(f));
  s.text("Largest contributors per DOF at " + hz(ph.frequency_hz) + " Hz (magnitudes in " + c.mag_unit + ", phases in degrees; "
         "'opposed': the largest contributor more than 90° from the largest one, with the angle between them):\n\n" +
         md_table({"DOF", "largest", "magnitude", "phase (°)", "second", "magnitude", "opposed", "|Σ G| / Σ |G|"}, md_rows));
  return s;
}

std::optional<Section> magnitude_table_section(const Context& c) {
  if (!c.r.table) return std::nullopt;
  const MagnitudeTable& t = *c.r.table;
  if (static_cast<std::size_t>(t.magnitude.rows()) != c.n || static_cast<std::size_t>(t.magnitude.cols()) != c.p) return std::nullopt;

  Section s;
  s.title = "Magnitude table at " + hz(t.frequency_hz) + " Hz";

  std::vector<std::string> header{"dof"};
  for (const auto& in : c.r.inputs) header.push_back(in);
  std::vector<std::vector<std::string>> rows, md_rows;
  const double total = t.magnitude.sum();
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]}, md{c.r.dofs[i]};
    for (std::size_t k = 0; k < c.p; ++k) {
      const double v = t.magnitude(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      row.push_back(format_number(v, 8));
      md.push_back(sig(1000 * v));
    }
    md.push_back("**" + sig(1000 * t.row_mean(static_cast<Eigen::Index>(i))) + "**");
    rows.push_back(row);
    md_rows.push_back(md);
  }
  {
    std::vector<std::string> md{"**mean**"};
    for (std::size_t k = 0; k < c.p; ++k) md.push_back("**" + sig(1000 * t.column_mean(static_cast<Eigen::Index>(k))) + "**");
    md.push_back("**" + sig(1000 * t.magnitude.mean()) + "**");
    md_rows.push_back(md);
  }
  s.add_data("magnitude_table.csv", csv_table(header, rows),
             "the magnitude ratio of every pair at the reference frequency (" + c.mag_unit_si + "), one row per DOF and one column per input");
  std::vector<std::vector<std::string>> row_means, col_means;
  for (std::size_t i = 0; i < c.n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    row_means.push_back({c.r.dofs[i], format_number(t.row_mean(ii), 8), format_number(t.row_sum(ii), 8),
                         format_number(total > 0 ? t.row_sum(ii) / total : std::nan(""), 6)});
  }
  for (std::size_t k = 0; k < c.p; ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const double col_sum = t.magnitude.col(kk).sum();
    col_means.push_back({c.r.inputs[k], format_number(t.column_mean(kk), 8), format_number(col_sum, 8),
                         format_number(total > 0 ? col_sum / total : std::nan(""), 6)});
  }
  s.add_data("magnitude_row_means.csv", csv_table({"dof", "row_mean", "row_sum", "share_of_total"}, row_means),
             "per DOF, the mean and sum over inputs of the magnitude ratios at the reference frequency (" + c.mag_unit_si +
                 ") and the DOF's share of the total: where tremor goes");
  s.add_data("magnitude_column_means.csv", csv_table({"input", "column_mean", "column_sum", "share_of_total"}, col_means),
             "per input, the mean and sum over DOF of the magnitude ratios at the reference frequency (" + c.mag_unit_si +
                 ") and the input's share of the total: where tremor comes from");

  Eigen::Index top_dof = 0, low_dof = 0, top_in = 0, low_in = 0;
  t.row_mean.maxCoeff(&top_dof);
  t.row_mean.minCoeff(&low_dof);
  t.column_mean.maxCoeff(&top_in);
  t.column_mean.minCoeff(&low_in);
  std::string text = "The magnitude ratio of all " + std::to_string(c.n * c.p) + " pairs at " + hz(t.frequency_hz) + " Hz (" + c.mag_unit +
                     "), with the mean of each row (where tremor goes) and of each column (where it comes from). Tremor goes mostly to " +
                     c.r.dofs[static_cast<std::size_t>(top_dof)] + " (row mean " + sig(1000 * t.row_mean(top_dof)) + ") and least to " +
                     c.r.dofs[static_cast<std::size_t>(low_dof)] + " (" + sig(1000 * t.row_mean(low_dof)) + "); it comes mostly from " +
                     c.r.inputs[static_cast<std::size_t>(top_in)] + " (column mean " + sig(1000 * t.column_mean(top_in)) + ") and least from " +
                     c.r.inputs[static_cast<std::size_t>(low_in)] + " (" + sig(1000 * t.column_mean(low_in)) + ").";
  const auto distal = c.distal();
  if (!distal.empty() && std::isfinite(t.distal_dof_share))
    text += " The " + count_of(distal.size(), "distal DOF", "distal DOF") + " (" + join(c.dof_names(distal)) + ") carry " +
            percent(t.distal_dof_share) + " of the summed magnitude, against " + percent(static_cast<double>(distal.size()) / static_cast<double>(c.n)) +
            " for an even spread over the " + std::to_string(c.n) + " DOF.";
  if (const auto fa = c.forearm(); !fa.empty() && std::isfinite(t.forearm_muscle_share)) {
    const std::size_t forearm = fa.size();
    text += " The " + count_of(forearm, "forearm muscle", "forearm muscles") + " (" + join(c.input_names(fa)) + ") contribute " +
            percent(t.forearm_muscle_share) + " of it (" + percent(static_cast<double>(forearm) / static_cast<double>(c.p)) +
            " for an even share).";
  }
  s.text(text);

  // Figure: the heatmap with the row means at its right and the column means below it.
  const int width = std::max(420, static_cast<int>(58 * c.p) + 330);
  const int height = std::max(300, static_cast<int>(44 * c.n) + 330);
  const double hl = 70.0 / width, hr = 1.0 - 260.0 / width, rl = hr + 20.0 / width, rr = 1.0 - 110.0 / width;
  const double ht = 1.0 - 40.0 / height, hb = 230.0 / height, ct = hb - 15.0 / height, cb = 95.0 / height;
  double positive_min = std::numeric_limits<double>::infinity(), largest = 0;
  for (Eigen::Index i = 0; i < t.magnitude.rows(); ++i)
    for (Eigen::Index k = 0; k < t.magnitude.cols(); ++k) {
      const double v = 1000 * t.magnitude(i, k);
      if (v > 0) positive_min = std::min(positive_min, v);
      largest = std::max(largest, v);
    }
  const bool log_colour = largest > 0 && std::isfinite(positive_min) && largest / positive_min > 20;
  Heatmap h;
  h.file = "magnitude_table.csv";
  h.rows = c.n;
  h.columns = c.p;
  h.scale = 1000;
  h.log_colour = log_colour;
  h.colour_label = c.mag_unit;
  h.label_format = "%.3g";
  // White labels on the darker half of the colour scale.
  h.label_threshold = log_colour ? std::sqrt(positive_min * largest) : 0.5 * largest;
  Panel heat = heatmap_panel(h, "");
  heat.settings += "set lmargin at screen " + format_number(hl, 4) + "\nset rmargin at screen " + format_number(hr, 4) +
                   "\nset tmargin at screen " + format_number(ht, 4) + "\nset bmargin at screen " + format_number(hb, 4) +
                   "\nunset xtics\nset colorbox user origin screen " + format_number(1.0 - 80.0 / width, 4) + ", screen " +
                   format_number(hb, 4) + " size screen " + format_number(18.0 / width, 4) + ", screen " + format_number(ht - hb, 4) +
                   "\nset cbtics font \",9\"\nset ytics font \",10\"\nset label 1 \"magnitude at " + hz(t.frequency_hz) + " Hz (" +
                   c.mag_unit + ")\" at screen " + format_number(hl, 4) + ", screen " + format_number(ht + 20.0 / height, 4) + " left\n";
  Panel rowp;
  rowp.x.label = "row mean";
  rowp.y.range = heat.y.range;
  rowp.x.range = "[0:*]";
  rowp.settings = gp_colour_array("dof_colour", c.dof_colours) + "set lmargin at screen " + format_number(rl, 4) + "\nset rmargin at screen " +
                  format_number(rr, 4) + "\nset tmargin at screen " + format_number(ht, 4) + "\nset bmargin at screen " + format_number(hb, 4) +
                  "\nset format y \"\"\nset ytics 1\nset grid noytics xtics\nset xtics " + format_number(nice_ceiling(1000 * t.row_mean.maxCoeff()) / 2, 6) +
                  " font \",8\"\nset xtics format \"%g\"\nset style fill solid 0.85 noborder\n";
  rowp.plots.push_back(gp_quote("magnitude_row_means.csv") + " using (0):($0):(0):" + gp_column("row_mean", 1000) +
                       ":($0-0.35):($0+0.35):(dof_colour[int($0) % |dof_colour| + 1]) with boxxyerror lc rgb variable notitle");
  Panel colp;
  colp.y.label = "column mean";
  colp.x.range = heat.x.range;
  colp.y.range = "[0:*]";
  colp.settings = gp_colour_array("input_colour", c.input_colours) + "set lmargin at screen " + format_number(hl, 4) + "\nset rmargin at screen " +
                  format_number(hr, 4) + "\nset tmargin at screen " + format_number(ct, 4) + "\nset bmargin at screen " + format_number(cb, 4) +
                  "\n" + gp_tics("x", c.r.inputs, "rotate by -45 left font \",10\"") +
                  "set grid noxtics ytics\nset ytics " + format_number(nice_ceiling(1000 * t.column_mean.maxCoeff()) / 2, 6) +
                  " font \",8\"\nset format y \"%g\"\nset ylabel font \",9\"\nset style fill solid 0.85 noborder\n";
  colp.plots.push_back(gp_quote("magnitude_column_means.csv") + " using ($0):(0):($0-0.35):($0+0.35):(0):" + gp_column("column_mean", 1000) +
                       ":(input_colour[int($0) % |input_colour| + 1]) with boxxyerror lc rgb variable notitle");
  std::string body = "set multiplot\n" + panel_script(heat) + panel_script(rowp) + panel_script(colp) + "unset multiplot\n";
  ReportFigure f;
  f.figure = {.name = "fig_magnitude_table", .width_px = width, .height_px = height, .body = body,
              .data_files = {"magnitude_table.csv", "magnitude_row_means.csv", "magnitude_column_means.csv"},
              .description = "magnitude table at the reference frequency"};
  f.title = "magnitude table at " + hz(t.frequency_hz) + " Hz";
  f.caption = "Magnitude ratio of every pair at " + hz(t.frequency_hz) + " Hz (" + c.mag_unit + (log_colour ? ", log colour scale" : "") +
              "; the numbers are the values), with each DOF's mean over " + c.inputs_word + " at the right (where tremor goes) and each " +
              c.input_word + "'s mean over DOF below (where it comes from). Read along a row for the " + c.inputs_word +
              " that move a DOF and down a column for where an input's tremor lands: " + c.r.dofs[static_cast<std::size_t>(top_dof)] +
              " carries the most tremor and " + c.r.inputs[static_cast<std::size_t>(top_in)] + " contributes the most.";
  s.add_figure(std::move(f));
  std::vector<std::string> md_header{header_of(c)};
  for (const auto& in : c.r.inputs) md_header.push_back(in);
  md_header.push_back("**mean**");
  s.text("Magnitude ratios at " + hz(t.frequency_hz) + " Hz (" + c.mag_unit + ") with row and column means:\n\n" + md_table(md_header, md_rows));
  return s;
}

std::optional<Section> top_contributors_section(const Context& c) {
  if (!c.r.top) return std::nullopt;
  const TopContributors& tc = *c.r.top;
  const std::size_t F = tc.frequencies_hz.size();
  if (F == 0 || tc.top_dof_per_input.size() != F || tc.top_input_per_dof.size() != F) return std::nullopt;

  Section s;
  s.title = "Largest tremor per " + c.input_word + " and largest contributor per DOF";

  auto wide = [&](const std::vector<std::vector<std::string>>& v, const std::vector<std::string>& names) {
    std::vector<std::string> header{"frequency_hz"};
    for (const auto& nm : names) header.push_back(nm);
    std::vector<std::vector<std::string>> rows;
    for (std::size_t f = 0; f < F; ++f) {
      std::vector<std::string> row{format_number(tc.frequencies_hz[f], 10)};
      for (const auto& x : v[f]) row.push_back(x);
      rows.push_back(row);
    }
    return csv_table(header, rows);
  };
  s.add_data("top_dof_per_input.csv", wide(tc.top_dof_per_input, c.r.inputs),
             "for every band frequency (rows) and input (columns), the DOF with the largest magnitude ratio");
  s.add_data("top_input_per_dof.csv", wide(tc.top_input_per_dof, c.r.dofs),
             "for every band frequency (rows) and DOF (columns), the input with the largest magnitude ratio");

  // Which inputs / DOF keep their answer across the band.
  auto changes = [&](const std::vector<std::vector<std::string>>& v, const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < names.size(); ++k) {
      std::vector<std::string> seq{v[0][k]};
      for (std::size_t f = 1; f < F; ++f)
        if (v[f][k] != v[f - 1][k]) seq.push_back(v[f][k] + " from " + plain(tc.frequencies_hz[f]) + " Hz");
      if (seq.size() > 1) out.push_back(names[k] + " (" + join(seq, ", then ") + ")");
    }
    return out;
  };
  const auto input_changes = changes(tc.top_dof_per_input, c.r.inputs);
  const auto dof_changes = changes(tc.top_input_per_dof, c.r.dofs);
  std::string text = "For each " + c.input_word + ", the DOF where its tremor is largest, and for each DOF, the " + c.input_word +
                     " contributing most, at every band frequency. ";
  const auto distal = c.distal();
  if (!distal.empty()) {
    std::size_t all_distal = 0;
    for (const auto& per_input : tc.top_dof_per_input) {
      bool all = true;
      for (const auto& d : per_input)
        all = all && std::find(c.r.options.distal_dofs.begin(), c.r.options.distal_dofs.end(), d) != c.r.options.distal_dofs.end();
      all_distal += all;
    }
    text += "At " + std::to_string(all_distal) + " of " + std::to_string(F) + " frequencies every " + c.input_word +
            "'s largest tremor lies in a distal DOF (" + join(c.dof_names(distal)) + "). ";
  }
  text += input_changes.empty() ? "Every " + c.input_word + " keeps its largest-tremor DOF across the band. "
                                : std::to_string(c.p - input_changes.size()) + " of " + std::to_string(c.p) + " " + c.inputs_word +
                                      " keep their largest-tremor DOF across the band; it changes for " + join(input_changes) + ". ";
  text += dof_changes.empty() ? "Every DOF keeps its largest contributor across the band."
                              : std::to_string(c.n - dof_changes.size()) + " of " + std::to_string(c.n) +
                                    " DOF keep their largest contributor; it changes for " + join(dof_changes) + ".";
  s.text(text);

  // Figure: two categorical maps, frequency across.
  const double f0 = tc.frequencies_hz.front(), f1 = tc.frequencies_hz.back();
  const double df = F > 1 ? (f1 - f0) / static_cast<double>(F - 1) : 1.0;
  const int row_px = 22;
  const std::size_t key_rows = std::max(c.n, (c.p + 1) / 2);  // the keys need room too
  const int height = static_cast<int>(row_px * (c.p + std::max(c.n, key_rows * 14 / row_px))) + 160;
  const int width = 1000;
  const double left = 95.0 / width, right = 1.0 - 200.0 / width;
  const double top1 = 1.0 - 30.0 / height, bottom1 = top1 - static_cast<double>(row_px * c.p) / height;
  const double top2 = bottom1 - 75.0 / height, bottom2 = top2 - static_cast<double>(row_px * c.n) / height;
  const std::string xr = "[" + format_number(f0 - df / 2, 8) + ":" + format_number(f1 + df / 2, 8) + "]";
  auto category_panel = [&](const std::string& file, const std::vector<std::string>& rows_names, const std::vector<std::string>& keys,
                            const std::vector<std::string>& colours, const std::string& lookup, double top, double bottom,
                            const std::string& title, bool xlabel) {
    Panel p;
    p.title = title;
    p.x.range = xr;
    p.y.range = "[" + format_number(static_cast<double>(rows_names.size()) - 0.5, 6) + ":-0.5]";
    if (xlabel) p.x.label = "frequency (Hz)";
    p.settings = gp_colour_lookup(lookup, keys, colours) + "set lmargin at screen " + format_number(left, 4) + "\nset rmargin at screen " +
                 format_number(right, 4) + "\nset tmargin at screen " + format_number(top, 4) + "\nset bmargin at screen " +
                 format_number(bottom, 4) + "\n" + gp_tics("y", rows_names, "font \",9\"") +
                 "set grid noytics noxtics\nset border 15\nset style fill solid 1.0 noborder\nset tics font \",9\"\n";
    for (std::size_t r = 0; r < rows_names.size(); ++r)
      p.plots.push_back(std::string(r == 0 ? gp_quote(file) : "\"\"") + " using (column(\"frequency_hz\")):(" + std::to_string(r) + "):(" +
                        format_number(df / 2, 8) + "):(0.5):(" + lookup + "(stringcolumn(" + std::to_string(r + 2) +
                        "))) with boxxyerror lc rgb variable notitle");
    for (std::size_t j = 0; j < keys.size(); ++j)
      p.plots.push_back("NaN with boxes fs solid 1.0 lc rgb " + gp_quote(colours[j]) + " title " + gp_quote(keys[j]));
    p.key = "at screen " + format_number(right + 15.0 / width, 4) + ", screen " + format_number(top, 4) +
            " left top vertical Left reverse font \",9\" samplen 1.2 spacing 0.9 maxrows " + std::to_string(std::max<std::size_t>(rows_names.size(), (keys.size() + 1) / 2));
    return p;
  };
  Panel a = category_panel("top_dof_per_input.csv", c.r.inputs, c.r.dofs, c.dof_colours, "dof_colour", top1, bottom1,
                           "DOF with the largest tremor, per " + c.input_word, false);
  Panel b = category_panel("top_input_per_dof.csv", c.r.dofs, c.r.inputs, c.input_colours, "input_colour", top2, bottom2,
                           "largest contributor, per DOF", true);
  ReportFigure f;
  f.figure = {.name = "fig_top_contributors", .width_px = width, .height_px = height,
              .body = "set multiplot\n" + panel_script(a) + panel_script(b) + "unset multiplot\n",
              .data_files = {"top_dof_per_input.csv", "top_input_per_dof.csv"},
              .description = "largest tremor per input and largest contributor per DOF"};
  f.title = "largest tremor per input and largest contributor per DOF";
  f.caption = "Top: for each " + c.input_word + " (row) and frequency, the DOF with the largest tremor, in the DOF colours used "
              "throughout. Bottom: for each DOF and frequency, the " + c.input_word + " contributing the most. Read unbroken horizontal "
              "bands as answers that hold across the band" +
              (input_changes.empty() && dof_changes.empty() ? std::string(": here every row is one colour")
                                                           : "; a change of colour marks the frequency where another DOF or " + c.input_word + " takes over") + ".";
  s.add_figure(std::move(f));

  const auto cols = table_frequencies(tc.frequencies_hz);
  std::vector<std::string> h1{c.input_word + " \\ Hz"}, h2{"DOF \\ Hz"};
  for (auto fi : cols) {
    h1.push_back(hz(tc.frequencies_hz[fi]));
    h2.push_back(hz(tc.frequencies_hz[fi]));
  }
  std::vector<std::vector<std::string>> t1, t2;
  for (std::size_t k = 0; k < c.p; ++k) {
    std::vector<std::string> row{c.r.inputs[k]};
    for (auto fi : cols) row.push_back(tc.top_dof_per_input[fi][k]);
    t1.push_back(row);
  }
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]};
    for (auto fi : cols) row.push_back(tc.top_input_per_dof[fi][i]);
    t2.push_back(row);
  }
  s.text("DOF with the largest tremor of each " + c.input_word + " (the CSV files hold every band frequency):\n\n" + md_table(h1, t1));
  s.text("The " + c.input_word + " contributing most to each DOF:\n\n" + md_table(h2, t2));
  return s;
}

}  // namespace tremor::report_detail
