// Report sections of the frequency-domain analyses: magnitude ratios over the band with their
// resonances, phasors at the reference frequency, the magnitude table, and the largest
// contributors per input and per DOF.
#include "analysis_report_detail.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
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

/// The key shared by the panels of an input grid: one line colour per DOF.
std::vector<std::pair<std::string, std::string>> dof_key(const Context& c) {
  std::vector<std::pair<std::string, std::string>> key;
  for (std::size_t i = 0; i < c.n; ++i) key.emplace_back(c.r.dofs[i], "lines lw 2 lc rgb " + gp_quote(c.dof_colours[i]));
  return key;
}

// ---- magnitude ratios over the band --------------------------------------------------------

DataFile magnitude_ratio_data(const Context& c, const MagnitudeRatios& mr) {
  std::vector<std::string> header{"frequency_hz"};
  for (std::size_t k = 0; k < c.p; ++k)
    for (std::size_t i = 0; i < c.n; ++i) header.push_back(c.r.inputs[k] + "->" + c.r.dofs[i]);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < mr.frequencies_hz.size(); ++f) {
    std::vector<std::string> row{format_number(mr.frequencies_hz[f], 10)};
    for (std::size_t k = 0; k < c.p; ++k)
      for (std::size_t i = 0; i < c.n; ++i) row.push_back(format_number(mr.magnitude[f](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)), 8));
    rows.push_back(std::move(row));
  }
  return {"magnitude_ratios.csv", csv_table(header, rows),
          "frequency_hz over the band, then the magnitude ratio `<input>-><dof>` of every pair (" + c.mag_unit_si + ")"};
}

/// What the prose and the caption count over the curves.
struct CurveCounts {
  std::size_t decreasing = 0;  ///< curves falling monotonically across the band
  std::size_t counted = 0, at_zero = 0, in_band = 0;  ///< curves with a resonance; at 0 Hz; within the band
  double highest = -1;                    ///< the highest resonance (Hz)
  std::size_t highest_dof = 0, highest_input = 0;
  std::vector<std::string> rising;        ///< the pairs that rise somewhere in the band
};

CurveCounts curve_counts(const Context& c, const MagnitudeRatios& mr) {
  const StudyOptions& o = c.r.options;
  CurveCounts cc;
  for (std::size_t i = 0; i < c.n; ++i)
    for (std::size_t k = 0; k < c.p; ++k) {
      const auto ii = static_cast<Eigen::Index>(i), kk = static_cast<Eigen::Index>(k);
      const double res = mr.resonance_hz(ii, kk);
      const bool dec = mr.decreasing(ii, kk);
      cc.decreasing += dec;
      if (!dec) cc.rising.push_back(c.pair(k, i));
      if (std::isnan(res)) continue;
      ++cc.counted;
      cc.at_zero += res == 0.0;
      cc.in_band += res >= o.band_low_hz && res <= o.band_high_hz;
      if (res > cc.highest) { cc.highest = res; cc.highest_dof = i; cc.highest_input = k; }
    }
  return cc;
}

DataFile magnitude_curve_data(const Context& c, const MagnitudeRatios& mr) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i)
    for (std::size_t k = 0; k < c.p; ++k) {
      const auto ii = static_cast<Eigen::Index>(i), kk = static_cast<Eigen::Index>(k);
      const double lo = mr.magnitude.front()(ii, kk), hi = mr.magnitude.back()(ii, kk);
      rows.push_back({c.r.inputs[k], c.r.dofs[i], format_number(mr.resonance_hz(ii, kk), 8), mr.decreasing(ii, kk) ? "1" : "0",
                      format_number(lo, 8), format_number(hi, 8), format_number(hi > 0 ? lo / hi : std::nan(""), 6)});
    }
  return {"magnitude_curves.csv",
          csv_table({"input", "dof", "resonance_hz", "decreasing_in_band", "magnitude_band_low", "magnitude_band_high", "fall_ratio"}, rows),
          "one row per pair: the resonance (peak) frequency of its magnitude curve (Hz; 0: the curve peaks at 0 Hz), whether it "
          "falls monotonically across the band (1/0), its magnitude at the band's ends (" + c.mag_unit_si + ") and their ratio"};
}

std::string resonance_table(const Context& c, const MagnitudeRatios& mr) {
  std::vector<std::string> header{header_of(c)};
  for (const auto& in : c.r.inputs) header.push_back(in);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]};
    for (std::size_t k = 0; k < c.p; ++k) {
      const double res = mr.resonance_hz(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      row.push_back(std::isnan(res) ? "–" : res == 0.0 ? "0" : fixed(res, 2));
    }
    rows.push_back(std::move(row));
  }
  return "Resonance frequency (Hz) of each curve (0: the magnitude is largest at 0 Hz):\n\n" + md_table(header, rows);
}

