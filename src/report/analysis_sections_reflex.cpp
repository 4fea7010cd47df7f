// The reflex loop's section of the analysis report: margins, open against closed loop, and
// principles 1-4 in closed loop.
#include "analysis_report_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace tremor::report_detail {

namespace {

std::string reflex_hz(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", f);
  return buf;
}

std::string margin_text(double v) { return std::isfinite(v) ? fixed(v, 4) : "none (stable up to 1000)"; }

std::string scaling_label(const ReflexScaling& s) {
  if (s.margin_fraction == 0) return s.tendon_organs ? "kP = 0 (tendon organs alone)" : "open loop";
  return std::to_string(static_cast<int>(std::lround(100 * s.margin_fraction))) + "% of the margin (kP = " + fixed(s.spindle_scale, 4) + ")";
}

// Every pair's magnitude for every scaling: one row per frequency, tendon organs and fraction.
DataFile reflex_magnitude_data(const Context& c, const ReflexAnalysis& r) {
  std::ostringstream s;
  s.precision(6);
  s << "tendon_organs,margin_fraction,spindle_scale,frequency_hz";
  for (std::size_t i = 0; i < c.n; ++i)
    for (std::size_t k = 0; k < c.p; ++k) s << "," << csv_label(c.pair(k, i));
  s << "\n";
  for (const ReflexScaling& sc : r.scalings)
    for (std::size_t f = 0; f < r.frequencies_hz.size(); ++f) {
      s << (sc.tendon_organs ? 1 : 0) << "," << sc.margin_fraction << "," << sc.spindle_scale << "," << r.frequencies_hz[f];
      for (std::size_t i = 0; i < c.n; ++i)
        for (std::size_t k = 0; k < c.p; ++k)
          s << "," << sc.magnitude[f](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      s << "\n";
    }
  return {"reflex_magnitude.csv", s.str(),
          "|G| (rad/a.u.) of every pair (columns muscle→DOF) over 0-12 Hz, open loop (margin_fraction 0) and closed at 25, 50 and "
          "75% of the spindle-gain margin (spindle_scale = kP), tendon organs off (0) and on (1)"};
}

// Summed over muscles per DOF, per frequency and scaling: the figure's data.
DataFile reflex_summed_data(const Context& c, const ReflexAnalysis& r) {
  std::ostringstream s;
  s.precision(10);
  s << "frequency_hz";
  for (const ReflexScaling& sc : r.scalings)
    for (std::size_t i = 0; i < c.n; ++i)
      s << "," << csv_label(r.scalings.size() ? (sc.tendon_organs ? "on " : "off ") + std::to_string(static_cast<int>(std::lround(100 * sc.margin_fraction))) + " " + c.r.dofs[i] : "");
  s << "\n";
  for (std::size_t f = 0; f < r.frequencies_hz.size(); ++f) {
    s << r.frequencies_hz[f];
    for (const ReflexScaling& sc : r.scalings)
      for (std::size_t i = 0; i < c.n; ++i) s << "," << sc.magnitude[f].row(static_cast<Eigen::Index>(i)).sum();
    s << "\n";
  }
  return {"reflex_summed.csv", s.str(),
          "per DOF, |G| summed over the muscles (rad/a.u., uniform in-phase input) over 0-12 Hz; columns '<tendon organs on|off> "
          "<percent of the margin> <DOF>'"};
}

ReportFigure reflex_figure(const Context& c, const ReflexAnalysis& r) {
  Multiplot mp;
  mp.title = "Open against closed loop, tendon organs on: summed |G| per DOF";
  std::vector<std::size_t> dofs = c.distal();
  const std::size_t elbow = c.dof_index("EFE");
  if (elbow != std::string::npos) dofs.insert(dofs.begin(), elbow);
  if (dofs.empty())
    for (std::size_t i = 0; i < c.n; ++i) dofs.push_back(i);
  mp.columns = grid_columns(dofs.size());
  mp.rows = static_cast<int>((dofs.size() + static_cast<std::size_t>(mp.columns) - 1) / static_cast<std::size_t>(mp.columns));
  mp.bottom = 0.16;
  mp.y_spacing = 0.12;
  const std::vector<std::string> colours = palette_colours(Palette::okabe_ito, 4);
  std::vector<std::pair<std::string, std::string>> legend;
  for (const std::size_t i : dofs) {
    Panel p;
    p.title = c.r.dofs[i];
    p.x = {"frequency (Hz)", false, "[0:12]", "%g", false};
    p.y = {"summed |G| (mrad/a.u.)", false, "", "%g", false};
    int curve = 0;
    for (const ReflexScaling& sc : r.scalings) {
      if (!sc.tendon_organs) continue;
      LineSeries l;
      l.file = "reflex_summed.csv";
      l.x_column = "frequency_hz";
      l.y_column = "on " + std::to_string(static_cast<int>(std::lround(100 * sc.margin_fraction))) + " " + c.r.dofs[i];
      l.y_scale = 1000;
      l.colour = colours[static_cast<std::size_t>(curve) % colours.size()];
      l.width = 2;
      p.plots.push_back(line_clause(l));
      if (i == dofs.front()) legend.push_back({scaling_label(sc), "lines lw 2 lc rgb " + gp_quote(l.colour)});
      ++curve;
    }
    mp.panels.push_back(p);
  }
  mp.after = panel_script(legend_panel(legend, 0.05, 0.95, 0.0, 0.08, 2));
  ReportFigure f;
  f.figure.name = "fig_reflex";
  f.figure.width_px = 1000;
  f.figure.height_px = 300 * mp.rows + 140;
  f.figure.body = multiplot_script(mp);
  f.figure.data_files = {"reflex_summed.csv"};
  f.figure.description = "open against closed reflex loop: summed |G| per DOF over 0-12 Hz";
  f.title = "Open against closed loop";
  f.caption = "Tremor per DOF (|G| summed over the muscles, uniform in-phase input) over 0-12 Hz with the tendon organs on and the "
              "spindle gains at 0, 25, 50 and 75% of the spindle-gain margin (the source's figure compares the same scalings; "
              "reflex_summed.csv holds the tendon organs off too, and the open loop). "
              "Read where the reflexes raise the tremor band's peak and move it: near the margin the loop's own oscillation "
              "(at the frequency in the margin table) shows as a growing resonance.";
  return f;
}

}  // namespace

std::optional<Section> reflex_section(const Context& c) {
  if (!c.r.reflex) return std::nullopt;
  const ReflexAnalysis& r = *c.r.reflex;
  Section s;
  s.title = "Reflex loop: margin, and open against closed loop";
  s.data.push_back(reflex_magnitude_data(c, r));
  s.data.push_back(reflex_summed_data(c, r));
  std::ostringstream intro;
  intro << "The model carries the reflex loop of the lab's closed-loop model (Syndergaard, Free, Farina & Charles 2025): muscle "
           "spindles feed back stretch (proportional and derivative, kD = 0.1 s kP) and Golgi tendon organs feed back force, with "
           "efferent, afferent and central delays of 3-20 ms. The delays are exact here (a factor exp(-j w tau)). The "
           "**spindle-gain margin** is the largest scale kP of the spindle gains for which the loop is stable: where an "
           "eigenvalue locus of the unit-gain loop first crosses the negative real axis, confirmed by the Nyquist count of "
           "det(I + L) just below it (stable) and just above it (unstable). The Pade columns repeat it with the delays replaced "
           "by their first- and second-order Pade approximations.";
  s.text(intro.str());
  std::vector<std::vector<std::string>> rows;
  for (const ReflexMarginRow& m : r.margins)
    rows.push_back({m.label, m.tendon_organs ? "on" : "off", margin_text(m.margin.margin),
                    std::isfinite(m.margin.margin) ? reflex_hz(m.margin.frequency_hz) : "-",
                    std::isfinite(m.margin.margin) ? (m.margin.confirmed() ? "yes" : "no") : "-", margin_text(m.pade_first),
                    margin_text(m.pade_second)});
  s.text(table_block({"model", "tendon organs", "margin kP (exact delays)", "lost at (Hz)", "confirmed by the Nyquist count",
                      "Pade order 1", "Pade order 2"},
                     rows));
  if (!r.margins.empty()) {
    // The rows are tendon organs off for the model and each posture, then on: the first "on" row
    // is the problem's own model with tendon organs, the setting of the source's c_max.
    const ReflexMarginRow& m = r.margins[r.margins.size() / 2];
    const double exact = m.margin.margin, diff = 100 * (exact / r.published_c_max - 1);
    const double lo = std::min(exact, m.pade_first), hi = std::max(exact, m.pade_first);
    std::ostringstream cm;
    cm << "The source's scripts scale the spindle gains by kP = m c_max with c_max = " << fixed(r.published_c_max, 4)
       << ", described as the largest stable scaling for posture 1 (with tendon organs); their procedure is not documented. "
       << "With exact delays the margin of " << m.label << " with tendon organs is " << fixed(exact, 4) << " ("
       << (diff >= 0 ? "+" : "") << fixed(diff, 1) << "% against c_max). With the delays replaced by first-order Pade "
       << "approximations it is " << fixed(m.pade_first, 4) << ", with second-order ones " << fixed(m.pade_second, 4) << ". ";
    if (r.published_c_max >= lo && r.published_c_max <= hi)
      cm << "The published value lies between the exact margin and the first-order Pade one: an approximation of the delays of "
            "about that accuracy (or a search in kP on a coarse grid) would find it. The exact value is the model's own.";
    else
      cm << "The published value lies outside the range from the exact margin to the first-order Pade one, so an approximation of "
            "the delays alone does not explain the difference.";
    s.text(cm.str());
  }
  s.add_figure(reflex_figure(c, r));
  std::vector<std::string> header{"loop"};
  for (const std::string& d : c.r.dofs) header.push_back(d);
  header.push_back("principles 1-4 in closed loop");
  std::vector<std::vector<std::string>> srows;
  for (const ReflexScaling& sc : r.scalings) {
    const bool open = sc.margin_fraction == 0 && !sc.tendon_organs;
    std::vector<std::string> row{scaling_label(sc) + (sc.margin_fraction > 0 ? (sc.tendon_organs ? ", tendon organs on" : ", tendon organs off") : "")};
    for (Eigen::Index i = 0; i < sc.summed_at_reference.size(); ++i) row.push_back(fixed(1000 * sc.summed_at_reference(i), 2));
    std::vector<std::string> verdicts;
    for (const PrincipleCheck& p : sc.principles) verdicts.push_back(std::to_string(p.id) + (p.holds ? " holds" : " does not hold"));
    if (open) row.push_back("(the open loop: see the principles section)");
    else if (!sc.principles_not_checked.empty()) row.push_back("not checked: " + sc.principles_not_checked);
    else row.push_back(verdicts.empty() ? "not checked" : join(verdicts));
    srows.push_back(row);
  }
  s.text("Summed |G| per DOF at the reference frequency (mrad/a.u., uniform in-phase input), and principles 1-4 checked on the closed "
         "loop with the same thresholds as in open loop:\n\n" + table_block(header, srows));
  return s;
}

}  // namespace tremor::report_detail