std::string magnitude_text(const Context& c, const MagnitudeRatios& mr, const CurveCounts& cc) {
  const double f0 = mr.frequencies_hz.front(), f1 = mr.frequencies_hz.back();
  const double total_lo = mr.magnitude.front().sum(), total_hi = mr.magnitude.back().sum();
  std::string text = "The magnitude ratio of every pair over " + hz(f0) + "–" + hz(f1) + " Hz (" +
                     count_of(mr.frequencies_hz.size(), "frequency", "frequencies") + "). " + std::to_string(cc.decreasing) + " of the " +
                     std::to_string(c.n * c.p) + " curves (" + percent(mr.decreasing_in_band_fraction) + ") fall monotonically across the band";
  if (!cc.rising.empty() && cc.rising.size() <= 8) text += "; the others rise somewhere in it (" + join(cc.rising) + ")";
  text += ". Summed over all pairs, the magnitude falls " + sig(total_hi > 0 ? total_lo / total_hi : std::nan("")) + "-fold from " +
          hz(f0) + " to " + hz(f1) + " Hz. ";
  if (cc.counted)
    text += "Resonance frequencies (the peak of each curve over all frequencies): " + percent(mr.resonance_below_band_fraction) +
            " lie below the band, " + count_of(cc.in_band, "lies", "lie") + " within it, " +
            count_of(cc.at_zero, "curve peaks", "curves peak") + " at 0 Hz; the highest is " + fixed(cc.highest, 2) + " Hz (" +
            c.pair(cc.highest_input, cc.highest_dof) + ").";
  return text;
}

bool reference_in_band(const Context& c, const MagnitudeRatios& mr) {
  const double fref = c.r.options.reference_frequency_hz;
  return fref >= mr.frequencies_hz.front() && fref <= mr.frequencies_hz.back();
}

/// One panel per input, log magnitude against frequency, the reference frequency dashed.
Multiplot magnitude_plot(const Context& c, const MagnitudeRatios& mr, int& height_px) {
  Multiplot m = input_grid(c, 0.07, 0.045, height_px);
  const int cols = m.columns;
  const double fref = c.r.options.reference_frequency_hz;
  const bool ref_in_band = reference_in_band(c, mr);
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
  auto key = dof_key(c);
  if (ref_in_band) key.emplace_back(hz(fref) + " Hz", "lines dt 2 lc rgb \"#888888\"");
  m.after = panel_script(legend_panel(key, 0.1, 0.9, 1.0 - 28.0 / height_px, 1.0, 0));
  return m;
}

std::string magnitude_caption(const Context& c, const MagnitudeRatios& mr, const CurveCounts& cc) {
  const std::size_t pairs = c.n * c.p;
  std::string lead;
  if (cc.decreasing == pairs)
    lead = "Every curve falls across the band: the model is a strong low-pass filter here";
  else if (cc.decreasing * 2 >= pairs)
    lead = percent(mr.decreasing_in_band_fraction) + " of the curves fall across the band: the model mostly low-pass filters";
  else
    lead = "Only " + percent(mr.decreasing_in_band_fraction) + " of the curves fall across the band: the model does not simply low-pass filter here";
  if (cc.counted && cc.highest >= 0) {
    if (cc.highest < c.r.options.band_low_hz) lead += "; all resonances lie below " + sig(std::ceil(cc.highest * 10) / 10, 2) + " Hz, under the band";
    else lead += "; resonances reach " + fixed(cc.highest, 2) + " Hz (" + c.pair(cc.highest_input, cc.highest_dof) + ")";
  }
  const std::string dashed =
      reference_in_band(c, mr) ? "; dashed: the reference frequency " + hz(c.r.options.reference_frequency_hz) + " Hz" : std::string();
  return lead + ". Magnitude ratio of every pair (" + c.mag_unit + ", log scale) against frequency, one panel per " + c.input_word +
         " and one colour per DOF" + dashed + ". Read, per " + c.input_word +
         ", which DOF it moves most (the top curve) and how steeply its tremor falls with frequency.";
}

ReportFigure magnitude_figure(const Context& c, const MagnitudeRatios& mr, const CurveCounts& cc) {
  int height = 0;
  const Multiplot m = magnitude_plot(c, mr, height);
  ReportFigure f;
  f.figure = {.name = "fig_magnitude_ratios", .width_px = 1200, .height_px = height, .body = multiplot_script(m),
              .data_files = {"magnitude_ratios.csv"}, .description = "magnitude ratios over the band"};
  f.title = "magnitude ratios over the band";
  f.caption = magnitude_caption(c, mr, cc);
  return f;
}

// ---- phasors at the reference frequency ----------------------------------------------------

constexpr double degrees_per_radian = 180.0 / 3.14159265358979323846;

DataFile phasor_data(const Context& c, const Eigen::MatrixXcd& g) {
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
      row.push_back(format_number(std::arg(v) * degrees_per_radian, 6));
    }
    rows.push_back(std::move(row));
  }
  return {"phasors.csv", csv_table(header, rows),
          "one row per input: for every DOF the real and imaginary parts (" + c.mag_unit_si + "), magnitude and phase (deg) of its "
          "contribution G_ik at the reference frequency"};
}

/// Per DOF: the dominant contributors, the input most opposed to the largest, and how far the
/// contributions would cancel if every input were in phase (|Σ G| / Σ |G|).
struct PhasorRows {
  std::vector<std::vector<std::string>> rows;  ///< the Markdown table's rows
  double worst_ratio = 2, best_ratio = -1;     ///< smallest and largest |Σ G| / Σ |G| over DOF
  std::size_t worst = 0;                       ///< DOF of the smallest
};

/// "X (123°)": the largest contributor more than 90° away from the top one (inputs ordered by
/// magnitude in `order`), or "–".
std::string opposed_input(const Context& c, const Eigen::MatrixXcd& g, Eigen::Index dof, const std::vector<std::size_t>& order) {
  const Complex top = g(dof, static_cast<Eigen::Index>(order[0]));
  for (std::size_t j = 1; j < c.p; ++j) {
    const Complex v = g(dof, static_cast<Eigen::Index>(order[j]));
    if (std::abs(v) == 0) break;
    const double diff = std::fabs(std::arg(v / top)) * degrees_per_radian;
    if (diff > 90) return c.r.inputs[order[j]] + " (" + fixed(diff, 0) + "°)";
  }
  return "–";
}

PhasorRows phasor_rows(const Context& c, const Eigen::MatrixXcd& g) {
  PhasorRows pr;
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
    if (ratio < pr.worst_ratio) { pr.worst_ratio = ratio; pr.worst = i; }
    pr.best_ratio = std::max(pr.best_ratio, ratio);
    const bool second = c.p > 1;
    pr.rows.push_back({c.r.dofs[i], c.r.inputs[order[0]], sig(1000 * std::abs(top)), fixed(std::arg(top) * degrees_per_radian, 0),
                       second ? c.r.inputs[order[1]] : "–", second ? sig(1000 * std::abs(g(ii, static_cast<Eigen::Index>(order[1])))) : "–",
                       opposed_input(c, g, ii, order), fixed(ratio, 2)});
  }
  return pr;
}

std::string phasor_text(const Context& c, const Phasors& ph, const PhasorRows& pr) {
  return "Each " + c.input_word + "'s contribution to each DOF at " + hz(ph.frequency_hz) + " Hz for unit input: magnitude (" +
         c.mag_unit + ") and phase relative to the input. The total tremor in a DOF depends on the unknown relative phases of the "
         "inputs, so the study reasons with the magnitudes; the phasors show how far in-phase inputs would cancel. "
         "|Σ G| / Σ |G| (the in-phase sum over the sum of magnitudes) ranges from " + fixed(pr.worst_ratio, 2) + " (" +
         c.r.dofs[pr.worst] + ") to " + fixed(pr.best_ratio, 2) + " across DOF; 1 would mean all contributions point the same way.";
}

std::string phasor_table(const Context& c, const Phasors& ph, const PhasorRows& pr) {
  return "Largest contributors per DOF at " + hz(ph.frequency_hz) + " Hz (magnitudes in " + c.mag_unit + ", phases in degrees; "
         "'opposed': the largest contributor more than 90° from the largest one, with the angle between them):\n\n" +
         md_table({"DOF", "largest", "magnitude", "phase (°)", "second", "magnitude", "opposed", "|Σ G| / Σ |G|"}, pr.rows);
}

/// A square panel of one DOF: each input's contribution an arrow from the origin, equal axes.
Panel phasor_panel(const Context& c, const Eigen::MatrixXcd& g, std::size_t dof, const std::string& colours) {
  const auto ii = static_cast<Eigen::Index>(dof);
  const std::string& name = c.r.dofs[dof];
  const double largest = 1000 * g.row(ii).cwiseAbs().maxCoeff();
  const double range = nice_ceiling(largest > 0 ? 1.15 * largest : 1.0);
  const std::string re = gp_column(name + "_re_rad", 1000), im = gp_column(name + "_im_rad", 1000);
  const std::string mag = gp_column(name + "_magnitude_rad", 1000);
  Panel p;
  p.title = name + " (" + c.mag_unit + ")";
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
  return p;
}

ReportFigure phasor_figure(const Context& c, const Phasors& ph) {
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
  for (std::size_t i = 0; i < c.n; ++i) m.panels.push_back(phasor_panel(c, ph.value, i, colours));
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
  return f;
}

// ---- magnitude table at the reference frequency --------------------------------------------

DataFile magnitude_table_data(const Context& c, const MagnitudeTable& t) {
  std::vector<std::string> header{"dof"};
  for (const auto& in : c.r.inputs) header.push_back(in);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]};
    for (std::size_t k = 0; k < c.p; ++k) row.push_back(format_number(t.magnitude(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)), 8));
    rows.push_back(std::move(row));
  }
  return {"magnitude_table.csv", csv_table(header, rows),
          "the magnitude ratio of every pair at the reference frequency (" + c.mag_unit_si + "), one row per DOF and one column per input"};
}

std::string magnitude_table_markdown(const Context& c, const MagnitudeTable& t) {
  std::vector<std::string> header{header_of(c)};
  for (const auto& in : c.r.inputs) header.push_back(in);
  header.push_back("**mean**");
  auto bold = [](double v) { return "**" + sig(1000 * v) + "**"; };
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < c.n; ++i) {
    std::vector<std::string> row{c.r.dofs[i]};
    for (std::size_t k = 0; k < c.p; ++k) row.push_back(sig(1000 * t.magnitude(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k))));
    row.push_back(bold(t.row_mean(static_cast<Eigen::Index>(i))));
    rows.push_back(std::move(row));
  }
  std::vector<std::string> means{"**mean**"};
  for (std::size_t k = 0; k < c.p; ++k) means.push_back(bold(t.column_mean(static_cast<Eigen::Index>(k))));
  means.push_back(bold(t.magnitude.mean()));
  rows.push_back(std::move(means));
  return "Magnitude ratios at " + hz(t.frequency_hz) + " Hz (" + c.mag_unit + ") with row and column means:\n\n" + md_table(header, rows);
}

/// One row per name: the mean and sum of its magnitudes and the sum's share of the table's total.
std::vector<std::vector<std::string>> mean_rows(const std::vector<std::string>& names, const Eigen::VectorXd& means,
                                                const Eigen::VectorXd& sums, double total) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    rows.push_back({names[j], format_number(means(jj), 8), format_number(sums(jj), 8),
                    format_number(total > 0 ? sums(jj) / total : std::nan(""), 6)});
  }
  return rows;
}

DataFile row_means_data(const Context& c, const MagnitudeTable& t) {
  return {"magnitude_row_means.csv",
          csv_table({"dof", "row_mean", "row_sum", "share_of_total"}, mean_rows(c.r.dofs, t.row_mean, t.row_sum, t.magnitude.sum())),
          "per DOF, the mean and sum over inputs of the magnitude ratios at the reference frequency (" + c.mag_unit_si +
              ") and the DOF's share of the total: where tremor goes"};
}

DataFile column_means_data(const Context& c, const MagnitudeTable& t) {
  Eigen::VectorXd sums(static_cast<Eigen::Index>(c.p));
  for (Eigen::Index k = 0; k < sums.size(); ++k) sums(k) = t.magnitude.col(k).sum();
  return {"magnitude_column_means.csv",
          csv_table({"input", "column_mean", "column_sum", "share_of_total"}, mean_rows(c.r.inputs, t.column_mean, sums, t.magnitude.sum())),
          "per input, the mean and sum over DOF of the magnitude ratios at the reference frequency (" + c.mag_unit_si +
              ") and the input's share of the total: where tremor comes from"};
}

/// The DOF (rows) and inputs (columns) of the largest and smallest means.
struct TableExtremes {
  Eigen::Index top_dof = 0, low_dof = 0, top_input = 0, low_input = 0;
};

TableExtremes table_extremes(const MagnitudeTable& t) {
  TableExtremes e;
  t.row_mean.maxCoeff(&e.top_dof);
  t.row_mean.minCoeff(&e.low_dof);
  t.column_mean.maxCoeff(&e.top_input);
  t.column_mean.minCoeff(&e.low_input);
  return e;
}

std::string magnitude_table_text(const Context& c, const MagnitudeTable& t, const TableExtremes& e) {
  auto dof = [&](Eigen::Index i) { return c.r.dofs[static_cast<std::size_t>(i)]; };
  auto input = [&](Eigen::Index k) { return c.r.inputs[static_cast<std::size_t>(k)]; };
  std::string text = "The magnitude ratio of all " + std::to_string(c.n * c.p) + " pairs at " + hz(t.frequency_hz) + " Hz (" + c.mag_unit +
                     "), with the mean of each row (where tremor goes) and of each column (where it comes from). Tremor goes mostly to " +
                     dof(e.top_dof) + " (row mean " + sig(1000 * t.row_mean(e.top_dof)) + ") and least to " + dof(e.low_dof) + " (" +
                     sig(1000 * t.row_mean(e.low_dof)) + "); it comes mostly from " + input(e.top_input) + " (column mean " +
                     sig(1000 * t.column_mean(e.top_input)) + ") and least from " + input(e.low_input) + " (" +
                     sig(1000 * t.column_mean(e.low_input)) + ").";
  const auto distal = c.distal();
  if (!distal.empty() && std::isfinite(t.distal_dof_share))
    text += " The " + count_of(distal.size(), "distal DOF", "distal DOF") + " (" + join(c.dof_names(distal)) + ") carry " +
            percent(t.distal_dof_share) + " of the summed magnitude, against " + percent(static_cast<double>(distal.size()) / static_cast<double>(c.n)) +
            " for an even spread over the " + std::to_string(c.n) + " DOF.";
  if (const auto fa = c.forearm(); !fa.empty() && std::isfinite(t.forearm_muscle_share))
    text += " The " + count_of(fa.size(), "forearm muscle", "forearm muscles") + " (" + join(c.input_names(fa)) + ") contribute " +
            percent(t.forearm_muscle_share) + " of it (" + percent(static_cast<double>(fa.size()) / static_cast<double>(c.p)) +
            " for an even share).";
  return text;
}

/// The heatmap with the row means at its right and the column means below it: image size and
/// the panels' edges as screen fractions (heatmap left/right/top/bottom, row-mean left/right,
/// column-mean top/bottom).
struct TableLayout {
  int width = 0, height = 0;
  double hl = 0, hr = 0, rl = 0, rr = 0, ht = 0, hb = 0, ct = 0, cb = 0;
};

TableLayout table_layout(const Context& c) {
  TableLayout l;
  l.width = std::max(420, static_cast<int>(58 * c.p) + 330);
  l.height = std::max(300, static_cast<int>(44 * c.n) + 330);
  const double width = l.width, height = l.height;
  l.hl = 70.0 / width, l.hr = 1.0 - 260.0 / width, l.rl = l.hr + 20.0 / width, l.rr = 1.0 - 110.0 / width;
  l.ht = 1.0 - 40.0 / height, l.hb = 230.0 / height, l.ct = l.hb - 15.0 / height, l.cb = 95.0 / height;
  return l;
}

/// The four margins of a hand-placed panel, in the order and precision (4 digits) the committed
/// scripts pin; screen_margins of plot.hpp writes them in another order.
std::string margins(double left, double right, double top, double bottom) {
  return "set lmargin at screen " + format_number(left, 4) + "\nset rmargin at screen " + format_number(right, 4) +
         "\nset tmargin at screen " + format_number(top, 4) + "\nset bmargin at screen " + format_number(bottom, 4) + "\n";
}

/// The heatmap of the table (log colours when the values span more than a factor 20);
/// `log_colour` receives that choice.
Panel table_heat_panel(const Context& c, const MagnitudeTable& t, const TableLayout& l, bool& log_colour) {
  double positive_min = std::numeric_limits<double>::infinity(), largest = 0;
  for (Eigen::Index i = 0; i < t.magnitude.rows(); ++i)
    for (Eigen::Index k = 0; k < t.magnitude.cols(); ++k) {
      const double v = 1000 * t.magnitude(i, k);
      if (v > 0) positive_min = std::min(positive_min, v);
      largest = std::max(largest, v);
    }
  log_colour = largest > 0 && std::isfinite(positive_min) && largest / positive_min > 20;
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
  heat.settings += margins(l.hl, l.hr, l.ht, l.hb) + "unset xtics\nset colorbox user origin screen " +
                   format_number(1.0 - 80.0 / l.width, 4) + ", screen " + format_number(l.hb, 4) + " size screen " +
                   format_number(18.0 / l.width, 4) + ", screen " + format_number(l.ht - l.hb, 4) +
                   "\nset cbtics font \",9\"\nset ytics font \",10\"\nset label 1 \"magnitude at " + hz(t.frequency_hz) + " Hz (" +
                   c.mag_unit + ")\" at screen " + format_number(l.hl, 4) + ", screen " + format_number(l.ht + 20.0 / l.height, 4) + " left\n";
  return heat;
}

/// Bars of the row means (at the heatmap's right, aligned with its rows).
Panel row_mean_panel(const Context& c, const MagnitudeTable& t, const TableLayout& l, const std::string& y_range) {
  Panel p;
  p.x.label = "row mean";
  p.y.range = y_range;
  p.x.range = "[0:*]";
  p.settings = gp_colour_array("dof_colour", c.dof_colours) + margins(l.rl, l.rr, l.ht, l.hb) +
               "set format y \"\"\nset ytics 1\nset grid noytics xtics\nset xtics " + format_number(nice_ceiling(1000 * t.row_mean.maxCoeff()) / 2, 6) +
               " font \",8\"\nset xtics format \"%g\"\nset style fill solid 0.85 noborder\n";
  p.plots.push_back(gp_quote("magnitude_row_means.csv") + " using (0):($0):(0):" + gp_column("row_mean", 1000) +
                    ":($0-0.35):($0+0.35):(dof_colour[int($0) % |dof_colour| + 1]) with boxxyerror lc rgb variable notitle");
  return p;
}

/// Bars of the column means (below the heatmap, aligned with its columns).
Panel column_mean_panel(const Context& c, const MagnitudeTable& t, const TableLayout& l, const std::string& x_range) {
  Panel p;
  p.y.label = "column mean";
  p.x.range = x_range;
  p.y.range = "[0:*]";
  p.settings = gp_colour_array("input_colour", c.input_colours) + margins(l.hl, l.hr, l.ct, l.cb) +
               gp_tics("x", c.r.inputs, "rotate by -45 left font \",10\"") + "set grid noxtics ytics\nset ytics " +
               format_number(nice_ceiling(1000 * t.column_mean.maxCoeff()) / 2, 6) +
               " font \",8\"\nset format y \"%g\"\nset ylabel font \",9\"\nset style fill solid 0.85 noborder\n";
  p.plots.push_back(gp_quote("magnitude_column_means.csv") + " using ($0):(0):($0-0.35):($0+0.35):(0):" + gp_column("column_mean", 1000) +
                    ":(input_colour[int($0) % |input_colour| + 1]) with boxxyerror lc rgb variable notitle");
  return p;
}

ReportFigure magnitude_table_figure(const Context& c, const MagnitudeTable& t, const TableExtremes& e) {
  const TableLayout l = table_layout(c);
  bool log_colour = false;
  const Panel heat = table_heat_panel(c, t, l, log_colour);
  const std::string body = "set multiplot\n" + panel_script(heat) + panel_script(row_mean_panel(c, t, l, heat.y.range)) +
                           panel_script(column_mean_panel(c, t, l, heat.x.range)) + "unset multiplot\n";
  ReportFigure f;
  f.figure = {.name = "fig_magnitude_table", .width_px = l.width, .height_px = l.height, .body = body,
              .data_files = {"magnitude_table.csv", "magnitude_row_means.csv", "magnitude_column_means.csv"},
              .description = "magnitude table at the reference frequency"};
  f.title = "magnitude table at " + hz(t.frequency_hz) + " Hz";
  f.caption = "Magnitude ratio of every pair at " + hz(t.frequency_hz) + " Hz (" + c.mag_unit + (log_colour ? ", log colour scale" : "") +
              "; the numbers are the values), with each DOF's mean over " + c.inputs_word + " at the right (where tremor goes) and each " +
              c.input_word + "'s mean over DOF below (where it comes from). Read along a row for the " + c.inputs_word +
              " that move a DOF and down a column for where an input's tremor lands: " + c.r.dofs[static_cast<std::size_t>(e.top_dof)] +
              " carries the most tremor and " + c.r.inputs[static_cast<std::size_t>(e.top_input)] + " contributes the most.";
  return f;
}

// ---- largest tremor per input and largest contributor per DOF ------------------------------

/// One row per band frequency, one column per name: `v[frequency][name]`.
std::string per_frequency_csv(const TopContributors& tc, const std::vector<std::vector<std::string>>& v, const std::vector<std::string>& names) {
  std::vector<std::string> header{"frequency_hz"};
  for (const auto& nm : names) header.push_back(nm);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t f = 0; f < tc.frequencies_hz.size(); ++f) {
    std::vector<std::string> row{format_number(tc.frequencies_hz[f], 10)};
    for (const auto& x : v[f]) row.push_back(x);
    rows.push_back(row);
  }
  return csv_table(header, rows);
}

/// "name (A, then B from 5 Hz)" for every name whose answer changes across the band.
std::vector<std::string> band_changes(const TopContributors& tc, const std::vector<std::vector<std::string>>& v, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::vector<std::string> seq{v[0][k]};
    for (std::size_t f = 1; f < tc.frequencies_hz.size(); ++f)
      if (v[f][k] != v[f - 1][k]) seq.push_back(v[f][k] + " from " + plain(tc.frequencies_hz[f]) + " Hz");
    if (seq.size() > 1) out.push_back(names[k] + " (" + join(seq, ", then ") + ")");
  }
  return out;
}

std::string top_contributors_text(const Context& c, const TopContributors& tc, const std::vector<std::string>& input_changes,
                                  const std::vector<std::string>& dof_changes) {
  std::string text = "For each " + c.input_word + ", the DOF where its tremor is largest, and for each DOF, the " + c.input_word +
                     " contributing most, at every band frequency. ";
  if (const auto distal = c.distal(); !distal.empty()) {
    const auto& names = c.r.options.distal_dofs;
    std::size_t all_distal = 0;
    for (const auto& per_input : tc.top_dof_per_input)
      all_distal += std::all_of(per_input.begin(), per_input.end(),
                                [&](const std::string& d) { return std::find(names.begin(), names.end(), d) != names.end(); });
    text += "At " + std::to_string(all_distal) + " of " + std::to_string(tc.frequencies_hz.size()) + " frequencies every " + c.input_word +
            "'s largest tremor lies in a distal DOF (" + join(c.dof_names(distal)) + "). ";
  }
  text += input_changes.empty() ? "Every " + c.input_word + " keeps its largest-tremor DOF across the band. "
                                : std::to_string(c.p - input_changes.size()) + " of " + std::to_string(c.p) + " " + c.inputs_word +
                                      " keep their largest-tremor DOF across the band; it changes for " + join(input_changes) + ". ";
  text += dof_changes.empty() ? "Every DOF keeps its largest contributor across the band."
                              : std::to_string(c.n - dof_changes.size()) + " of " + std::to_string(c.n) +
                                    " DOF keep their largest contributor; it changes for " + join(dof_changes) + ".";
  return text;
}

/// The horizontal frame shared by the two categorical maps: screen edges, frequency range and
/// the width of one frequency's cell.
struct CategoryFrame {
  int width = 0;
  double left = 0, right = 0;
  double half_cell_hz = 0;
  std::string x_range;
};

/// One categorical map: a row per name in `rows`, coloured by the name in `file` (`keys` in
/// `colours`), between screen heights `top` and `bottom`.
struct CategoryMap {
  std::string file;
  const std::vector<std::string>& rows;
  const std::vector<std::string>& keys;
  const std::vector<std::string>& colours;
  std::string lookup, title;
  double top = 0, bottom = 0;
  bool x_label = false;
};

Panel category_panel(const CategoryFrame& fr, const CategoryMap& map) {
  Panel p;
  p.title = map.title;
  p.x.range = fr.x_range;
  p.y.range = "[" + format_number(static_cast<double>(map.rows.size()) - 0.5, 6) + ":-0.5]";
  if (map.x_label) p.x.label = "frequency (Hz)";
  p.settings = gp_colour_lookup(map.lookup, map.keys, map.colours) + margins(fr.left, fr.right, map.top, map.bottom) +
               gp_tics("y", map.rows, "font \",9\"") + "set grid noytics noxtics\nset border 15\nset style fill solid 1.0 noborder\nset tics font \",9\"\n";
  for (std::size_t r = 0; r < map.rows.size(); ++r)
    p.plots.push_back(std::string(r == 0 ? gp_quote(map.file) : "\"\"") + " using (column(\"frequency_hz\")):(" + std::to_string(r) + "):(" +
                      format_number(fr.half_cell_hz, 8) + "):(0.5):(" + map.lookup + "(stringcolumn(" + std::to_string(r + 2) +
                      "))) with boxxyerror lc rgb variable notitle");
  for (std::size_t j = 0; j < map.keys.size(); ++j)
    p.plots.push_back("NaN with boxes fs solid 1.0 lc rgb " + gp_quote(map.colours[j]) + " title " + gp_quote(map.keys[j]));
  p.key = "at screen " + format_number(fr.right + 15.0 / fr.width, 4) + ", screen " + format_number(map.top, 4) +
          " left top vertical Left reverse font \",9\" samplen 1.2 spacing 0.9 maxrows " +
          std::to_string(std::max<std::size_t>(map.rows.size(), (map.keys.size() + 1) / 2));
  return p;
}

/// Two categorical maps, frequency across: the top DOF per input above, the top input per DOF below.
ReportFigure top_contributors_figure(const Context& c, const TopContributors& tc, bool unchanged) {
  const std::size_t F = tc.frequencies_hz.size();
  const double f0 = tc.frequencies_hz.front(), f1 = tc.frequencies_hz.back();
  const double df = F > 1 ? (f1 - f0) / static_cast<double>(F - 1) : 1.0;
  const int row_px = 22;
  const std::size_t key_rows = std::max(c.n, (c.p + 1) / 2);  // the keys need room too
  const int height = static_cast<int>(row_px * (c.p + std::max(c.n, key_rows * 14 / row_px))) + 160;
  const CategoryFrame fr{1000, 95.0 / 1000, 1.0 - 200.0 / 1000, df / 2,
                         "[" + format_number(f0 - df / 2, 8) + ":" + format_number(f1 + df / 2, 8) + "]"};
  const double top1 = 1.0 - 30.0 / height, bottom1 = top1 - static_cast<double>(row_px * c.p) / height;
  const double top2 = bottom1 - 75.0 / height, bottom2 = top2 - static_cast<double>(row_px * c.n) / height;
  const Panel a = category_panel(fr, {"top_dof_per_input.csv", c.r.inputs, c.r.dofs, c.dof_colours, "dof_colour",
                                      "DOF with the largest tremor, per " + c.input_word, top1, bottom1, false});
  const Panel b = category_panel(fr, {"top_input_per_dof.csv", c.r.dofs, c.r.inputs, c.input_colours, "input_colour",
                                      "largest contributor, per DOF", top2, bottom2, true});
  ReportFigure f;
  f.figure = {.name = "fig_top_contributors", .width_px = fr.width, .height_px = height,
              .body = "set multiplot\n" + panel_script(a) + panel_script(b) + "unset multiplot\n",
              .data_files = {"top_dof_per_input.csv", "top_input_per_dof.csv"},
              .description = "largest tremor per input and largest contributor per DOF"};
  f.title = "largest tremor per input and largest contributor per DOF";
  f.caption = "Top: for each " + c.input_word + " (row) and frequency, the DOF with the largest tremor, in the DOF colours used "
              "throughout. Bottom: for each DOF and frequency, the " + c.input_word + " contributing the most. Read unbroken horizontal "
              "bands as answers that hold across the band" +
              (unchanged ? std::string(": here every row is one colour")
                         : "; a change of colour marks the frequency where another DOF or " + c.input_word + " takes over") + ".";
  return f;
}

/// The answer per name (rows) at the table frequencies (columns), `corner` heading the names.
std::string top_table(const TopContributors& tc, const std::vector<std::vector<std::string>>& v, const std::vector<std::string>& names,
                      const std::string& corner) {
  const auto cols = table_frequencies(tc.frequencies_hz);
  std::vector<std::string> header{corner};
  for (auto fi : cols) header.push_back(hz(tc.frequencies_hz[fi]));
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::vector<std::string> row{names[k]};
    for (auto fi : cols) row.push_back(v[fi][k]);
    rows.push_back(std::move(row));
  }
  return md_table(header, rows);
}

}  // namespace

std::optional<Section> magnitude_section(const Context& c) {
  if (!c.r.magnitude) return std::nullopt;
  const MagnitudeRatios& mr = *c.r.magnitude;
  if (mr.frequencies_hz.empty() || mr.magnitude.size() != mr.frequencies_hz.size()) return std::nullopt;
  const CurveCounts cc = curve_counts(c, mr);
  Section s;
  s.title = "Magnitude ratios over the band";
  s.data.push_back(magnitude_ratio_data(c, mr));
  s.data.push_back(magnitude_curve_data(c, mr));
  s.text(magnitude_text(c, mr, cc));
  s.add_figure(magnitude_figure(c, mr, cc));
  s.text(resonance_table(c, mr));
  return s;
}

std::optional<Section> phasor_section(const Context& c) {
  if (!c.r.phasors) return std::nullopt;
  const Phasors& ph = *c.r.phasors;
  if (static_cast<std::size_t>(ph.value.rows()) != c.n || static_cast<std::size_t>(ph.value.cols()) != c.p) return std::nullopt;
  const PhasorRows pr = phasor_rows(c, ph.value);
  Section s;
  s.title = "Phasors at " + hz(ph.frequency_hz) + " Hz";
  s.data.push_back(phasor_data(c, ph.value));
  s.text(phasor_text(c, ph, pr));
  s.add_figure(phasor_figure(c, ph));
  s.text(phasor_table(c, ph, pr));
  return s;
}

std::optional<Section> magnitude_table_section(const Context& c) {
  if (!c.r.table) return std::nullopt;
  const MagnitudeTable& t = *c.r.table;
  if (static_cast<std::size_t>(t.magnitude.rows()) != c.n || static_cast<std::size_t>(t.magnitude.cols()) != c.p) return std::nullopt;
  const TableExtremes e = table_extremes(t);
  Section s;
  s.title = "Magnitude table at " + hz(t.frequency_hz) + " Hz";
  s.data.push_back(magnitude_table_data(c, t));
  s.data.push_back(row_means_data(c, t));
  s.data.push_back(column_means_data(c, t));
  s.text(magnitude_table_text(c, t, e));
  s.add_figure(magnitude_table_figure(c, t, e));
  s.text(magnitude_table_markdown(c, t));
  return s;
}

std::optional<Section> top_contributors_section(const Context& c) {
  if (!c.r.top) return std::nullopt;
  const TopContributors& tc = *c.r.top;
  const std::size_t F = tc.frequencies_hz.size();
  if (F == 0 || tc.top_dof_per_input.size() != F || tc.top_input_per_dof.size() != F) return std::nullopt;
  const auto input_changes = band_changes(tc, tc.top_dof_per_input, c.r.inputs);
  const auto dof_changes = band_changes(tc, tc.top_input_per_dof, c.r.dofs);
  Section s;
  s.title = "Largest tremor per " + c.input_word + " and largest contributor per DOF";
  s.add_data("top_dof_per_input.csv", per_frequency_csv(tc, tc.top_dof_per_input, c.r.inputs),
             "for every band frequency (rows) and input (columns), the DOF with the largest magnitude ratio");
  s.add_data("top_input_per_dof.csv", per_frequency_csv(tc, tc.top_input_per_dof, c.r.dofs),
             "for every band frequency (rows) and DOF (columns), the input with the largest magnitude ratio");
  s.text(top_contributors_text(c, tc, input_changes, dof_changes));
  s.add_figure(top_contributors_figure(c, tc, input_changes.empty() && dof_changes.empty()));
  s.text("DOF with the largest tremor of each " + c.input_word + " (the CSV files hold every band frequency):\n\n" +
         top_table(tc, tc.top_dof_per_input, c.r.inputs, c.input_word + " \\ Hz"));
  s.text("The " + c.input_word + " contributing most to each DOF:\n\n" + top_table(tc, tc.top_input_per_dof, c.r.dofs, "DOF \\ Hz"));
  return s;
}

}  // namespace tremor::report_detail
